// A study folder's runs: discovery of <DIR>/runs/*/run.h5 (complete runs of one sweep and one
// scene, differing only in gamma_n and seed), the reasons the others are left out, and loading a
// run's binned field and particle frames (layout: engine/run/simulation.cpp).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/fields/field.hpp"
#include "engine/scene/scene.hpp"

namespace gs::analysis {

/// One complete run file and what the analysis needs to know about it.
struct RunRecord {
    std::string path;   // <DIR>/runs/<folder>/run.h5
    std::string id;     // provenance run_id, else the folder name
    double gamma_n = 0; // g/(cm s), /parameters attribute
    std::uint64_t seed = 0;
    std::string replica;                           // provenance "replica" ("" if absent)
    std::string sweep;                             // provenance "sweep" ("" if absent)
    engine::Scene scene;                           // parsed from /parameters/scene
    std::map<std::string, std::string> provenance; // the string attributes the analysis reads
    double mean_grain_mass = 0;                    // g
    bool has_frames = false;                       // /particles/grains/position/value present
};

struct LeftOut {
    std::string path;
    std::string reason;
};

/// Result of scanning a study folder.
struct Discovery {
    std::vector<RunRecord> used; // sorted by gamma_n (descending), then seed
    std::vector<LeftOut> left_out;
    std::string sweep;      // the study's sweep name ("" if none is recorded)
    std::string scene_name; // the study's scene name
    std::string sweep_text; // <DIR>/sweep.yaml ("" if absent)
    std::string note;       // how the sweep was chosen, when not as expected ("" otherwise)
};

/// Scans dir/runs/*: a folder's run.h5 is used if /provenance has complete = 1 and status
/// "complete", its scene parses, it has /fields/displacement, it belongs to the study's sweep
/// (expected_sweep, else sweep.yaml's `name`, else the most common provenance sweep) and scene
/// (most common scene name), and its scene equals the study's base scene up to the free keys and
/// the seed (most common form). Duplicates (the same scene and seed) keep the first folder in name
/// order.
/// run.failed.h5, *.tmp files, unreadable and foreign files are listed in left_out with reasons.
/// Throws gs::InputError if dir or dir/runs does not exist.
Discovery discover_runs(const std::string& dir, const std::string& expected_sweep = "",
                        const std::vector<std::string>& free_keys = {"material.gamma_n"});

/// The binned field of a run (/fields/displacement); jx_se is estimated from ux_se with the
/// run's mean grain mass: se(jx) = m_mean samples se(ux) / (cell area intervals). Field::faces
/// holds the exact face fluxes, cell masses and (when present) their block means if the file has
/// them (run files written before they existed load without).
Field load_binned_field(const RunRecord& run);

/// Particle frames of a run inside its averaging window (container frame).
struct Frames {
    std::vector<double> time;   // s from the drive start, one per frame
    std::vector<double> xy;     // [frames][grains][2], cm
    std::vector<double> mass;   // g, per grain
    std::vector<double> radius; // cm, per grain
    std::size_t grains = 0;
    double interval = 0;  // s, one snapshot interval 1/(f snapshots_per_cycle)
    long block_pairs = 1; // consecutive frame pairs per block for standard errors
    std::size_t count() const { return time.size(); }
};

/// Frames with time >= transient_cycles / f (the averaging window); std::nullopt if the run has
/// no frames or fewer than two in the window.
std::optional<Frames> load_frames(const RunRecord& run);

/// Final particle state for pictures: container-frame positions, speeds, radii; walls.
struct ParticlePicture {
    std::vector<double> x, y, r, speed;
    std::vector<double> wx, wy, wr;
};
ParticlePicture load_particles(const RunRecord& run);

} // namespace gs::analysis
