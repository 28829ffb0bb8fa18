// Transition location (docs/model.md §5.3): crossings of hand-made curves, a synthetic gamma_n
// family whose surface roll appears at gamma_n = 2000 and whose bulk roll vanishes at 200 (exact
// and with noisy seeds), an indicator that never changes sign (absent, never forced), and the
// bootstrap's reproducibility for a fixed seed.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/fields/surface.hpp"
#include "analysis/flow/indicators.hpp"
#include "analysis/flow/stream.hpp"
#include "analysis/profiles/profiles.hpp"
#include "analysis/transitions/crossing.hpp"
#include "synthetic.hpp"

using namespace gs::analysis;
using namespace gs::analysis::test;

namespace {

// The family: a lower counter-clockwise roll of amplitude 20 ln(g/200) / ln(10) (reversing below
// 200) under an upper roll of amplitude 20 ln(2000/g) / ln(10) (clockwise below 2000, i.e. a
// surface roll; counter-clockwise above, continuing the bulk roll).
StreamFn family(double g) {
    const double a = 20.0 * std::log(g / 200.0) / std::log(10.0);
    const double b = 20.0 * std::log(2000.0 / g) / std::log(10.0);
    return [a, b](double x, double y) { return lower_roll(x, y, a) + upper_roll(x, y, b); };
}

std::vector<double> grid() {
    std::vector<double> g;
    for (int k = 0; k < 30; ++k)
        g.push_back(1e4 / std::pow(1.2, k)); // 10000 ... 50.7, as the paper's 30 runs
    return g;
}

struct Series {
    std::vector<SeriesPoint> S, D, cw, ccw;
};

Series family_series(double noise, int seeds) {
    Series out;
    for (double g : grid()) {
        SeriesPoint s{g, {}, {}}, d{g, {}, {}}, p{g, {}, {}}, q{g, {}, {}};
        for (int k = 0; k < seeds; ++k) {
            SynthSpec sp;
            sp.noise = noise;
            sp.seed = 1000 * static_cast<std::uint64_t>(k + 1) + static_cast<std::uint64_t>(g);
            const Field f = synth_field(sp, family(g));
            const std::vector<double> h = surface_heights(f, SurfaceSpec{});
            const ColumnIndicators ci =
                column_indicators(folded_column(f, h, 30, 2, Component::ux),
                                  folded_column(f, h, 10, 2, Component::uy), 2, IndicatorSpec{});
            const Pattern pat = stream_pattern(f, median_surface(h), PatternSpec{});
            std::string id = std::to_string(g);
            id.append("_s").append(std::to_string(k));
            for (auto* sp2 : {&s, &d, &p, &q})
                sp2->runs.push_back(id);
            s.values.push_back(ci.S);
            d.values.push_back(ci.D);
            p.values.push_back(pat.cw ? 0.5 : -0.5);
            q.values.push_back(pat.ccw ? 0.5 : -0.5);
        }
        out.S.push_back(s);
        out.D.push_back(d);
        out.cw.push_back(p);
        out.ccw.push_back(q);
    }
    return out;
}

} // namespace

TEST_CASE("analysis: crossings are interpolated in log gamma_n and never forced") {
    const std::vector<double> lg = {std::log(100.0), std::log(200.0), std::log(400.0),
                                    std::log(800.0)};
    Crossing c = locate_crossing(lg, {1.0, 0.5, -0.5, -1.0}, PresentWhen::positive);
    REQUIRE(c.found);
    CHECK(std::exp(c.log_gamma) == Approx(std::sqrt(200.0 * 400.0)));
    CHECK(c.present_below);
    CHECK(c.sign_changes == 1);
    CHECK(c.lo == 1);
    CHECK(c.hi == 2);
    // Present above: D < 0 at high gamma_n.
    c = locate_crossing(lg, {0.0, 0.0, -1.0, -2.0}, PresentWhen::negative);
    REQUIRE(c.found);
    CHECK(std::exp(c.log_gamma) == Approx(200.0)); // D reaches 0 at the grid point
    CHECK_FALSE(c.present_below);
    // No sign change: not found.
    CHECK_FALSE(locate_crossing(lg, {-1, -2, -3, -0.1}, PresentWhen::positive).found);
    CHECK_FALSE(locate_crossing(lg, {0, 0, 0, 0}, PresentWhen::positive).found);
    // Noise: the best-separating change of three wins.
    const std::vector<double> lg6 = {0, 1, 2, 3, 4, 5};
    c = locate_crossing(lg6, {1, 1, -1, 1, -1, -1}, PresentWhen::positive);
    REQUIRE(c.found);
    CHECK(c.sign_changes == 3);
    CHECK(c.log_gamma > 1.0);
    CHECK(c.log_gamma < 4.0);
    c = locate_crossing(lg6, {1, 1, 1, 1, -1, 1}, PresentWhen::positive);
    REQUIRE(c.found);
    CHECK(c.log_gamma == Approx(3.5));
}

TEST_CASE("analysis: a synthetic family's transitions are found at 2000 and 200") {
    const Series ex = family_series(0.0, 1);
    const BootstrapSpec bs{200, 7};
    const Transition t1 = find_transition(ex.S, PresentWhen::positive, bs);
    REQUIRE(t1.status == "located");
    CHECK(t1.estimate == Approx(2000).epsilon(1e-6)); // S is linear in ln gamma_n
    CHECK(t1.present_below);
    CHECK(t1.sign_changes == 1);
    CHECK(t1.bracket_lo < 2000);
    CHECK(t1.bracket_hi > 2000);
    CHECK(t1.half_spacing_log == Approx(0.5 * std::log(1.2)));
    CHECK(t1.total_lo < 2000);
    CHECK(t1.total_hi > 2000);
    CHECK(t1.located_fraction == 1.0);
    CHECK(t1.runs.size() == 30);
    const Transition t2 = find_transition(ex.D, PresentWhen::negative, bs);
    REQUIRE(t2.status == "located");
    CHECK_FALSE(t2.present_below); // bulk rolls above gamma_2
    CHECK(t2.bracket_lo < 200);
    CHECK(t2.bracket_hi > 200);
    // D is 0 once no cell flows down: the crossing sits at the first grid value below 200.
    CHECK(t2.estimate == Approx(t2.bracket_lo));
    // The pattern count: a cell registers once it reaches the relative threshold, so its
    // transitions lie inside the coexistence range, within a factor 2 of the column ones.
    const Transition p1 = find_transition(ex.cw, PresentWhen::positive, bs);
    const Transition p2 = find_transition(ex.ccw, PresentWhen::positive, bs);
    REQUIRE(p1.status == "located");
    REQUIRE(p2.status == "located");
    CHECK(p1.estimate < 2000);
    CHECK(p1.estimate > 1000);
    CHECK(p2.estimate > 200);
    CHECK(p2.estimate < 400);
}

TEST_CASE("analysis: noisy seeds locate the transitions within a grid step, with intervals") {
    const Series ns = family_series(0.04, 3);
    const BootstrapSpec bs{300, 11};
    const Transition t1 = find_transition(ns.S, PresentWhen::positive, bs);
    REQUIRE(t1.status == "located");
    CHECK(std::abs(std::log(t1.estimate / 2000)) < std::log(1.2));
    CHECK(t1.q16 <= t1.median);
    CHECK(t1.median <= t1.q84);
    CHECK(t1.total_lo <= t1.q16);
    CHECK(t1.total_hi >= t1.q84);
    CHECK(t1.total_lo < 2000);
    CHECK(t1.total_hi > 2000);
    const Transition t2 = find_transition(ns.D, PresentWhen::negative, bs);
    REQUIRE(t2.status == "located");
    CHECK(std::abs(std::log(t2.estimate / 200)) < 2 * std::log(1.2));
    CHECK(t2.runs.size() == 90);
}

TEST_CASE("analysis: an indicator that never changes sign is absent from the range") {
    // Only the bulk roll: no surface roll anywhere in [50, 10000].
    std::vector<SeriesPoint> pts;
    for (double g : grid()) {
        const Field f = synth_field(SynthSpec{}, bulk_only);
        const std::vector<double> h = surface_heights(f, SurfaceSpec{});
        const ColumnIndicators ci =
            column_indicators(folded_column(f, h, 30, 2, Component::ux),
                              folded_column(f, h, 10, 2, Component::uy), 2, IndicatorSpec{});
        pts.push_back({g, {ci.S}, {"r"}});
    }
    const Transition t = find_transition(pts, PresentWhen::positive, BootstrapSpec{100, 1});
    CHECK(t.status == "absent");
    CHECK(std::isnan(t.estimate));
    CHECK(t.range_min == Approx(1e4 / std::pow(1.2, 29)));
    CHECK(t.range_max == Approx(1e4));
    CHECK(t.located_fraction == 0.0);
    CHECK_THAT(t.note, Catch::Matchers::Contains("does not change sign"));
    // One gamma_n only: insufficient.
    const Transition one = find_transition({pts.front()}, PresentWhen::positive, BootstrapSpec{});
    CHECK(one.status == "insufficient data");
}

TEST_CASE("analysis: the bootstrap is reproducible for a fixed seed") {
    const Series ns = family_series(0.08, 3);
    const Transition a = find_transition(ns.S, PresentWhen::positive, BootstrapSpec{400, 5});
    const Transition b = find_transition(ns.S, PresentWhen::positive, BootstrapSpec{400, 5});
    REQUIRE(a.status == "located");
    CHECK(a.median == b.median);
    CHECK(a.q16 == b.q16);
    CHECK(a.q84 == b.q84);
    CHECK(a.located_fraction == b.located_fraction);
    CHECK(a.bootstrap_seed == 5);
    CHECK(a.bootstrap_count == 400);
    // Another seed draws other resamples (same estimate: it does not depend on the bootstrap).
    const Transition c = find_transition(ns.S, PresentWhen::positive, BootstrapSpec{400, 6});
    CHECK(c.estimate == a.estimate);
    CHECK((c.q16 != a.q16 || c.q84 != a.q84 || c.median != a.median));
}
