// `study show` and `study export` against what users and disks do (analysis/view/output.hpp,
// show.hpp): output written through checked writes (/dev/full is an error naming it, with the
// system's reason, and nothing partial is left), the picture's format from its extension (a movie
// only as .gif), the bed framed by default with grains thrown far above it cut (hand-made
// frames), runs whose grains are not finite refused or counted, gnuplot's own error text in one
// message without a doubled prefix (a stand-in gnuplot on PATH).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "analysis/plot/gnuplot.hpp"
#include "analysis/view/output.hpp"
#include "analysis/view/show.hpp"
#include "capture.hpp"
#include "engine/core/errors.hpp"

namespace fs = std::filesystem;
using namespace gs::analysis;
using Catch::Matchers::Contains;

namespace {

/// A 10 cm box: wall particles of radius 0.5 on the floor and up the sides to y = 5 (top 5.5),
/// grains of radius 0.5 stacked at the given heights in one frame.
RunView box(const std::vector<double>& ys) {
    RunView v;
    v.path = "hand.h5";
    v.width = 10;
    for (const double y : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}) {
        for (const double x : {0.0, 10.0}) {
            v.wx.push_back(x);
            v.wy.push_back(y);
            v.wr.push_back(0.5);
        }
    }
    ViewFrame f;
    f.index = 0;
    for (std::size_t i = 0; i < ys.size(); ++i) {
        f.xy.insert(f.xy.end(), {1.0 + static_cast<double>(i % 8), ys[i]});
        f.v.insert(f.v.end(), {0.0, 0.0});
        v.radius.push_back(0.5);
        v.mass.push_back(1.0);
    }
    v.grains = ys.size();
    v.recorded_frames = 1;
    v.frames.push_back(f);
    return v;
}

/// The upper end of the script's "set yrange [lo:hi]".
double yrange_top(const std::string& script) {
    const auto k = script.find("set yrange [");
    REQUIRE(k != std::string::npos);
    const auto c = script.find(':', k);
    return std::strtod(script.c_str() + c + 1, nullptr);
}

std::string script_for(const RunView& v, const ShowOptions& o, const test::ScratchDir& dir) {
    const std::string name =
        write_show_script({v}, {"t"}, o, dir.str(), (dir.path() / "x.png").string());
    return test::read_file(dir.path() / name);
}

} // namespace

TEST_CASE("view output: a failed write names the file and leaves nothing", "[view]") {
    test::ScratchDir dir("gs_out");
    {
        OutputFile f("/dev/full");
        f.stream() << std::string(1 << 17, 'x');
        REQUIRE_THROWS_WITH(f.commit(), Contains("/dev/full") && Contains("No space left"));
    }
    const fs::path src = dir.path() / "src.bin";
    std::ofstream(src) << std::string(1 << 17, 'y');
    REQUIRE_THROWS_WITH(install_file(src.string(), "/dev/full"),
                        Contains("/dev/full") && Contains("No space left"));
    REQUIRE_THROWS_WITH(OutputFile(dir.str()), Contains("is a folder"));
    REQUIRE_THROWS_WITH(OutputFile((dir.path() / "no" / "x.png").string()),
                        Contains("no/x.png") && Contains("cannot write"));
    const fs::path ok = dir.path() / "a.txt";
    {
        OutputFile f(ok.string());
        f.stream() << "abc";
        CHECK_FALSE(fs::exists(ok)); // under its tmp name until commit
        f.commit();
    }
    CHECK(test::read_file(ok) == "abc");
    {
        OutputFile f((dir.path() / "b.txt").string());
        f.stream() << "never committed";
    }
    // Only a.txt (and the source): no b.txt, no tmp file.
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        CHECK((e.path().filename() == "a.txt" || e.path().filename() == "src.bin"));
        ++files;
    }
    CHECK(files == 2);
}

TEST_CASE("view output: the picture's format follows -o", "[view]") {
    CHECK_FALSE(gif_for("a/x.png", false));
    CHECK(gif_for("x.GIF", false)); // one image as GIF
    CHECK(gif_for("x.gif", true));
    CHECK_FALSE(gif_for("/dev/null", false)); // a device without extension: PNG
    CHECK(gif_for("/dev/null", true));
    REQUIRE_THROWS_WITH(gif_for("x.png", true),
                        Contains("x.png") && Contains("--movie writes an animated GIF"));
    REQUIRE_THROWS_WITH(gif_for("x.jpg", false), Contains("expected a .png or .gif"));
    REQUIRE_THROWS_WITH(gif_for("x", false), Contains("expected a .png or .gif"));
}

TEST_CASE("show: the bed is framed, grains thrown far above it are cut unless --all", "[view]") {
    // Tops 1, 2, 3, 4 (a bed), then 50.5: the gap 46.5 exceeds 4 r_max = 2.
    const RunView v = box({0.5, 1.5, 2.5, 3.5, 50.0});
    CHECK(bed_top(v, v.frames[0]) == 4.0);
    // A gap of exactly 4 r_max is still the bed; one just above it is not.
    CHECK(bed_top(box({0.5, 1.5, 2.5, 3.5, 5.5}), box({0.5, 1.5, 2.5, 3.5, 5.5}).frames[0]) == 6.0);
    const RunView gap = box({0.5, 1.5, 2.5, 3.5, 5.51});
    CHECK(bed_top(gap, gap.frames[0]) == 4.0);
    test::ScratchDir dir("gs_frame");
    ShowOptions o;
    o.choice.kind = FrameChoice::Kind::one;
    // Framed: the walls' top 5.5 (higher than the bed's 4 + r_max); the title counts the grain.
    const std::string framed = script_for(v, o, dir);
    CHECK(yrange_top(framed) == 5.5);
    CHECK_THAT(framed, Contains("1 grain above y = 5.5 cm not shown (--all)"));
    o.all = true;
    const std::string all = script_for(v, o, dir);
    CHECK(yrange_top(all) == 50.5);
    CHECK_THAT(all, !Contains("not shown"));
}

TEST_CASE("show: non-finite grains are refused when all are, counted when some are", "[view]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    RunView v = box({0.5, 1.5, 2.5});
    v.frames[0].xy[1] = nan;
    CHECK(nonfinite_grains(v, v.frames[0]) == 1);
    test::ScratchDir dir("gs_nan");
    ShowOptions o;
    CHECK_NOTHROW(script_for(v, o, dir)); // a warning on stderr
    for (double& x : v.frames[0].xy)
        x = nan;
    REQUIRE_THROWS_WITH(script_for(v, o, dir),
                        Contains("hand.h5: frame 0: all 3 grains have non-finite positions"));
}

TEST_CASE("show: a gnuplot failure is one message with gnuplot's own text", "[view]") {
    if (const char* e = std::getenv("GS_NO_GNUPLOT"); e && *e && std::string(e) != "0") return;
    test::ScratchDir dir("gs_fakegp");
    const fs::path fake = dir.path() / "gnuplot";
    std::ofstream(fake) << "#!/bin/sh\n"
                           "[ \"$1\" = -e ] && exit 0\n"
                           "echo '' >&2\n"
                           "echo '         plot foo' >&2\n"
                           "echo '              ^' >&2\n"
                           "echo '\"show.gp\" line 12: undefined variable: foo' >&2\n"
                           "echo '' >&2\n"
                           "exit 1\n";
    fs::permissions(fake, fs::perms::owner_all);
    const std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", (dir.str() + ":" + old).c_str(), 1);
    const std::string out = (dir.path() / "x.png").string();
    std::string msg;
    try {
        draw({box({0.5, 1.5})}, {"t"}, ShowOptions{}, out);
    } catch (const gs::InputError& e) {
        msg = e.what();
    }
    ::setenv("PATH", old.c_str(), 1);
    CHECK_THAT(msg, Contains(out + ": gnuplot failed (exit status 1): ") &&
                        Contains("line 12: undefined variable: foo") && !Contains("study show") &&
                        !Contains("| |"));
    CHECK_FALSE(fs::exists(out));
}
