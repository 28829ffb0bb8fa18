// The study analysis kind sensitivity-global (analysis/gsa/global_study): response names and
// their errors, quantile bins, responses read from a synthetic run file (attributes, datasets,
// ledger rates), the topology order parameters against the damping analysis, and a small rank study
// of real tiny runs with a failed and a missing run whose gsa.csv equals the indices of gsa_tables
// on the files it wrote.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "analysis/cli/commands.hpp"
#include "analysis/cli/options.hpp"
#include "analysis/gsa/global_study.hpp"
#include "analysis/report/pipeline.hpp"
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

gsa::Table table_of(const fs::path& p) {
    const auto rows = gs::text::parse_csv(read_file(p));
    gsa::Table t;
    t.header = rows.front();
    t.rows.assign(rows.begin() + 1, rows.end());
    return t;
}

} // namespace

TEST_CASE("sensitivity-global: response names", "[gsa-study]") {
    using R = gsa::ResponseSpec;
    CHECK(gsa::parse_response("uy_wall").kind == R::indicator);
    CHECK(gsa::parse_response("regime").kind == R::indicator);
    CHECK(gsa::parse_response("diss_tangential").kind == R::ledger);
    const R a = gsa::parse_response("/provenance@wall_seconds");
    CHECK(a.kind == R::attr);
    CHECK(a.object == "/provenance");
    CHECK(a.attribute == "wall_seconds");
    CHECK(!a.indexed);
    const R b = gsa::parse_response("/h5md@version[1]");
    CHECK(b.kind == R::attr);
    CHECK(b.indexed);
    CHECK(b.index == 1);
    const R c = gsa::parse_response("/observables/energy/residual[-1]");
    CHECK(c.kind == R::dataset);
    CHECK(c.path == "/observables/energy/residual");
    CHECK(c.index == -1);
    CHECK_THROWS_WITH(gsa::parse_response("speed"),
                      Contains("response 'speed': expected one of S, R, D"));
    CHECK_THROWS_WITH(gsa::parse_response("/provenance@"), Contains("attribute name"));
    CHECK_THROWS_WITH(gsa::parse_response("/a/b[x]"), Contains("integer index"));
    CHECK(gsa::default_responses() ==
          std::vector<std::string>{"S", "D", "uy_wall", "surface", "regime"});
}

TEST_CASE("sensitivity-global: responses in the analysis block and as flags", "[gsa-study]") {
    AnalysisOptions o;
    apply_analysis_block(o,
                         "name: x\nanalysis:\n  kind: sensitivity-global\n  responses: [S, "
                         "/provenance@steps]\n  gsa: {method: rank, confidence: 0.9}\n",
                         "sweep.yaml");
    CHECK(o.kind == "sensitivity-global");
    CHECK(o.responses == std::vector<std::string>{"S", "/provenance@steps"});
    CHECK(o.gsa_method == "rank");
    CHECK(o.gsa_confidence == 0.9);
    AnalysisOptions p;
    apply_analysis_block(p, "analysis:\n  responses: 'uy_wall, regime'\n", "sweep.yaml");
    CHECK(p.responses == std::vector<std::string>{"uy_wall", "regime"});
    CHECK_THROWS_WITH(apply_analysis_block(p, "analysis:\n  responses: [S, speed]\n", "sw.yaml"),
                      Contains("sw.yaml:2") && Contains("response 'speed'"));
    CHECK_THROWS_WITH(apply_analysis_block(p, "analysis:\n  gsa: {method: sobol}\n", "sw.yaml"),
                      Contains("'morris', 'saltelli' or 'rank'"));
    CHECK_THROWS_WITH(apply_analysis_block(p, "analysis:\n  kind: global\n", "sw.yaml"),
                      Contains("'sensitivity-global'"));
    CHECK(split_names(" a, b ,,c") == std::vector<std::string>{"a", "b", "c"});
}

TEST_CASE("sensitivity-global: quantile bins", "[gsa-study]") {
    // At most `bins` distinct values: one bin per value, in order.
    CHECK(gsa::quantile_bins({3, 1, 3, 2}, 4) == std::vector<int>{2, 0, 2, 1});
    // Eight distinct values into four bins of two; a value on an edge goes to the lower bin.
    CHECK(gsa::quantile_bins({8, 7, 6, 5, 4, 3, 2, 1}, 4) ==
          std::vector<int>{3, 3, 2, 2, 1, 1, 0, 0});
    const std::vector<int> b = gsa::quantile_bins({1, 2, 3, 4, 5}, 2);
    CHECK(b == std::vector<int>{0, 0, 0, 1, 1}); // the median 3 is the edge
}

TEST_CASE("sensitivity-global: responses from a synthetic run file", "[gsa-study]") {
    ScratchDir dir("gs_gsa_resp");
    const std::string path = (dir.path() / "run.h5").string();
    {
        gs::engine::io::RunFileWriter w(path);
        w.create_group("/provenance");
        w.attr("/provenance", "wall_seconds", 1.25);
        w.attr("/provenance", "host", std::string("box"));
        const double version[2] = {1, 7};
        w.create_group("/h5md");
        w.attr("/h5md", "version", std::span<const double>(version, 2));
        // Ledger: 4 rows at t = 0, 0.1, 0.2, 0.3 s (f = 10 Hz, 1 transient cycle): the rate over
        // the averaged cycles is (D(0.3) - D(0.1)) / 0.2.
        const std::vector<double> t = {0, 0.1, 0.2, 0.3}, dn = {0, 5, 9, 17}, dt = {0, 1, 2, 3},
                                  ww = {0, 10, 30, 50};
        w.write("/observables/energy/time", t, {});
        w.write("/observables/energy/dissipated_normal", dn, {});
        w.write("/observables/energy/dissipated_tangential", dt, {});
        w.write("/observables/energy/wall_work", ww, {});
        const std::vector<double> one = {42.5};
        w.write("/observables/scalar", one, {});
        w.write_string("/parameters/note", "text value");
        w.commit();
    }
    RunRecord rec;
    rec.path = path;
    rec.scene.drive.frequency = 10;
    rec.scene.schedule.transient_cycles = 1;
    std::vector<gsa::ResponseSpec> rs;
    for (const char* n : {"/provenance@wall_seconds", "/provenance@host", "/h5md@version[1]",
                          "/h5md@version[-2]", "/provenance@missing", "diss_normal",
                          "diss_tangential", "wall_power", "/observables/scalar",
                          "/observables/energy/time[-1]", "/parameters/note", "/nothing/here"})
        rs.push_back(gsa::parse_response(n));
    const std::vector<std::string> v = gsa::run_responses(rec, rs, AnalysisOptions{});
    REQUIRE(v.size() == rs.size());
    CHECK(v[0] == "1.25");
    CHECK(v[1] == "box");
    CHECK(v[2] == "7");
    CHECK(v[3] == "1");
    CHECK(v[4].empty());
    CHECK(std::stod(v[5]) == Approx(60.0));
    CHECK(std::stod(v[6]) == Approx(10.0));
    CHECK(std::stod(v[7]) == Approx(200.0));
    CHECK(v[8] == "42.5");
    CHECK(v[9] == "0.3");
    CHECK(v[10] == "text value");
    CHECK(v[11].empty());
    // A dataset of several values needs an index.
    CHECK_THROWS_WITH(gsa::run_responses(rec, {gsa::parse_response("/observables/energy/time")},
                                         AnalysisOptions{}),
                      Contains("has 4 values; name one element"));
}

TEST_CASE("sensitivity-global: a rank study with a failed and a missing run", "[gsa-study]") {
    ScratchDir dir("gs_gsa_study");
    gs::engine::Scene base =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
    base.schedule.transient_cycles = 1;
    base.schedule.averaged_cycles = 2;
    const std::vector<double> mu = {0.2, 0.35, 0.5, 0.65, 0.8, 0.3};
    std::string design = "id,seed,replica,block,material.mu\n";
    for (std::size_t k = 0; k < mu.size(); ++k) {
        const std::string id = std::string("r").append(std::to_string(k));
        gs::engine::Scene s = base;
        s.material.mu = mu[k];
        fs::create_directories(dir.path() / "runs" / id);
        gs::engine::RunOptions o;
        o.out_file = (dir.path() / "runs" / id / "run.h5").string();
        o.provenance = {{"sweep", "g"}, {"run_id", id}};
        gs::engine::run_scene(s, o);
        design += id + ",1,0,," + std::to_string(mu[k]) + "\n";
    }
    // rf: a failed run (a run file under the failed name); rm: not run at all.
    fs::create_directories(dir.path() / "runs" / "rf");
    fs::copy_file(dir.path() / "runs" / "r0" / "run.h5",
                  dir.path() / "runs" / "rf" / "run.failed.h5");
    design += "rf,1,0,,0.45\nrm,1,0,,0.55\n";
    std::ofstream(dir.path() / "design.csv") << design;

    AnalysisOptions o;
    o.responses = {"uy_wall", "S", "regime", "/provenance@steps"};
    o.figures = false;
    o.bootstrap = 50;
    gsa::GlobalStudy st = gsa::analyse_global(dir.str(), o, nullptr);
    CHECK(st.runs == 6);
    CHECK(st.failed == 1);
    CHECK(st.missing == 1);
    REQUIRE(st.failures.size() == 2);
    CHECK_THAT(st.failures[0], Contains("rf: "));
    CHECK_THAT(st.failures[1], Contains("rm: missing"));
    gsa::write_global(st, nullptr);
    const fs::path a = dir.path() / "analysis";
    const gsa::Table resp = table_of(a / "responses.csv");
    CHECK(resp.header ==
          std::vector<std::string>{"id", "uy_wall", "S", "regime", "/provenance@steps"});
    REQUIRE(resp.rows.size() == 8);
    CHECK(resp.rows[6] == std::vector<std::string>{"rf", "", "", "", ""});
    CHECK(resp.rows[7] == std::vector<std::string>{"rm", "", "", "", ""});
    for (std::size_t k = 0; k < 6; ++k) {
        CHECK(std::isfinite(std::stod(resp.rows[k][1])));
        CHECK(!resp.rows[k][3].empty());
        CHECK(std::stol(resp.rows[k][4]) > 0);
    }
    // gsa.csv: the indices of gsa_tables on the two files as written.
    gsa::TableOptions to;
    to.bootstrap = 50;
    const gsa::TableResult r = gsa::gsa_tables(table_of(dir.path() / "design.csv"), resp, to);
    CHECK(r.method == "rank");
    CHECK(r.responses == std::vector<std::string>{"uy_wall", "S", "/provenance@steps"});
    CHECK(read_file(a / "gsa.csv") == gsa::gsa_csv(r));
    // classes.csv: one bin per value of mu (6 distinct values > 4 bins: quantile bins), the
    // fractions of each bin summing to 1 over the classes.
    const gsa::Table cls = table_of(a / "classes.csv");
    CHECK(cls.header == std::vector<std::string>{"response", "factor", "bin", "lo", "hi", "runs",
                                                 "class", "count", "fraction"});
    std::map<std::string, double> sum;
    std::map<std::string, int> runs;
    for (const auto& row : cls.rows) {
        CHECK(row[0] == "regime");
        sum[row[2]] += std::stod(row[8]);
        runs[row[2]] = std::stoi(row[5]);
    }
    CHECK(sum.size() == 4);
    int total = 0;
    for (const auto& [bin, s] : sum) {
        CHECK(s == Approx(1.0));
        total += runs[bin];
    }
    CHECK(total == 6);
    const std::string report = read_file(a / "report.md");
    CHECK_THAT(report, Contains("8 distinct runs: 6 complete, 1 failed, 1 missing"));
    CHECK_THAT(report, Contains("study gsa --design "));
    CHECK_THAT(report, Contains("failed run rf: "));
    CHECK_THAT(report, Contains("figures skipped"));
    CHECK(!fs::exists(a / "fig_scatter_uy_wall.png"));
    CHECK(fs::exists(a / "fig_scatter_uy_wall.gp"));
    CHECK(fs::exists(a / "scatter.dat"));

    // Through `study analyze`, chosen by the sweep file's analysis block.
    fs::remove_all(a);
    std::ofstream(dir.path() / "sweep.yaml")
        << "name: g\nanalysis:\n  kind: sensitivity-global\n  responses: [D, surface]\n"
           "  figures: false\n  bootstrap: {count: 20}\n";
    {
        StdoutCapture cap;
        Args args({"analyze", dir.str(), "--quiet"});
        CHECK(analyze_command(args.argc(), args.argv()) == 0);
    }
    CHECK(table_of(a / "responses.csv").header == std::vector<std::string>{"id", "D", "surface"});
    // A response named twice is refused.
    AnalysisOptions twice = o;
    twice.responses = {"S", "D", "S"};
    CHECK_THROWS_WITH(gsa::analyse_global(dir.str(), twice, nullptr),
                      Contains("response 'S' is named twice"));
    // Without design.csv: an input error naming it.
    fs::remove(dir.path() / "design.csv");
    CHECK_THROWS_AS(gsa::analyse_global(dir.str(), o, nullptr), gs::InputError);
}

TEST_CASE("sensitivity-global: the topology's order parameters equal the damping analysis's",
          "[gsa-study]") {
    // Two tiny runs at gamma_n = 1e3 and 1e2 (1 + 40 cycles, under a second): the responses
    // dominance, G_bulk, G_surface and regime_topology of each run are the run-level values the
    // damping analysis reports (topology.csv), and dominance = (G_s - G_b) / (G_s + G_b) as
    // defined.
    ScratchDir dir("gs_gsa_topo");
    gs::engine::Scene base =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
    base.schedule.transient_cycles = 1;
    base.schedule.averaged_cycles = 40;
    for (const double g : {1e3, 1e2}) {
        gs::engine::Scene s = base;
        s.material.gamma_n = g;
        const std::string id = std::string("g").append(std::to_string(static_cast<int>(g)));
        fs::create_directories(dir.path() / id);
        gs::engine::RunOptions o;
        o.out_file = (dir.path() / id / "run.h5").string();
        o.provenance = {{"sweep", "t"}, {"run_id", id}};
        gs::engine::run_scene(s, o);
    }
    AnalysisOptions o;
    o.figures = false;
    o.bootstrap = 20;
    const AnalysisResults r = analyse_study(dir.str(), o);
    REQUIRE(r.runs.size() == 2);
    std::vector<gsa::ResponseSpec> rs;
    for (const char* n : {"dominance", "G_bulk", "G_surface", "regime_topology"})
        rs.push_back(gsa::parse_response(n));
    for (const RunAnalysis& a : r.runs) {
        const std::vector<std::string> v = gsa::run_responses(a.run, rs, r.options);
        REQUIRE(v.size() == 4);
        REQUIRE(!v[0].empty());
        const double q = std::stod(v[0]), gb = std::stod(v[1]), gs_ = std::stod(v[2]);
        // The cells are shortest round-trip decimals: equal to the doubles.
        CHECK(q == a.topo.dominance);
        CHECK(gb == a.topo.gamma_bulk);
        CHECK(gs_ == a.topo.gamma_surface);
        CHECK(v[3] == a.topo.regime);
        CHECK(q >= -1.0);
        CHECK(q <= 1.0);
        REQUIRE(gb + gs_ > 0); // 40 cycles: both runs have a psi extremum (not all zero)
        CHECK(q == Approx((gs_ - gb) / (gs_ + gb)).margin(1e-12));
    }
}
