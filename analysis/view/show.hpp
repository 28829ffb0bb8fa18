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
    bool gif = false;   // a GIF (required for a movie; else a single-image GIF), not a PNG
    bool all = false;   // frame every grain; default: the bed (bed_top), grains far above cut
};

/// True for a GIF, false for a PNG, from out's extension (.png or .gif, any case); a movie must be
/// a .gif. Throws gs::InputError naming out and what is expected otherwise.
bool gif_for(const std::string& out, bool movie);

/// The height (cm) up to which a picture shows the grains of frame f by default: the bed ends at
/// the first gap of more than two largest diameters (4 r_max) between the tops (y + r) of the
/// grains sorted by height; grains thrown far above it are not framed. -inf without a finite
/// grain.
double bed_top(const RunView& v, const ViewFrame& f);

/// Grains of frame f whose position is not finite (NaN or inf).
std::size_t nonfinite_grains(const RunView& v, const ViewFrame& f);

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

/// Draws the picture: writes the script and data into a temporary folder, runs gnuplot there,
/// checks that the picture is complete (PNG to its IEND chunk, GIF to its trailer) and copies it
/// to out through an OutputFile (output.hpp), then removes the folder. Throws gs::InputError if
/// gnuplot is missing or fails (with its error text), or out cannot be written (naming it).
/// Frames whose grains are all non-finite are refused; some non-finite grains are a warning on
/// stderr naming the file and the count.
void draw(const std::vector<RunView>& runs, const std::vector<std::string>& titles,
          const ShowOptions& o, const std::string& out);

/// True if path starts with a GIF signature (GIF87a or GIF89a) and has at least min_bytes.
bool is_gif(const std::string& path, std::size_t min_bytes = 100);

} // namespace gs::analysis
