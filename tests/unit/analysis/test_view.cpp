// `study export` and `study show` (analysis/view, analysis/cli/view_commands): the LAMMPS dump
// and extended XYZ of a real short run read back to the run file's values exactly (17 digits);
// pictures are PNGs of the requested width, a movie a GIF with one image per frame, a study a
// sheet of one panel per grid point; a run without frames is refused naming the scene key.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/cli/view_commands.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "analysis/view/export.hpp"
#include "analysis/view/run_view.hpp"
#include "analysis/view/show.hpp"
#include "capture.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace fs = std::filesystem;
namespace L = gs::engine::layout;
using namespace gs::analysis;
using Catch::Matchers::Contains;

namespace {

/// A 1 + 2 cycle run of studies/scenes/small.yaml (150 grains) with a frame after each cycle (or
/// none), made once per test binary.
const std::string& short_run(bool frames) {
    static test::ScratchDir dir("gs_view");
    static std::string paths[2];
    std::string& p = paths[frames ? 1 : 0];
    if (p.empty()) {
        gs::engine::Scene s =
            gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
        s.schedule.transient_cycles = 1;
        s.schedule.averaged_cycles = 2;
        s.output.block_cycles = 1;
        s.output.snapshot_every = frames ? 1 : 0;
        const fs::path d = dir.path() / (frames ? "frames" : "plain");
        fs::create_directories(d);
        gs::engine::RunOptions o;
        o.out_file = (d / "run.h5").string();
        gs::engine::run_scene(s, o);
        p = o.out_file;
    }
    return p;
}

std::vector<std::string> words(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string x; in >> x;)
        w.push_back(x);
    return w;
}

double num(const std::string& s) {
    return std::strtod(s.c_str(), nullptr);
}

struct FileData {
    std::vector<double> xy, v, w, t, radius, mass, wx, wy, wr;
    std::vector<std::int64_t> steps;
    std::size_t frames = 0, n = 0;
};

FileData read_file(const std::string& path) {
    const gs::engine::io::RunFileReader r(path);
    FileData f;
    std::vector<std::size_t> d;
    f.xy = r.read_doubles(L::kFramePositions, &d);
    f.frames = d.at(0);
    f.n = d.at(1);
    f.v = r.read_doubles(L::kFrameVelocities);
    f.w = r.read_doubles(L::kFrameOmegas);
    f.t = r.read_doubles(L::kFrameTimes);
    f.steps = r.read_int64(L::kFrameSteps);
    f.radius = r.read_doubles(L::kGrainRadius);
    f.mass = r.read_doubles(L::kGrainMass);
    f.wx = r.read_doubles(L::kWallX0);
    f.wy = r.read_doubles(L::kWallY);
    f.wr = r.read_doubles(L::kWallRadius);
    return f;
}

/// Big-endian 32-bit integer at offset k of a file (PNG's IHDR width at 16, height at 20).
std::uint32_t be32(const std::string& bytes, std::size_t k) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i)
        v = (v << 8) | static_cast<unsigned char>(bytes.at(k + i));
    return v;
}

bool have_gnuplot() {
    const GnuplotCheck g = gnuplot_check();
    if (!g.ok) WARN("pictures not checked: " << g.reason);
    return g.ok;
}

} // namespace

TEST_CASE("export: the LAMMPS dump reads back to the run file's frames", "[view]") {
    const FileData f = read_file(short_run(true));
    REQUIRE(f.frames == 3);
    const RunView v = load_run_view(short_run(true), {});
    std::ostringstream out;
    write_export(out, v, ExportFormat::lammps_dump);
    std::istringstream in(out.str());
    std::string line;
    const std::size_t nw = f.wx.size();
    REQUIRE(nw > 0);
    for (std::size_t k = 0; k < f.frames; ++k) {
        std::getline(in, line);
        REQUIRE(line == "ITEM: TIME");
        std::getline(in, line);
        CHECK(num(line) == f.t[k]);
        std::getline(in, line);
        REQUIRE(line == "ITEM: TIMESTEP");
        std::getline(in, line);
        CHECK(std::stoll(line) == f.steps[k]);
        std::getline(in, line);
        REQUIRE(line == "ITEM: NUMBER OF ATOMS");
        std::getline(in, line);
        REQUIRE(std::stoul(line) == f.n + nw);
        std::getline(in, line);
        REQUIRE(line == "ITEM: BOX BOUNDS ff ff pp");
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            std::getline(in, line);
            const auto b = words(line);
            REQUIRE(b.size() == 2);
            lo[a] = num(b[0]);
            hi[a] = num(b[1]);
        }
        std::getline(in, line);
        REQUIRE(line == "ITEM: ATOMS id type x y z vx vy vz radius mass omegaz");
        for (std::size_t i = 0; i < f.n + nw; ++i) {
            std::getline(in, line);
            const auto c = words(line);
            REQUIRE(c.size() == 11);
            CHECK(std::stoul(c[0]) == i + 1);
            const bool wall = i >= f.n;
            CHECK(c[1] == (wall ? "2" : "1"));
            const double x = num(c[2]), y = num(c[3]), r = num(c[8]);
            CHECK(num(c[4]) == 0);
            CHECK(num(c[7]) == 0);
            if (!wall) {
                const std::size_t q = k * f.n + i;
                CHECK(x == f.xy[2 * q]);
                CHECK(y == f.xy[2 * q + 1]);
                CHECK(num(c[5]) == f.v[2 * q]);
                CHECK(num(c[6]) == f.v[2 * q + 1]);
                CHECK(r == f.radius[i]);
                CHECK(num(c[9]) == f.mass[i]);
                CHECK(num(c[10]) == f.w[q]);
            } else {
                const std::size_t j = i - f.n;
                CHECK(x == f.wx[j]);
                CHECK(y == f.wy[j]);
                CHECK(r == f.wr[j]);
                CHECK(num(c[5]) == 0);
                CHECK(num(c[9]) == 0);
            }
            // Every disc inside the box, z extent covering the largest radius.
            CHECK(x - r >= lo[0]);
            CHECK(x + r <= hi[0]);
            CHECK(y - r >= lo[1]);
            CHECK(y + r <= hi[1]);
            CHECK(r <= hi[2]);
            CHECK(-r >= lo[2]);
        }
    }
    CHECK_FALSE(std::getline(in, line));
}

TEST_CASE("export: extended XYZ reads back to the run file's frames", "[view]") {
    const FileData f = read_file(short_run(true));
    const RunView v = load_run_view(short_run(true), {});
    std::ostringstream out;
    write_export(out, v, ExportFormat::xyz);
    std::istringstream in(out.str());
    std::string line;
    const std::size_t nw = f.wx.size();
    for (std::size_t k = 0; k < f.frames; ++k) {
        std::getline(in, line);
        REQUIRE(std::stoul(line) == f.n + nw);
        std::getline(in, line);
        CHECK_THAT(line, Contains("Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:"
                                  "masses:R:1:radius:R:1:omega:R:1:wall:I:1 "));
        CHECK_THAT(line, Contains("pbc=\"F F F\""));
        const auto tpos = line.find(" Time=");
        REQUIRE(tpos != std::string::npos);
        CHECK(num(line.substr(tpos + 6)) == f.t[k]);
        CHECK_THAT(line, Contains(" Timestep=" + std::to_string(f.steps[k]) + " "));
        for (std::size_t i = 0; i < f.n + nw; ++i) {
            std::getline(in, line);
            const auto c = words(line);
            // species, pos 3, velo 3, momenta 3, masses, radius, omega, wall
            REQUIRE(c.size() == 14);
            CHECK(num(c[3]) == 0);
            CHECK(num(c[6]) == 0);
            CHECK(num(c[9]) == 0);
            if (i < f.n) {
                const std::size_t q = k * f.n + i;
                CHECK(c[0] == "Si");
                CHECK(num(c[1]) == f.xy[2 * q]);
                CHECK(num(c[2]) == f.xy[2 * q + 1]);
                CHECK(num(c[4]) == f.v[2 * q]);
                CHECK(num(c[5]) == f.v[2 * q + 1]);
                // The momentum is the double product m v, printed to read back exactly.
                CHECK(num(c[7]) == f.mass[i] * f.v[2 * q]);
                CHECK(num(c[8]) == f.mass[i] * f.v[2 * q + 1]);
                CHECK(num(c[10]) == f.mass[i]);
                CHECK(num(c[11]) == f.radius[i]);
                CHECK(num(c[12]) == f.w[q]);
                CHECK(c[13] == "0");
            } else {
                CHECK(c[0] == "Fe");
                CHECK(num(c[1]) == f.wx[i - f.n]);
                CHECK(num(c[2]) == f.wy[i - f.n]);
                CHECK(num(c[7]) == 0);
                CHECK(num(c[10]) == 0);
                CHECK(num(c[11]) == f.wr[i - f.n]);
                CHECK(c[13] == "1");
            }
        }
    }
    CHECK_FALSE(std::getline(in, line));
}

TEST_CASE("export and show: frame choice and a run without frames", "[view]") {
    const RunView one = load_run_view(short_run(true), {FrameChoice::Kind::one, -1});
    REQUIRE(one.frames.size() == 1);
    CHECK(one.frames[0].index == 2);
    const RunView fin = load_run_view(short_run(false), {FrameChoice::Kind::final_state, -1});
    REQUIRE(fin.frames.size() == 1);
    CHECK(fin.final_state);
    REQUIRE_THROWS_WITH(load_run_view(short_run(false), {}),
                        Contains("output.snapshot_every") && Contains("no particle frames"));
    REQUIRE_THROWS_WITH(load_run_view(short_run(true), {FrameChoice::Kind::one, 3}),
                        Contains("frame 3 does not exist") &&
                            Contains("3 frames: 0 to 2, or -3 to -1 from the end)"));
    test::Args a({"show", short_run(false), "-o", "x.png"});
    REQUIRE_THROWS_WITH(show_command(a.argc(), a.argv()), Contains("output.snapshot_every"));
    test::Args e({"export", short_run(false), "--format", "xyz"});
    REQUIRE_THROWS_WITH(export_command(e.argc(), e.argv()), Contains("output.snapshot_every"));
    test::Args bad({"export", short_run(true), "--format", "pdb"});
    REQUIRE_THROWS_WITH(export_command(bad.argc(), bad.argv()), Contains("lammps-dump or xyz"));
    // A full device: an error naming it, not "wrote".
    test::Args full({"export", short_run(true), "--format", "xyz", "-o", "/dev/full"});
    test::StdoutCapture cap;
    REQUIRE_THROWS_WITH(export_command(full.argc(), full.argv()),
                        Contains("/dev/full: cannot write (No space left on device)"));
    CHECK(cap.text().empty());
}

TEST_CASE("show: a frame is a PNG of the requested width, a movie a GIF of every frame", "[view]") {
    if (!have_gnuplot()) return;
    test::ScratchDir dir("gs_show");
    const std::string png = (dir.path() / "frame.png").string();
    {
        test::Args a({"show", short_run(true), "--frame", "1", "--colour", "spin", "--field",
                      "--width", "400", "-o", png});
        test::StdoutCapture cap;
        REQUIRE(show_command(a.argc(), a.argv()) == 0);
    }
    REQUIRE(is_png(png, 5000));
    const std::string bytes = test::read_file(png);
    CHECK(be32(bytes, 16) == 400);
    // Height: the box's aspect (small.yaml: walls up to 40 cm over a 30 cm width, discs
    // included) at 400 pixels wide, plus 80 for the title and labels.
    CHECK(be32(bytes, 20) > 400);
    const std::string gif = (dir.path() / "movie.gif").string();
    {
        test::Args a({"show", short_run(true), "--movie", "--colour", "radius", "--width", "300",
                      "-o", gif});
        test::StdoutCapture cap;
        REQUIRE(show_command(a.argc(), a.argv()) == 0);
    }
    REQUIRE(is_gif(gif, 5000));
    // One graphic control extension (21 F9 04) per frame of the animation.
    const std::string g = test::read_file(gif);
    std::size_t gce = 0;
    for (std::size_t k = g.find("\x21\xf9\x04"); k != std::string::npos;
         k = g.find("\x21\xf9\x04", k + 1))
        ++gce;
    CHECK(gce >= 3);
    test::Args both({"show", short_run(true), "--movie", "--frame", "1"});
    CHECK_THROWS_WITH(show_command(both.argc(), both.argv()), Contains("at most one"));
    // The format follows -o: one frame as .gif is a GIF; a movie as .png is refused; a full
    // device is an error naming it.
    const std::string one = (dir.path() / "one.gif").string();
    {
        test::Args a({"show", short_run(true), "--width", "200", "-o", one});
        test::StdoutCapture cap;
        REQUIRE(show_command(a.argc(), a.argv()) == 0);
    }
    CHECK(is_gif(one, 1000));
    test::Args png_movie({"show", short_run(true), "--movie", "-o", png});
    CHECK_THROWS_WITH(show_command(png_movie.argc(), png_movie.argv()),
                      Contains("--movie writes an animated GIF"));
    test::Args full({"show", short_run(true), "--width", "200", "-o", "/dev/full"});
    test::StdoutCapture cap;
    CHECK_THROWS_WITH(show_command(full.argc(), full.argv()),
                      Contains("/dev/full: cannot write (No space left on device)"));
    CHECK(cap.text().empty());
}

TEST_CASE("show: a study's sheet has one panel per grid point", "[view]") {
    test::ScratchDir dir("gs_sheet");
    for (const char* id : {"a", "b", "c"}) {
        fs::create_directories(dir.path() / "runs" / id);
        fs::copy_file(short_run(false), dir.path() / "runs" / id / "run.h5");
    }
    std::ofstream(dir.path() / "index.csv")
        << "id,material.gamma_n,replica,seed,state,wall_s,error\n"
           "a,1000,0,11,done,1,\nb,1000,1,12,done,1,\nc,200,0,13,done,1,\nd,50,0,14,pending,,\n";
    const std::vector<StudyPanel> p = study_panels(dir.str());
    REQUIRE(p.size() == 2); // b is a second replica of a's point, d has no run file
    CHECK(p[0].title == "material.gamma_n=1000");
    CHECK(p[1].title == "material.gamma_n=200");
    if (!have_gnuplot()) return;
    const std::string png = (dir.path() / "sheet.png").string();
    {
        test::Args a({"show", dir.str(), "--width", "300", "--field"});
        test::StdoutCapture cap;
        REQUIRE(show_command(a.argc(), a.argv()) == 0);
    }
    REQUIRE(is_png(png, 5000));
    CHECK(be32(test::read_file(png), 16) == 2 * 300); // two panels side by side
}
