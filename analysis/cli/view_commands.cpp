// `study export` and `study show` (see view_commands.hpp).
#include "analysis/cli/view_commands.hpp"

#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/view/export.hpp"
#include "analysis/view/output.hpp"
#include "analysis/view/run_view.hpp"
#include "analysis/view/show.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/options.hpp"

namespace gs::analysis {

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

/// --frame K / --final / (movie) as a FrameChoice; `dflt` when none is given.
FrameChoice frame_choice(const po::variables_map& vm, bool movie, FrameChoice dflt) {
    const int given =
        static_cast<int>(vm.count("frame")) + static_cast<int>(vm.count("final")) + (movie ? 1 : 0);
    if (given > 1) throw InputError("give at most one of --frame, --final and --movie");
    FrameChoice c = dflt;
    if (vm.count("frame")) {
        c.kind = FrameChoice::Kind::one;
        c.index = vm["frame"].as<long>();
    } else if (vm.count("final")) {
        c.kind = FrameChoice::Kind::final_state;
    } else if (movie) {
        c.kind = FrameChoice::Kind::all;
    }
    return c;
}

/// Where "wrote ..." goes: stdout, or stderr when the output itself is a device or FIFO
/// (-o /dev/stdout must hold only the picture or the export).
std::FILE* report_stream(const std::string& out) {
    std::error_code ec;
    const fs::file_status st = fs::status(out, ec);
    return fs::exists(st) && !fs::is_regular_file(st) ? stderr : stdout;
}

/// "<dir>/<stem><ext>" beside the run file.
std::string beside(const std::string& run, const std::string& ext) {
    fs::path p(run);
    return (p.parent_path() / (p.stem().string() + ext)).string();
}

} // namespace

int export_command(int argc, char** argv) {
    po::options_description opts("study export RUN.h5 --format FORMAT [options]");
    opts.add_options()("help,h", "show this help")("run", po::value<std::string>(),
                                                   "run file (run.h5 or run.failed.h5)")(
        "format,f", po::value<std::string>(), "lammps-dump | xyz (extended XYZ)")(
        "out,o", po::value<std::string>(),
        "output file (default: beside the run file, run.dump or run.xyz)")(
        "frame", po::value<long>(), "only frame K (0 = the first, -1 = the last)")(
        "final", "the final state (/particles/grains/final) instead of the recorded frames");
    po::positional_options_description pos;
    pos.add("run", 1);
    const po::variables_map vm = text::parse_options(argc, argv, opts, pos, "export");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nWrites the run's particle frames (recorded every output.snapshot_every "
                     "cycles) as a\nLAMMPS text dump (dump custom: id type x y z vx vy vz radius "
                     "mass omegaz) or extended\nXYZ (species pos velo radius mass omega), both "
                     "read by OVITO: grains are type 1 (G),\nwall particles type 2 (W); z = 0; "
                     "container frame; cgs units. docs/run-file.md.\n";
        return 0;
    }
    if (!vm.count("run")) throw InputError("missing the run file argument (see --help)");
    if (!vm.count("format")) throw InputError("--format is required: lammps-dump or xyz");
    const ExportFormat fmt = export_format_of(vm["format"].as<std::string>());
    const std::string run = vm["run"].as<std::string>();
    const RunView v = load_run_view(run, frame_choice(vm, false, {}));
    const std::string out = vm.count("out")
                                ? vm["out"].as<std::string>()
                                : beside(run, fmt == ExportFormat::xyz ? ".xyz" : ".dump");
    for (const ViewFrame& f : v.frames)
        if (const std::size_t bad = nonfinite_grains(v, f); bad > 0)
            std::fprintf(stderr,
                         "warning: %s: %s: %zu of %zu grains have non-finite positions (NaN or "
                         "inf), written as they are\n",
                         run.c_str(),
                         v.final_state ? "the final state"
                                       : ("frame " + std::to_string(f.index)).c_str(),
                         bad, v.grains);
    OutputFile file(out); // checked writes: a failure is an error naming out, nothing left
    write_export(file.stream(), v, fmt);
    file.commit();
    std::fprintf(report_stream(out),
                 "wrote %s: %zu frame%s of %zu grains and %zu wall particles (%s)\n", out.c_str(),
                 v.frames.size(), v.frames.size() == 1 ? "" : "s", v.grains, v.wx.size(),
                 fmt == ExportFormat::xyz ? "extended XYZ" : "LAMMPS dump");
    return 0;
}

int show_command(int argc, char** argv) {
    po::options_description opts("study show RUN.h5 | DIR [options]");
    opts.add_options()("help,h", "show this help")("input", po::value<std::string>(),
                                                   "a run file, or a study's results folder")(
        "frame", po::value<long>(), "frame K (0 = the first, -1 = the last; default -1)")(
        "movie", "every frame as an animated GIF (a run file only)")(
        "final", "the final state (/particles/grains/final), which every run file has")(
        "colour", po::value<std::string>()->default_value("speed"),
        "radius | speed | spin")("field", "overlay the averaged displacement field as arrows")(
        "out,o", po::value<std::string>(),
        "output file, .png or .gif (default: beside the run file, run.png or run.gif; "
        "DIR/sheet.png); --movie needs .gif")("width", po::value<int>()->default_value(900),
                                              "pixels per picture (or panel)")(
        "delay", po::value<int>()->default_value(10), "movie: 1/100 s per frame")(
        "all", "frame every grain (default: the bed; grains thrown far above it are cut)");
    po::positional_options_description pos;
    pos.add("input", 1);
    const po::variables_map vm = text::parse_options(argc, argv, opts, pos, "show");
    if (vm.count("help")) {
        std::cout << opts
                  << "\nA picture of the grains (discs to scale) and wall particles through "
                     "gnuplot: one frame\nas PNG (default: the last recorded frame), --movie "
                     "every frame as an animated GIF.\nFrames are recorded every "
                     "output.snapshot_every cycles (scene key; 0 = none). For a\nstudy folder: "
                     "a sheet with one panel per grid point (its first replica), each run's\n"
                     "final state unless --frame K is given. docs/viewing.md.\n";
        return 0;
    }
    if (!vm.count("input"))
        throw InputError("missing the run file or folder argument (see --help)");
    const std::string input = vm["input"].as<std::string>();
    ShowOptions o;
    o.colour = colour_of(vm["colour"].as<std::string>());
    o.field = vm.count("field") > 0;
    o.width = vm["width"].as<int>();
    o.delay = vm["delay"].as<int>();
    o.all = vm.count("all") > 0;
    if (o.width < 100 || o.width > 4000) throw InputError("--width: expected 100 to 4000 pixels");
    if (o.delay < 1 || o.delay > 1000) throw InputError("--delay: expected 1 to 1000");
    const bool movie = vm.count("movie") > 0;
    std::error_code ec;
    std::vector<RunView> runs;
    std::vector<std::string> titles;
    std::string out;
    if (fs::is_directory(input, ec)) {
        if (movie) throw InputError("--movie applies to a run file, not to a study folder");
        o.choice = frame_choice(vm, false, {FrameChoice::Kind::final_state, -1});
        for (const StudyPanel& p : study_panels(input)) {
            runs.push_back(load_run_view(p.path, o.choice, o.field));
            titles.push_back(p.title);
        }
        out = vm.count("out") ? vm["out"].as<std::string>()
                              : (fs::path(input) / "sheet.png").string();
    } else {
        o.choice = frame_choice(vm, movie, {FrameChoice::Kind::one, -1});
        runs.push_back(load_run_view(input, o.choice, o.field));
        titles.push_back(input);
        out =
            vm.count("out") ? vm["out"].as<std::string>() : beside(input, movie ? ".gif" : ".png");
        if (movie && runs[0].frames.size() < 2)
            throw InputError(input + ": --movie needs at least two frames; the run has " +
                             std::to_string(runs[0].frames.size()) + " (scene key " + kFramesKey +
                             ")");
    }
    o.gif = gif_for(out, movie);
    draw(runs, titles, o, out);
    std::fprintf(report_stream(out), "wrote %s (%zu panel%s, %zu frame%s)\n", out.c_str(),
                 runs.size(), runs.size() == 1 ? "" : "s", runs[0].frames.size(),
                 runs[0].frames.size() == 1 ? "" : "s");
    return 0;
}

} // namespace gs::analysis
