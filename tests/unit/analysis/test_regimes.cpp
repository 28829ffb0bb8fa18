// The topology classifier inside the study analysis (analysis/report/regimes.hpp): its input from
// a synthetic averaged field (the sign convention and the fold end to end), the pooling of seeds
// with the seed-scatter ratio kappa, and the reasons given where the columns disagree.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/fields/surface.hpp"
#include "analysis/flow/regimes.hpp"
#include "synthetic.hpp"

using namespace gs::analysis;
namespace t = gs::analysis::test;

namespace {

Topology classify_field(const t::StreamFn& psi, double noise, std::uint64_t seed) {
    t::SynthSpec s;
    s.noise = noise;
    s.seed = seed;
    const Field f = t::synth_field(s, psi);
    const std::vector<double> h = surface_heights(f, SurfaceSpec{0.5, 6.0});
    return classify_topology(topology_input(f, h, 6.0), TopologySpec{});
}

} // namespace

TEST_CASE("regimes: the synthetic roll fields classify through the measured stream function") {
    // The four patterns of docs/model.md §5.2 as fields (u from the analytic psi, flux j = rho
    // u), through stream.hpp's integral and fold: the classifier sees the measured psi. Noise:
    // se(u) = 0.05 cm per interval against peak |u| of about 1.
    struct C {
        t::StreamFn psi;
        const char* regime;
    };
    const C cases[] = {{t::bulk_only, "bulk rolls only"},
                       {t::stacked, "coexisting"},
                       {t::surface_full, "surface rolls only"},
                       {t::surface_layer, "surface rolls only"}};
    std::uint64_t seed = 3;
    for (const C& c : cases) {
        const Topology top = classify_field(c.psi, 0.05, seed++);
        INFO(c.regime << ": " << top.regime << " " << top.reason);
        CHECK(top.regime == c.regime);
    }
    // No flow: none.
    const Topology quiet = classify_field([](double, double) { return 0.0; }, 0.05, 99);
    CHECK(quiet.regime == "none");
}

TEST_CASE("regimes: seed pooling averages psi and scales the block error by the seed scatter") {
    TopologyInput a;
    a.nx = 4;
    a.ny = 1;
    a.spacing = 1;
    a.surface.assign(4, 10.0);
    a.dof = 5;
    a.se.assign(4, 1.0);
    a.psi = {1, 2, 3, 4};
    TopologyInput b = a;
    b.psi = {3, 4, 5, 6}; // differs by 2 everywhere: sd = sqrt(2), sd / sqrt(2) = 1 per point
    double kappa = 0;
    const TopologyInput p = pool_topology_inputs({&a, &b}, kappa);
    CHECK(p.psi[0] == Approx(2));
    CHECK(p.psi[3] == Approx(5));
    // Block error of the mean sqrt(1 + 1) / 2 = 0.707; seed error 1: kappa = 1 / 0.707 = 1.414,
    // so the pooled error is 0.707 x 1.414 = 1.
    CHECK(kappa == Approx(std::sqrt(2.0)));
    CHECK(p.se[1] == Approx(1.0));
    CHECK(p.dof == Approx(10));
    // Seeds that scatter less than the blocks say: the block error stays (kappa < 1).
    b.psi = a.psi;
    const TopologyInput q = pool_topology_inputs({&a, &b}, kappa);
    CHECK(kappa == Approx(0.0));
    CHECK(q.se[1] == Approx(std::sqrt(2.0) / 2));
    // One seed: unchanged, kappa NaN.
    const TopologyInput one = pool_topology_inputs({&a}, kappa);
    CHECK(std::isnan(kappa));
    CHECK(one.se[0] == 1.0);
}

TEST_CASE("regimes: a surface roll that ends short of the column is named as the reason") {
    AnalysisOptions o;
    o.surface_x = 30;
    o.bulk_x = 10;
    o.column_width = 2;
    ColumnIndicators ind;
    ind.regime = "bulk rolls only";
    ind.surface = Presence::absent;
    ind.bulk = Presence::present;
    Topology top;
    top.regime = "coexisting";
    top.bulk = top.surface = "present";
    RollCell bulk, surf;
    bulk.kind = "bulk";
    bulk.x_min = 1;
    bulk.x_max = 45;
    surf.kind = "surface";
    surf.x_min = 1;
    surf.x_max = 19; // a deep bed's surface roll hugging the wall
    top.cells = {bulk, surf};
    const std::string why = regime_disagreement(ind, top, o);
    CHECK(why.find("does not reach the column x = 30") != std::string::npos);
    CHECK(why.find("ends at x = 19") != std::string::npos);
    // Reaching it: S named instead.
    top.cells[1].x_max = 35;
    CHECK(regime_disagreement(ind, top, o).find("S = ") != std::string::npos);
    // Agreement: empty.
    top.regime = "bulk rolls only";
    top.surface = "absent";
    CHECK(regime_disagreement(ind, top, o).empty());
}
