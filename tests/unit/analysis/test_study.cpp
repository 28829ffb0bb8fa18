// End-to-end: `study analyze` on a tiny real study (six ~1 s runs of studies/scenes/small.yaml at
// three gamma_n and two seeds, written as the runner lays them out) produces every file, valid
// PNGs when gnuplot is there, the options recorded everywhere; the kernel variant; figures
// skipped without gnuplot; and a folder with failed, partial and foreign runs analysed from the
// complete ones only, naming the ones left out.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/cli/commands.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "capture.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/csv.hpp"

namespace fs = std::filesystem;
using namespace gs::analysis;
using namespace gs::analysis::test;
using Catch::Matchers::Contains;

namespace {

gs::engine::Scene tiny_scene(double gamma_n, std::uint64_t seed) {
    gs::engine::Scene s =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.material.gamma_n = gamma_n;
    s.seed = seed;
    s.schedule.transient_cycles = 2;
    s.schedule.averaged_cycles = 4;
    s.output.block_cycles = 2;
    s.output.snapshot_every = 1; // frames for the kernel
    s.integrator.dt = 1e-5;      // 2e-5 lets fast grains overlap too far at gamma_n = 200
    return s;
}

void run_into(const fs::path& runs, const std::string& id, const gs::engine::Scene& s,
              const std::string& sweep, const std::string& replica) {
    fs::create_directories(runs / id);
    gs::engine::RunOptions o;
    o.out_file = (runs / id / "run.h5").string();
    o.provenance = {{"sweep", sweep}, {"run_id", id}, {"replica", replica}};
    gs::engine::run_scene(s, o);
}

/// The tiny study, made once per test binary: DIR/runs/<id>/run.h5 and DIR/sweep.yaml.
const fs::path& tiny_study() {
    static ScratchDir dir("gs_tiny_study");
    static bool made = false;
    if (!made) {
        const fs::path runs = dir.path() / "runs";
        for (const double g : {5000.0, 1000.0, 200.0})
            for (const std::uint64_t seed : {11, 12}) {
                std::string id = std::to_string(static_cast<int>(g));
                id.insert(0, 1, 'g').append("_s").append(std::to_string(seed));
                run_into(runs, id, tiny_scene(g, seed), "tiny", std::to_string(seed - 11));
            }
        std::ofstream(dir.path() / "sweep.yaml")
            << "name: tiny\nbase: scenes/small.yaml\n"
               "analysis:\n  bootstrap: {count: 200, seed: 3}\n  pattern: {threshold: 0.25}\n";
        made = true;
    }
    return dir.path();
}

int analyze(std::initializer_list<std::string> args) {
    Args a(args);
    return analyze_command(a.argc(), a.argv());
}

std::size_t data_rows(const fs::path& csv) {
    std::ifstream in(csv);
    std::size_t n = 0;
    bool header = false;
    for (std::string l; std::getline(in, l);) {
        if (l.empty() || l[0] == '#') continue;
        if (!header) {
            header = true;
            continue;
        }
        ++n;
    }
    return n;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        v.push_back(l);
    return v;
}

/// Copies the tiny study's runs and sweep file into dst.
void copy_study(const fs::path& dst) {
    fs::copy(tiny_study(), dst, fs::copy_options::recursive);
    std::error_code ec;
    fs::remove_all(dst / "analysis", ec);
}

} // namespace

TEST_CASE("analysis: study analyze on a tiny real study writes every output, kernel and no "
          "gnuplot variants") {
    const fs::path dir = tiny_study();
    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--bootstrap-seed", "5"}) == 0);
    const fs::path out = dir / "analysis";
    const std::vector<std::string> tables = {
        "runs.csv",          "left_out.csv",    "surface.csv", "profiles.csv",
        "profiles_mean.csv", "fields_mean.csv", "rolls.csv",   "eta.csv"};
    for (const std::string& f : tables) {
        INFO(f);
        REQUIRE(fs::exists(out / f));
        const std::string text = read_file(out / f);
        // Options recorded, the sweep block's and the flag's with their sources.
        CHECK_THAT(text, Contains("# options: "));
        CHECK_THAT(text, Contains("bootstrap.count=200 ("));
        CHECK_THAT(text, Contains("bootstrap.seed=5 (flag)"));
        CHECK_THAT(text, Contains("pattern.threshold=0.25 ("));
        CHECK_THAT(text, Contains("# method: binning"));
    }
    CHECK(data_rows(out / "runs.csv") == 6);
    CHECK(data_rows(out / "left_out.csv") == 0);
    // small.yaml: 30 x 40 cm field of 2 cm cells -> 15 x 20; one profile row per run and height.
    CHECK(data_rows(out / "profiles.csv") == 6 * 20);
    CHECK(data_rows(out / "profiles_mean.csv") == 3 * 20);
    CHECK(data_rows(out / "surface.csv") == 6 * 15);
    CHECK(data_rows(out / "fields_mean.csv") == 3 * 15 * 20);
    // eta: 3 gamma_n x 3 radii x pair/wall, plus rows at located transitions.
    CHECK(data_rows(out / "eta.csv") >= 18);
    const std::string eta = read_file(out / "eta.csv");
    CHECK_THAT(eta, Contains("grid,5000,wall,1.4,1.4"));

    const std::string tj = read_file(out / "transitions.json");
    for (const char* k :
         {"\"gamma_1_columns\"", "\"gamma_2_columns\"", "\"gamma_1_pattern\"",
          "\"gamma_2_pattern\"", "\"interval_16_84\"", "\"runs_used\"", "\"estimate\"",
          "\"method\"", "\"cross_check\"", "\"options\"", "\"regime_columns\""})
        CHECK_THAT(tj, Contains(k));
    CHECK_THAT(tj, Contains("\"bootstrap.count\": \"200\""));
    CHECK_THAT(tj, Contains("\"sweep\": \"tiny\""));

    const std::string rep = read_file(out / "report.md");
    for (const char* k : {"## Runs", "## Transitions", "≈ 2000", "≈ 200", "## eta", "## Figures",
                          "## Options", "6 complete runs used at 3 values"})
        CHECK_THAT(rep, Contains(k));

    // Figures: data and scripts always, PNGs when gnuplot works.
    for (const char* f : {"fig1_fields", "fig2_map", "order_parameters", "fig_indicators",
                          "fig_eta", "fig_particles"}) {
        INFO(f);
        CHECK(fs::exists(out / (std::string(f) + ".gp")));
        if (gnuplot_check().ok) {
            CHECK(is_png((out / (std::string(f) + ".png")).string(), 1000));
            CHECK_THAT(rep, Contains(std::string("](") + f + ".png)"));
        }
    }
    for (const char* f : {"fig2_ux_surface.dat", "fig2_uy_bulk.dat", "indicators_mean.dat",
                          "fig_eta.dat", "fig_particles.dat", "fig_walls.dat",
                          "order_parameters.dat", "order_parameters_columns.dat"})
        CHECK(fs::exists(out / f));
    if (!gnuplot_check().ok) CHECK_THAT(rep, Contains("Figures skipped"));
    if (gnuplot_check().ok) {
        // The order parameters beside the column maps: listed right after fig2_map.
        const auto map = rep.find("](fig2_map.png)"), ord = rep.find("](order_parameters.png)");
        REQUIRE(map != std::string::npos);
        REQUIRE(ord != std::string::npos);
        CHECK(ord > map);
        CHECK(rep.find("](fig_indicators.png)") > ord);
    }
    // order_parameters.dat holds topology.csv's own cells for every seed-pooled point.
    {
        std::string csv;
        for (const std::string& l : lines_of(read_file(out / "topology.csv")))
            if (!l.empty() && l[0] != '#') csv += l + "\n";
        const auto table = gs::text::parse_csv(csv);
        REQUIRE(table.size() > 1);
        const std::vector<std::string>& head = table.front();
        auto col = [&](const std::string& name) {
            const auto it = std::find(head.begin(), head.end(), name);
            REQUIRE(it != head.end());
            return static_cast<std::size_t>(it - head.begin());
        };
        std::vector<std::vector<std::string>> points;
        for (std::size_t i = 1; i < table.size(); ++i)
            if (table[i][col("level")] == "point") points.push_back(table[i]);
        std::vector<std::string> names; // the data file's columns, from its header line
        std::vector<std::vector<std::string>> dat;
        for (const std::string& l : lines_of(read_file(out / "order_parameters.dat"))) {
            std::istringstream ls(l.rfind("# gamma_n ", 0) == 0 ? l.substr(2) : l);
            std::vector<std::string> cells;
            for (std::string c; ls >> c;)
                cells.push_back(c);
            if (l.rfind("# gamma_n ", 0) == 0)
                names = cells;
            else if (!l.empty() && l[0] != '#')
                dat.push_back(cells);
        }
        REQUIRE(names.size() == 11);
        REQUIRE(dat.size() == 3);
        REQUIRE(points.size() == dat.size());
        const std::map<std::string, std::string> in_table = {{"gamma_n", "gamma_n"},
                                                             {"seeds", "seed_or_seeds"},
                                                             {"G_surface", "G_surface"},
                                                             {"G_surface_se", "G_surface_se"},
                                                             {"G_bulk", "G_bulk"},
                                                             {"G_bulk_se", "G_bulk_se"},
                                                             {"area_surface", "area_surface"},
                                                             {"area_bulk", "area_bulk"},
                                                             {"boundary_depth", "boundary_depth"},
                                                             {"dominance", "dominance"}};
        for (std::size_t i = 0; i < dat.size(); ++i) {
            REQUIRE(dat[i].size() == names.size());
            for (std::size_t k = 0; k < names.size(); ++k) {
                const auto it = in_table.find(names[k]);
                if (it == in_table.end()) continue; // dominance_se: not a column of the table
                INFO("gamma_n " << dat[i][0] << ", " << names[k]);
                CHECK(dat[i][k] == points[i][col(it->second)]);
            }
        }
        CHECK(names.back() == "dominance_se");
    }

    // The kernel variant, without figures.
    const fs::path kout = dir / "analysis_kernel";
    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--kernel", "gaussian", "--kernel-width",
                     "1.5", "--no-figures", "--out", kout.string()}) == 0);
    const std::string kruns = read_file(kout / "runs.csv");
    // The cutoff's default is 3 widths (changed by design from a fixed 3 cm, which cut a
    // 1.5 cm Gaussian at 2 sigma); the method names the weighting.
    CHECK_THAT(kruns, Contains("# method: kernel gaussian width 1.5 cm cutoff auto (3 widths) "
                               "(mass-weighted; binning: number-weighted)"));
    CHECK_THAT(kruns, Contains(",kernel gaussian width 1.5 cm cutoff 4.5 cm (mass-weighted; "
                               "binning: number-weighted)"));
    CHECK_THAT(read_file(kout / "profiles.csv"), Contains("kernel.width=1.5 (flag)"));
    CHECK_THAT(read_file(kout / "report.md"), Contains("Figures skipped: disabled by the options"));
    CHECK_FALSE(fs::exists(kout / "fig2_map.png"));
    CHECK(fs::exists(kout / "fig2_map.gp"));

    // gnuplot "missing": forced by the environment.
    const fs::path nout = dir / "analysis_nognuplot";
    ::setenv("GS_NO_GNUPLOT", "1", 1);
    const int rc = analyze({"analyze", dir.string(), "--quiet", "--out", nout.string()});
    ::unsetenv("GS_NO_GNUPLOT");
    REQUIRE(rc == 0);
    CHECK_THAT(read_file(nout / "report.md"),
               Contains("Figures skipped: disabled by the environment (GS_NO_GNUPLOT=1)"));
    CHECK(fs::exists(nout / "transitions.json"));
    CHECK(fs::exists(nout / "eta.csv"));
    for (const auto& e : fs::directory_iterator(nout))
        CHECK(e.path().extension() != ".png");

    // Options are checked against the study's scene.
    CHECK_THROWS_WITH(analyze({"analyze", dir.string(), "--quiet", "--surface-x", "45", "--out",
                               (dir / "analysis_bad").string()}),
                      Contains("columns.surface_x"));
    CHECK_THROWS_WITH(analyze({"analyze", dir.string(), "--quiet", "--cell", "3", "--out",
                               (dir / "analysis_bad").string()}),
                      Contains("not a whole multiple"));
}

TEST_CASE("analysis: failed, partial and foreign runs are left out and named") {
    ScratchDir tmp("gs_messy_study");
    const fs::path dir = tmp.path() / "study";
    copy_study(dir);
    const fs::path runs = dir / "runs";
    // A failed run: only run.failed.h5.
    {
        fs::create_directories(runs / "failed");
        gs::engine::io::RunFileWriter w((runs / "failed" / "run.h5").string());
        w.create_group("/provenance");
        w.attr("/provenance", "status", std::string("failed"));
        w.attr("/provenance", "error", std::string("stability guard: overlap 0.95 R"));
        w.commit((runs / "failed" / "run.failed.h5").string());
    }
    // A partial run: only its temporary file.
    fs::create_directories(runs / "partial");
    std::ofstream(runs / "partial" / "run.h5.tmp") << "not finished";
    // A run.h5 without the completion marker.
    {
        fs::create_directories(runs / "nomarker");
        gs::engine::io::RunFileWriter w((runs / "nomarker" / "run.h5").string());
        w.create_group("/provenance");
        w.attr("/provenance", "status", std::string("running"));
        w.commit();
    }
    // Foreign: another sweep; another scene name; the same sweep with another drive.
    gs::engine::Scene s = tiny_scene(1000, 21);
    s.schedule.averaged_cycles = 2;
    s.schedule.transient_cycles = 1;
    s.output.block_cycles = 1;
    s.output.snapshot_every = 0;
    run_into(runs, "other_sweep", s, "other", "0");
    gs::engine::Scene named = s;
    named.name = "elsewhere";
    run_into(runs, "other_scene", named, "tiny", "0");
    // Not a folder, and an empty folder.
    std::ofstream(runs / "stray.txt") << "x";
    fs::create_directories(runs / "empty");

    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--no-figures"}) == 0);
    const fs::path out = dir / "analysis";
    CHECK(data_rows(out / "runs.csv") == 6);
    const std::string lo = read_file(out / "left_out.csv");
    CHECK(data_rows(out / "left_out.csv") == 7);
    CHECK_THAT(lo, Contains("run.failed.h5,\"failed run: stability guard: overlap 0.95 R\""));
    CHECK_THAT(lo, Contains("run.h5.tmp,\"partial: temporary file"));
    CHECK_THAT(lo, Contains("nomarker/run.h5,\"not a result: /provenance complete != 1 (status "
                            "'running')\""));
    CHECK_THAT(lo, Contains("other_sweep/run.h5,\"foreign: sweep 'other' (study: 'tiny')\""));
    CHECK_THAT(lo, Contains("other_scene/run.h5,\"foreign: scene 'elsewhere' (study: 'small')\""));
    CHECK_THAT(lo, Contains("stray.txt,\"not a run folder\""));
    CHECK_THAT(lo, Contains("empty,\"no run.h5 in the run folder\""));
    const std::string rep = read_file(out / "report.md");
    CHECK_THAT(rep, Contains("7 left out"));
    CHECK_THAT(rep, Contains("foreign: sweep 'other'"));
    CHECK_THAT(rep, Contains("6 complete runs used"));
    CHECK_THAT(read_file(out / "transitions.json"), Contains("\"left_out\""));

    // A run of the same sweep and scene name whose scene differs beyond gamma_n and seed.
    gs::engine::Scene driven = s;
    driven.drive.amplitude = 3;
    run_into(runs, "other_drive", driven, "tiny", "0");
    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--no-figures", "--bootstrap", "50"}) ==
            0);
    CHECK_THAT(read_file(out / "left_out.csv"),
               Contains("other_drive/run.h5,\"foreign: scene differs from the study's beyond "
                        "material.gamma_n and seed (amplitude: 3"));
}

TEST_CASE("analysis: a run of another sweep that the study's index.csv lists is the study's") {
    // Runs are content-addressed: `study run` takes a finished run of the same scene and seed in
    // its folder as its own (copied from another study, or shared by two sweeps), and lists it in
    // index.csv; the analysis uses it. One not listed stays foreign.
    ScratchDir tmp("gs_shared_study");
    const fs::path dir = tmp.path() / "study";
    copy_study(dir);
    const fs::path runs = dir / "runs";
    gs::engine::Scene s = tiny_scene(1000, 31);
    run_into(runs, "shared", s, "other", "0");
    run_into(runs, "unlisted", tiny_scene(1000, 32), "other", "0");
    std::string index = "id,material.gamma_n,replica,seed,state,wall_seconds,error\n";
    for (const auto& e : fs::directory_iterator(runs))
        if (e.path().filename() != "unlisted")
            index += e.path().filename().string() + ",1000,0,1,done,1,\n";
    std::ofstream(dir / "index.csv") << index;
    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--no-figures", "--bootstrap", "50"}) ==
            0);
    const fs::path out = dir / "analysis";
    CHECK(data_rows(out / "runs.csv") == 7); // the tiny study's 6 and the shared run
    CHECK_THAT(read_file(out / "runs.csv"), Contains("shared"));
    const std::string lo = read_file(out / "left_out.csv");
    CHECK_THAT(lo, Contains("unlisted/run.h5,\"foreign: sweep 'other' (study: 'tiny')\""));
    CHECK_THAT(lo, !Contains("shared/run.h5"));
}

TEST_CASE("analysis: study analyze input errors and help") {
    ScratchDir tmp("gs_bad_study");
    CHECK_THROWS_AS(analyze({"analyze", (tmp.path() / "nothere").string()}), gs::InputError);
    CHECK_THROWS_WITH(analyze({"analyze", tmp.str()}), Contains("no runs/ folder"));
    fs::create_directories(tmp.path() / "runs" / "a");
    std::ofstream(tmp.path() / "runs" / "a" / "run.h5.tmp") << "x";
    CHECK_THROWS_WITH(analyze({"analyze", tmp.str()}),
                      Contains("no complete run to analyse") && Contains("partial"));
    CHECK_THROWS_AS(analyze({"analyze", tmp.str(), "--frobnicate"}), gs::InputError);
    CHECK_THROWS_AS(analyze({"analyze", tmp.str(), "--kernel", "tophat"}), gs::InputError);
    std::ofstream(tmp.path() / "sweep.yaml") << "name: x\nanalysis:\n  colums: {bulk_x: 3}\n";
    CHECK_THROWS_WITH(analyze({"analyze", tmp.str()}),
                      Contains("sweep.yaml:3: key 'analysis.colums': unknown key"));
    StdoutCapture cap;
    CHECK(analyze({"analyze", "--help"}) == 0);
    const std::string help = cap.text();
    CHECK_THAT(help, Contains("--bootstrap-seed"));
    CHECK_THAT(help, Contains("--kernel"));
}

TEST_CASE("analysis: the first blocks and seed subsets of a tiny study, and its convergence "
          "report") {
    const fs::path dir = tiny_study();
    ScratchDir tmp("gs_conv_study");
    // One block of two and one seed of two: the damping analysis runs on the shorter data and
    // records the options in its outputs.
    const fs::path one = tmp.path() / "one";
    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--no-figures", "--blocks", "1", "--seeds",
                     "1", "--out", one.string()}) == 0);
    CHECK(data_rows(one / "runs.csv") == 3); // replica 0 at each of the three gamma_n
    const std::string runs = read_file(one / "runs.csv");
    CHECK_THAT(runs, Contains("blocks=1 (flag)") && Contains("seeds=1 (flag)"));
    CHECK_THAT(runs, Contains("first 1 of 2 blocks"));
    // More blocks than a run stores: refused, naming the run file.
    CHECK_THROWS_WITH(analyze({"analyze", dir.string(), "--quiet", "--no-figures", "--blocks", "3",
                               "--out", (tmp.path() / "three").string()}),
                      Contains("run.h5") && Contains("requested, the run stores 2"));
    // The convergence kind over blocks 1, 2 and seeds 2 (the tiny study has 3 gamma_n, too few
    // for a step fit, so those rows are "insufficient data" everywhere; the files and the
    // settings are what is checked here, the rules in test_convergence.cpp).
    const fs::path conv = tmp.path() / "conv";
    REQUIRE(analyze({"analyze", dir.string(), "--quiet", "--kind", "convergence",
                     "--convergence-blocks", "1,2", "--out", conv.string()}) == 0);
    const std::string csv = read_file(conv / "convergence.csv");
    CHECK_THAT(csv, Contains("convergence.blocks=1,2 (flag)"));
    CHECK_THAT(csv, Contains("gamma_2_flow,step fit,1,2,2,insufficient data"));
    CHECK_THAT(csv, Contains("wall_flow,diagnostic,2,4,2,"));
    CHECK(data_rows(conv / "steps.csv") > 0);
    CHECK_THAT(read_file(conv / "report.md"), Contains("| gamma_1_flow | step fit |"));
    CHECK_THROWS_WITH(analyze({"analyze", dir.string(), "--quiet", "--kind", "convergence",
                               "--convergence-seeds", "2,3", "--out", conv.string()}),
                      Contains("convergence.seeds") && Contains("2 .. 2"));
}
