// The eta table (analysis/eta/eta_table.hpp): its columns against the theory library it is built
// on (tests/unit/theory checks that library against docs/model.md §2.2-2.4), a few §2.4 table
// values through the table, the engine collision against the exact ODE at the production step, the
// study's setup from a scene, and the `study eta` command.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/cli/commands.hpp"
#include "analysis/eta/eta_table.hpp"
#include "capture.hpp"
#include "engine/core/errors.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "theory/restitution.hpp"

using namespace gs::analysis;
using gs::analysis::test::Args;
using gs::analysis::test::StdoutCapture;

namespace {
EtaSetup paper_setup() {
    EtaSetup s;
    s.v = 2.0 * std::numbers::pi * 10.0 * 4.0;
    s.dt = 1e-5; // paper.yaml's step
    return s;
}
} // namespace

TEST_CASE("analysis: eta table columns are the theory values, side by side with the engine") {
    const EtaSetup st = paper_setup();
    for (const double g : {1e4, 2e3, 2e2}) {
        for (const bool wall : {false, true}) {
            const EtaRow r = eta_row(st, g, 1.0, 1.0, wall);
            const gs::theory::Contact c = gs::theory::sphere_pair(1e8, g, 2.0, 1.0, 1.0, wall);
            const double eps = gs::theory::exact_collision(c, st.v).eps;
            INFO("gamma_n " << g << (wall ? " wall" : " pair"));
            CHECK(r.kind == (wall ? "wall" : "pair"));
            CHECK(r.vstar == Approx(gs::theory::vstar(c, st.v)));
            CHECK(r.eps_exact == Approx(eps).epsilon(1e-12));
            CHECK(r.eta_exact == Approx(1 - eps * eps).epsilon(1e-12));
            CHECK(r.eta_paper == Approx(gs::theory::paper_eta(c, st.v)).epsilon(1e-12));
            CHECK(std::abs(r.eta_pade - r.eta_exact) < 2e-4); // Pade vs exact, v* <= 0.55
            // docs/model.md §2.5(c): the engine at the production dt within 1e-3 of the exact eps.
            CHECK(std::abs(r.eps_engine - r.eps_exact) < 1e-3);
            CHECK(r.eta_engine == Approx(1 - r.eps_engine * r.eps_engine));
        }
    }
    // Through the table: docs/model.md §2.4, gamma_n = 1e4, R = 1 against a wall: eta_c 0.394,
    // eta_P 0.533; gamma_n = 1e3, R = 1 pair: 0.067, 0.070.
    const EtaRow w = eta_row(st, 1e4, 1.0, 1.0, true);
    CHECK(w.eta_exact == Approx(0.394).margin(0.0005));
    CHECK(w.eta_paper == Approx(0.533).margin(0.0005));
    const EtaRow p = eta_row(st, 1e3, 1.0, 1.0, false);
    CHECK(p.eta_exact == Approx(0.067).margin(0.0005));
    CHECK(p.eta_paper == Approx(0.070).margin(0.0005));

    const std::vector<EtaRow> t = eta_table(st, {1e4, 1e3}, {0.6, 1.0, 1.4});
    REQUIRE(t.size() == 12);
    CHECK(t[0].point == "grid");
    // eta falls with gamma_n and with R (docs/model.md §2.4).
    CHECK(t[0].eta_exact > t[6].eta_exact);
    CHECK(t[0].eta_exact > t[4].eta_exact);
    const std::string row = eta_csv_row(t[0]), head = eta_csv_header();
    CHECK(std::count(row.begin(), row.end(), ',') == std::count(head.begin(), head.end(), ','));
}

TEST_CASE("analysis: eta setup takes the study's drive, material and resolved step") {
    const gs::engine::Scene s =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    const EtaSetup e = eta_setup(s);
    CHECK(e.v == Approx(2.0 * std::numbers::pi * s.drive.frequency * s.drive.amplitude));
    CHECK(s.drive.amplitude == 2.18);
    CHECK(e.y_eff == 1e8);
    CHECK(e.density == 2.0);
    CHECK(e.clamp);
    CHECK(e.integrator == gs::engine::IntegratorKind::verlet);
    CHECK(e.dt == 2e-5);
}

TEST_CASE("analysis: study eta prints the three etas for given values") {
    {
        StdoutCapture cap;
        Args a{"eta", "--gamma-n", "10000", "1000", "--r1", "1", "--wall"};
        REQUIRE(eta_command(a.argc(), a.argv()) == 0);
        const std::string out = cap.text();
        CHECK_THAT(out, Catch::Matchers::Contains("eta_exact"));
        CHECK_THAT(out, Catch::Matchers::Contains("sphere vs wall particle"));
        CHECK_THAT(out, Catch::Matchers::Contains("0.39")); // exact, 1e4 wall R = 1
        CHECK_THAT(out, Catch::Matchers::Contains("0.53")); // paper formula
    }
    {
        StdoutCapture cap;
        Args a{"eta", "--gamma-n", "2000", "--r1", "0.6", "--r2", "1.4", "--csv", "--no-engine"};
        REQUIRE(eta_command(a.argc(), a.argv()) == 0);
        const std::string out = cap.text();
        CHECK_THAT(out, Catch::Matchers::StartsWith(eta_csv_header()));
        CHECK_THAT(out, Catch::Matchers::Contains("grid,2000,pair,0.6,1.4"));
        CHECK_THAT(out, Catch::Matchers::Contains("nan")); // no engine column
    }
    {
        StdoutCapture cap;
        Args a{"eta", "--help"};
        CHECK(eta_command(a.argc(), a.argv()) == 0);
        CHECK_THAT(cap.text(), Catch::Matchers::Contains("--gamma-n"));
    }
    Args bad_r{"eta", "--r1", "-1"};
    CHECK_THROWS_AS(eta_command(bad_r.argc(), bad_r.argv()), gs::InputError);
    Args bad_opt{"eta", "--frobnicate"};
    CHECK_THROWS_AS(eta_command(bad_opt.argc(), bad_opt.argv()), gs::InputError);
    Args bad_int{"eta", "--integrator", "rk4"};
    CHECK_THROWS_AS(eta_command(bad_int.argc(), bad_int.argv()), gs::InputError);
}
