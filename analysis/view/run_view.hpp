// What `study export` and `study show` read from one run file (docs/viewing.md): the particle
// frames (or the final state), the wall particles, the box and the averaged field, every shape
// checked, in the container frame and cgs units.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs::analysis {

/// One picture's worth of grains.
struct ViewFrame {
    double time = 0;           // s from the drive start
    std::int64_t step = -1;    // time step (-1 if unknown)
    long index = -1;           // the frame's number in the file (-1: the final state)
    std::vector<double> xy;    // [N][2], cm
    std::vector<double> v;     // [N][2], cm/s
    std::vector<double> omega; // [N], rad/s (empty: not recorded, files written before spin frames)
};

struct RunView {
    std::string path;
    std::size_t grains = 0;
    std::vector<double> radius, mass; // [N]
    std::vector<double> wx, wy, wr;   // wall particles (container frame)
    double width = 0;                 // cm, the container width (/parameters@width)
    std::vector<ViewFrame> frames;    // the selected frames, in time order
    bool final_state = false;         // frames holds the final state, not recorded frames
    std::size_t recorded_frames = 0;  // frames the file holds
    // The averaged displacement field (absent: nx = 0).
    std::size_t nx = 0, ny = 0;
    double cell = 0;
    std::vector<double> ux, uy; // [ny][nx], cm per snapshot interval
};

/// Which grains to read: every recorded frame, one of them (negative counts from the end:
/// -1 = the last), or the final state (/particles/grains/final, which every run file has).
struct FrameChoice {
    enum class Kind { all, one, final_state } kind = Kind::all;
    long index = -1;
};

/// The scene key that records particle frames, for the messages of the commands.
inline constexpr char kFramesKey[] = "output.snapshot_every";

/// Reads path. Throws gs::InputError naming the file if it is not a readable run file, if a
/// dataset has an unexpected shape, if frames are asked for and the file has none (naming
/// kFramesKey), or if the frame index is out of range. with_field also reads the field (an
/// InputError if the file has none).
RunView load_run_view(const std::string& path, const FrameChoice& choice, bool with_field = false);

} // namespace gs::analysis
