// Sensitivity analysis (analysis/sensitivity): runs differing in a model option besides gamma_n
// and the seed are grouped into variants labelled by the differing keys, with per-point
// indicators, the wall-column flow and the regime; failed runs are counted with their variant.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/cli/commands.hpp"
#include "analysis/sensitivity/sensitivity.hpp"
#include "capture.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace fs = std::filesystem;
using namespace gs::analysis;
using namespace gs::analysis::test;

namespace {

/// The small scene, shortened, as run n of a study folder (runs/r<n>/run.h5 of sweep "sens").
gs::engine::Scene small_scene(int transient, int averaged, int block) {
    gs::engine::Scene s =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.schedule.transient_cycles = transient;
    s.schedule.averaged_cycles = averaged;
    s.output.block_cycles = block;
    return s;
}

void run_into(const ScratchDir& dir, int n, const gs::engine::Scene& s) {
    std::string id = "r";
    id += std::to_string(n);
    fs::create_directories(dir.path() / "runs" / id);
    gs::engine::RunOptions o;
    o.out_file = (dir.path() / "runs" / id / "run.h5").string();
    o.provenance = {{"sweep", "sens"}, {"run_id", id}};
    gs::engine::run_scene(s, o);
}

} // namespace

TEST_CASE("sensitivity: variants, their labels and per-point rows", "[sensitivity]") {
    ScratchDir dir("gs_sens");
    int n = 0;
    for (const auto law : {gs::engine::TangentialLaw::haff_werner, gs::engine::TangentialLaw::none})
        for (const std::uint64_t seed : {1, 2}) {
            gs::engine::Scene s = small_scene(1, 4, 2);
            s.material.tangential = law;
            s.seed = seed;
            run_into(dir, n++, s);
        }
    AnalysisOptions o;
    SensitivityStudy st = analyse_sensitivity(dir.str(), o, nullptr);
    REQUIRE(st.varied == std::vector<std::string>{"material.tangential"});
    REQUIRE(st.labels.size() == 2);
    CHECK((st.labels[0] == "material.tangential=haff_werner" ||
           st.labels[0] == "material.tangential=none"));
    CHECK(st.labels[0] != st.labels[1]);
    REQUIRE(st.rows.size() == 2);
    for (const SensitivityRow& r : st.rows) {
        CHECK(r.runs == 2);
        CHECK(r.failed == 0);
        CHECK(std::isfinite(r.S));
        CHECK(std::isfinite(r.S_se));
        CHECK(std::isfinite(r.uy_wall));
        CHECK(r.surface > 5);
        CHECK((r.wall_flow == "up" || r.wall_flow == "down" || r.wall_flow == "unclear"));
        CHECK(!r.regime.empty());
    }
    write_sensitivity(st);
    CHECK(fs::exists(dir.path() / "analysis" / "sensitivity.csv"));
    CHECK(fs::exists(dir.path() / "analysis" / "report.md"));
    // Through `study analyze`, chosen by the sweep file's analysis block.
    fs::remove_all(dir.path() / "analysis");
    std::ofstream(dir.path() / "sweep.yaml") << "name: sens\nanalysis:\n  kind: sensitivity\n";
    {
        StdoutCapture cap;
        Args a({"analyze", dir.str(), "--quiet"});
        CHECK(analyze_command(a.argc(), a.argv()) == 0);
    }
    CHECK(fs::exists(dir.path() / "analysis" / "sensitivity.csv"));
}

TEST_CASE("sensitivity: labels name the departures from the most common values", "[sensitivity]") {
    // Three variants, one change each from A: B without friction, C with mu = 0.3. Every key's
    // most common value is A's, so A is "reference" and listed first, and B and C name only
    // their one change, with numbers in short form.
    ScratchDir dir("gs_sens_ref");
    struct V {
        gs::engine::TangentialLaw law;
        double mu;
    };
    int n = 0;
    for (const V v :
         {V{gs::engine::TangentialLaw::none, 0.5}, V{gs::engine::TangentialLaw::haff_werner, 0.3},
          V{gs::engine::TangentialLaw::haff_werner, 0.5}}) {
        gs::engine::Scene s = small_scene(0, 2, 1);
        s.material.tangential = v.law;
        s.material.mu = v.mu;
        run_into(dir, n++, s);
    }
    AnalysisOptions o;
    const SensitivityStudy st = analyse_sensitivity(dir.str(), o, nullptr);
    CHECK(st.varied == std::vector<std::string>{"material.mu", "material.tangential"});
    CHECK(st.reference ==
          std::vector<std::string>{"material.mu=0.5", "material.tangential=haff_werner"});
    CHECK(st.labels ==
          std::vector<std::string>{"reference", "material.mu=0.3", "material.tangential=none"});
    REQUIRE(st.rows.size() == 3);
    for (std::size_t k = 0; k < 3; ++k)
        CHECK(st.rows[k].variant == static_cast<int>(k));
}
