// Analysis of synthetic fields with known roll patterns (docs/model.md §5.2): surface location from
// the area fraction, column folding, the column indicators S, R, D and the stream-function
// pattern count, and the regime each gives for one bulk roll per half, stacked counter-rotating
// rolls and surface rolls only, exact and with noise; re-binning and seed pooling.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/fields/surface.hpp"
#include "analysis/flow/indicators.hpp"
#include "analysis/flow/stream.hpp"
#include "analysis/profiles/profiles.hpp"
#include "engine/core/errors.hpp"
#include "synthetic.hpp"

using namespace gs::analysis;
using namespace gs::analysis::test;

namespace {

struct Analysed {
    std::vector<double> surface;
    double h;
    FoldedColumn sc, bc;
    ColumnIndicators ind;
    Pattern pat;
};

// The per-run steps of the pipeline with the default options (columns at x = 10 and 30).
Analysed analyse(const Field& f) {
    Analysed a;
    a.surface = surface_heights(f, SurfaceSpec{});
    a.h = median_surface(a.surface);
    a.sc = folded_column(f, a.surface, 30, 2, Component::ux);
    a.bc = folded_column(f, a.surface, 10, 2, Component::uy);
    a.ind = column_indicators(a.sc, a.bc, f.grid.cell, IndicatorSpec{});
    a.pat = stream_pattern(f, a.h, PatternSpec{});
    return a;
}

} // namespace

TEST_CASE("analysis: surface is where the area fraction falls below half its bulk value") {
    SynthSpec s;
    for (const double h : {60.0, 41.3, 23.5}) {
        s.h = h;
        const Field f = synth_field(s, bulk_only);
        const std::vector<double> hs = surface_heights(f, SurfaceSpec{});
        REQUIRE(hs.size() == 50);
        // A step profile: the crossing lies at the top edge of the last bed cell.
        const double top_edge = std::ceil(h / 2.0) * 2.0;
        for (double x : hs)
            CHECK(x == Approx(top_edge).margin(1e-9));
        CHECK(median_surface(hs) == Approx(top_edge));
        CHECK(column_surface(f.grid, hs, 30, 2) == Approx(top_edge));
    }
    // A linear ramp phi = 0.8 (1 - y / 80): half of the bulk value near the bottom at y = 40.
    Field f = synth_field(SynthSpec{}, bulk_only);
    for (int iy = 0; iy < f.grid.ny; ++iy)
        for (int ix = 0; ix < f.grid.nx; ++ix)
            f.phi[f.grid.at(ix, iy)] = std::max(0.0, 0.8 * (1 - f.grid.y(iy) / 80.0));
    const double bulk = 0.8 * (1 - 7.0 / 80.0); // max 3-cell mean above y = 6: rows 5, 7, 9
    const double expect = 80.0 * (1 - 0.5 * bulk / 0.8);
    for (double x : surface_heights(f, SurfaceSpec{}))
        CHECK(x == Approx(expect).margin(1e-9));
}

TEST_CASE("analysis: columns fold the mirror image with u_x flipped and pool the samples") {
    const Field f = synth_field(SynthSpec{}, stacked);
    const std::vector<double> h = surface_heights(f, SurfaceSpec{});
    const FoldedColumn c = folded_column(f, h, 30, 2, Component::ux);
    CHECK(c.x_mirror == Approx(70));
    for (std::size_t r = 0; r < c.folded.y.size(); ++r) {
        if (!std::isfinite(c.left.u[r])) continue;
        // Mirror symmetry: the flipped right column equals the left one.
        CHECK(c.right.u[r] == Approx(c.left.u[r]).margin(1e-9));
        CHECK(c.folded.u[r] == Approx(c.left.u[r]).margin(1e-9));
        CHECK(c.folded.samples[r] == Approx(c.left.samples[r] + c.right.samples[r]));
    }
    // x = 30 lies on a cell edge: the column averages the cells centred at 29 and 31.
    Field g = f;
    for (int iy = 0; iy < g.grid.ny; ++iy) {
        g.ux[g.grid.at(14, iy)] = 1.0;  // cell [28, 30]
        g.ux[g.grid.at(15, iy)] = 3.0;  // cell [30, 32]
        g.ux[g.grid.at(34, iy)] = -5.0; // cell [68, 70]  (mirror of [30, 32])
        g.ux[g.grid.at(35, iy)] = -7.0; // cell [70, 72]  (mirror of [28, 30])
        for (const int ix : {14, 15, 34, 35})
            g.ux_se[g.grid.at(ix, iy)] = 0.5;
    }
    const FoldedColumn d = folded_column(g, h, 30, 2, Component::ux);
    CHECK(d.left.u[3] == Approx(2.0));
    CHECK(d.right.u[3] == Approx(6.0));
    CHECK(d.folded.u[3] == Approx(4.0));
    // Four equal, independent cells with se 0.5: se of the mean 0.25.
    CHECK(d.folded.se[3] == Approx(0.25));
    // Vertical component: not flipped.
    const FoldedColumn v = folded_column(f, h, 10, 2, Component::uy);
    for (std::size_t r = 0; r < v.folded.y.size(); ++r)
        if (std::isfinite(v.left.u[r])) CHECK(v.right.u[r] == Approx(v.left.u[r]).margin(1e-9));
}

TEST_CASE("analysis: one bulk roll per half gives bulk rolls only") {
    const Analysed a = analyse(synth_field(SynthSpec{}, bulk_only));
    CHECK(a.h == Approx(60));
    CHECK(a.ind.S < 0);                    // return flow toward the wall under the surface
    CHECK(a.ind.D < 0);                    // downward along the wall
    CHECK(a.ind.D == Approx(a.ind.D_raw)); // exact field: no noise floor
    CHECK(a.ind.surface == Presence::absent);
    CHECK(a.ind.bulk == Presence::present);
    CHECK(a.ind.regime == "bulk rolls only");
    CHECK(a.pat.ccw);
    CHECK_FALSE(a.pat.cw);
    REQUIRE(a.pat.rolls.size() == 1);
    CHECK(a.pat.rolls[0].sign == 1);
    CHECK(a.pat.rolls[0].x == Approx(25).margin(2.1)); // roll centre at (W/4, h/2)
    CHECK(a.pat.rolls[0].y == Approx(30).margin(2.1));
    CHECK(a.pat.regime == "bulk rolls only");
}

TEST_CASE("analysis: stacked counter-rotating rolls give coexisting rolls") {
    const Analysed a = analyse(synth_field(SynthSpec{}, stacked));
    CHECK(a.ind.S > 0);
    CHECK(a.ind.R < 0);
    // The positive top layer ends at the middle of the upper roll (y = 48); the return-flow
    // lobe (u_x < 0) runs from there through the bulk roll's upper half down to its centre,
    // y = 18, where the bulk roll's lower branch turns u_x positive. (The former rule took a
    // band as thick as the top layer, down to y = 36.)
    CHECK(a.ind.R_hi == Approx(48).margin(2.01));
    CHECK(a.ind.R_lo == Approx(18).margin(2.01));
    CHECK(a.ind.D < 0);
    CHECK(a.ind.regime == "coexisting");
    REQUIRE(a.pat.rolls.size() == 2);
    const Roll& ccw = a.pat.rolls[0].sign > 0 ? a.pat.rolls[0] : a.pat.rolls[1];
    const Roll& cw = a.pat.rolls[0].sign > 0 ? a.pat.rolls[1] : a.pat.rolls[0];
    CHECK(ccw.sign == 1);
    CHECK(cw.sign == -1);
    CHECK(cw.y > ccw.y);
    CHECK(ccw.y == Approx(18).margin(2.1));
    CHECK(cw.y == Approx(48).margin(2.1));
    CHECK(a.pat.regime == "coexisting");
}

TEST_CASE("analysis: surface rolls only, filling the bed or over a resting bulk") {
    for (const auto& [name, fn] :
         {std::pair{"full", StreamFn(surface_full)}, std::pair{"layer", StreamFn(surface_layer)}}) {
        INFO(name);
        const Analysed a = analyse(synth_field(SynthSpec{}, fn));
        CHECK(a.ind.S > 0);
        CHECK(a.ind.R < 0);
        CHECK(a.ind.D_raw == 0.0); // no downward flow at x = 10
        CHECK(a.ind.bulk == Presence::absent);
        CHECK(a.ind.surface == Presence::present);
        CHECK(a.ind.regime == "surface rolls only");
        CHECK(a.pat.cw);
        CHECK_FALSE(a.pat.ccw);
        CHECK(a.pat.regime == "surface rolls only");
    }
}

TEST_CASE("analysis: the regimes survive noise, and the noise floor debiases D") {
    SynthSpec s;
    s.noise = 0.03; // velocities are ~1 cm per interval
    const std::vector<std::pair<StreamFn, std::string>> cases = {
        {bulk_only, "bulk rolls only"},
        {stacked, "coexisting"},
        {surface_full, "surface rolls only"},
        {surface_layer, "surface rolls only"}};
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        s.seed = seed;
        for (const auto& [fn, regime] : cases) {
            INFO("seed " << seed << ", expected " << regime);
            const Analysed a = analyse(synth_field(s, fn));
            CHECK(a.ind.regime == regime);
            CHECK(a.pat.regime == regime);
        }
    }
    // Pure noise: the raw D is biased negative, the debiased D is not (mean over seeds).
    SynthSpec z;
    z.noise = 0.1;
    double raw = 0, raw2 = 0, deb = 0, se = 0;
    const int n = 200;
    for (int k = 0; k < n; ++k) {
        z.seed = 100 + static_cast<std::uint64_t>(k);
        const Analysed a = analyse(synth_field(z, [](double, double) { return 0.0; }));
        raw += a.ind.D_raw / n;
        raw2 += a.ind.D_raw * a.ind.D_raw / n;
        deb += a.ind.D / n;
        se += a.ind.D_se / n;
        CHECK(a.ind.surface != Presence::present);
        CHECK(a.pat.rolls.empty());
    }
    // The folded column pools four cells: each row's u ~ N(0, s^2), s = 0.05, so
    // E min(u, 0) = -s / sqrt(2 pi) and Var min(u, 0) = s^2 (1/2 - 1/(2 pi)). D_raw is the mean of
    // min(u, 0) over the column's K ~ 25 rows below the surface band, so the mean over n runs has
    // the standard error s sqrt(0.341 / (n K)) = 1.2 % of the expectation at n = 200, taken here
    // from the runs themselves (sample variance); bound: 4 standard errors (a false failure once
    // in 1.6e4 seeds), about 5 % of the expectation.
    const double expected = -0.05 / std::sqrt(2 * std::numbers::pi);
    const double se_raw = std::sqrt((raw2 - raw * raw) / (n - 1));
    INFO("mean D_raw " << raw << ", expected " << expected << ", standard error " << se_raw);
    CHECK(se_raw < 0.035 * std::abs(expected)); // K >= 10 rows (3.3 %): the power it claims
    CHECK(std::abs(raw - expected) < 4 * se_raw);
    CHECK(std::abs(deb) < 3 * se / std::sqrt(n));
}

TEST_CASE("analysis: re-binning merges cells and pooling averages seeds") {
    SynthSpec s;
    s.noise = 0.05;
    const Field f = synth_field(s, stacked);
    const Field r = rebin(f, 2);
    CHECK(r.grid.nx == 25);
    CHECK(r.grid.ny == 25);
    CHECK(r.grid.cell == 4.0);
    const std::size_t c = r.grid.at(3, 4), a = f.grid.at(6, 8), b = f.grid.at(7, 9);
    CHECK(r.samples[c] == 400);
    const double mean = (f.ux[a] + f.ux[b] + f.ux[f.grid.at(7, 8)] + f.ux[f.grid.at(6, 9)]) / 4;
    CHECK(r.ux[c] == Approx(mean));
    CHECK(r.ux_se[c] == Approx(0.05 / 2));
    CHECK(r.phi[c] == Approx(0.6));
    CHECK(rebin(f, 1).grid.nx == 50);
    CHECK_THROWS_AS(rebin(f, 3), gs::InputError);
    const Analysed coarse = analyse(r);
    CHECK(coarse.ind.regime == "coexisting");

    SynthSpec t = s;
    t.seed = 2;
    const Field g = synth_field(t, stacked);
    const Field p = pool({&f, &g});
    CHECK(p.ux[a] == Approx(0.5 * (f.ux[a] + g.ux[a])));
    CHECK(p.ux_se[a] == Approx(0.05 / std::sqrt(2.0)));
    CHECK(p.samples[a] == 200);
}
