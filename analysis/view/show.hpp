// `study show`: pictures of a run through gnuplot (docs/viewing.md): the grains of one frame as
// discs to scale with the wall particles (PNG, pngcairo), or every frame as an animated GIF
// (gif animate), coloured by radius, speed or spin, optionally with the averaged field as
// arrows; and for a study folder one panel per grid point on a sheet.
#pragma once

#include <string>
#include <vector>

#include "analysis/view/run_view.hpp"

namespace gs::analysis {

enum class Colour { radius, speed, spin };

/// "radius", "speed" or "spin"; throws gs::InputError listing them otherwise.
Colour colour_of(const std::string& name);

struct ShowOptions {
    FrameChoice choice; // kind all = a movie
    Colour colour = Colour::speed;
    bool field = false; // overlay the averaged field as arrows
    int width = 900;    // pixels of one picture (or of one panel of a sheet)
    int delay = 10;     // 1/100 s between the frames of a movie
};

/// The gnuplot script and data for the pictures of runs (one panel each; more than one: a
/// sheet) into work_dir, drawing to out (a .png, or a .gif for a movie of one run).
/// titles: one per run. Returns the script's file name (in work_dir).
std::string write_show_script(const std::vector<RunView>& runs,
                              const std::vector<std::string>& titles, const ShowOptions& o,
                              const std::string& work_dir, const std::string& out);

/// The runs of a study folder, one per grid point: from DIR/index.csv the first replica of each
/// distinct row of parameter values whose DIR/runs/<id>/run.h5 exists, titled "key=value ...";
/// without index.csv every DIR/runs/*/run.h5, titled by folder. Throws gs::InputError if there is
/// none.
struct StudyPanel {
    std::string path, title;
};
std::vector<StudyPanel> study_panels(const std::string& dir);

/// Draws the picture: writes the script and data into a temporary folder, runs gnuplot, checks
/// the output's signature (PNG or GIF) and removes the folder. Throws gs::InputError if gnuplot
/// is missing or fails (with its messages).
void draw(const std::vector<RunView>& runs, const std::vector<std::string>& titles,
          const ShowOptions& o, const std::string& out);

/// True if path starts with a GIF signature (GIF87a or GIF89a) and has at least min_bytes.
bool is_gif(const std::string& path, std::size_t min_bytes = 100);

} // namespace gs::analysis
