// The column readings as step fits (analysis/transitions/table.hpp: gamma_1_columns_fit,
// gamma_2_columns_fit, SeriesSource::seed_mean): the rows as the table defines them, the seed
// mean and its standard error of a grid value by hand, the pooled-topology rows' points
// unchanged, and on synthetic seed families with a known step the transition recovered within
// its interval and the intervals' coverage at their nominal 68.27 %.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/transitions/table.hpp"

using namespace gs::analysis;

namespace {

// 12 grid values log-spaced over [50, 4e4] (sweeps/convergence-narrow.yaml's grid).
std::vector<double> grid() {
    std::vector<double> g;
    for (int i = 0; i < 12; ++i)
        g.push_back(50.0 * std::pow(4e4 / 50.0, i / 11.0));
    return g;
}

/// A synthetic study's seed-mean series of the row `s`: at every grid value, `seeds` per-run
/// values drawn from N(m + d tanh((ln gamma - x0) / w), sigma^2), made into the row's points.
std::vector<CurvePoint> family(const TransitionSpec& s, double m, double d, double x0, double w,
                               double sigma, int seeds, std::mt19937_64& rng) {
    std::normal_distribution<double> n(0, 1);
    std::vector<CurvePoint> c;
    for (const double g : grid()) {
        std::vector<double> v;
        for (int k = 0; k < seeds; ++k)
            v.push_back(step_value(m, d, x0, w, std::log(g)) + sigma * n(rng));
        c.push_back(series_point(s, g, Topology{}, v));
    }
    return c;
}

} // namespace

TEST_CASE("column fit: the paper's readings are step-fit rows on seed means", "[transitions]") {
    const TransitionSpec& s1 = transition_spec("gamma_1_columns_fit");
    CHECK(s1.rule == DecisionRule::step_fit);
    CHECK(s1.pooled.source == SeriesSource::seed_mean);
    CHECK(s1.pooled.reading == StepReading::zero);
    CHECK(std::string(s1.indicator) == "S");
    CHECK(std::string(s1.above).empty()); // no order asserted by CI (docs/analysis.md)
    const TransitionSpec& s2 = transition_spec("gamma_2_columns_fit");
    CHECK(s2.rule == DecisionRule::step_fit);
    CHECK(s2.pooled.source == SeriesSource::seed_mean);
    CHECK(s2.pooled.reading == StepReading::centre);
    CHECK(std::string(s2.indicator) == "D_ho");
    // The per-run values are the diagnostics' own (gamma_1_columns, gamma_2_columns).
    RunAnalysis a;
    a.ind.S = 0.25;
    a.ind.D_ho = -0.5;
    CHECK(s1.value(a) == transition_spec("gamma_1_columns").value(a));
    CHECK(s2.value(a) == transition_spec("gamma_2_columns").value(a));
    // The earlier step-fit rows still fit the pooled topology.
    for (const char* key : {"gamma_1_flow", "gamma_2_flow", "dominance_flow"})
        CHECK(transition_spec(key).pooled.source == SeriesSource::pooled_topology);
}

TEST_CASE("column fit: a grid value's point is the seed mean with its t-scaled error",
          "[transitions]") {
    const TransitionSpec& s = transition_spec("gamma_1_columns_fit");
    // {1, 2, 4}: mean 7/3, sd^2 = (16 + 1 + 25) / 9 / 2 = 7/3, sd / sqrt(3) = sqrt(7/9); scaled by
    // t_{0.8413, 2}, which for 2 dof has the closed form a sqrt(2 / (1 - a^2)), a = 2 p - 1
    // (F(t) = 1/2 + t / (2 sqrt(2 + t^2))): 1.3212774. NaN left out.
    const double a = 2 * 0.8413447460685429 - 1;
    const CurvePoint p = series_point(s, 1000, Topology{}, {1, NAN, 2, 4});
    CHECK(p.x == Approx(std::log(1000.0)));
    CHECK(p.y == Approx(7.0 / 3));
    CHECK(p.se == Approx(std::sqrt(7.0 / 9) * a * std::sqrt(2 / (1 - a * a))));
    CHECK(a * std::sqrt(2 / (1 - a * a)) == Approx(1.3212774).epsilon(1e-6));
    // One seed: no standard error, so the fit leaves the point out.
    CHECK(std::isnan(series_point(s, 1000, Topology{}, {1.5}).se));
    // A pooled-topology row reads the topology and ignores run values.
    Topology t;
    t.gamma_surface = 6.03;
    t.gamma_surface_se = 0.69;
    const CurvePoint q = series_point(transition_spec("gamma_1_flow"), 1e4, t, {1, 2, 3});
    CHECK(q.y == 6.03);
    CHECK(q.se == 0.69);
    CHECK(q.x == Approx(std::log(1e4)));
}

TEST_CASE("column fit: a known step is located near its centre or zero", "[transitions]") {
    // One family each; a 68 % interval misses the truth in 32 % of families by construction (the
    // rate is measured below), so here the truth must lie within 3 half-widths of the interval's
    // middle (in ln gamma_n), which a correct interval misses in well under 1 % of families.
    AnalysisOptions o;
    o.bootstrap = 300;
    std::mt19937_64 rng(5);
    auto near = [](const Transition& t, double truth) {
        const double lo = std::log(t.total_lo), hi = std::log(t.total_hi);
        return std::abs(truth - 0.5 * (lo + hi)) <= 3 * 0.5 * (hi - lo);
    };
    // gamma_2: the band of downward wall flow, D_ho = -0.4 at strong damping, 0 at weak, half-way
    // at 300: D_ho = -0.2 - 0.2 tanh((x - ln 300) / 0.8).
    const TransitionSpec& s2 = transition_spec("gamma_2_columns_fit");
    const double x2 = std::log(300.0);
    const Transition t2 =
        locate_pooled_transition(s2, family(s2, -0.2, -0.2, x2, 0.8, 0.05, 6, rng), o, 75);
    REQUIRE(t2.status == "located");
    CHECK(near(t2, x2));
    CHECK_FALSE(t2.present_below);          // the band (D_ho < 0) is there at strong damping
    CHECK(t2.total_hi - t2.total_lo < 300); // resolved: the interval is narrower than the value
    CHECK(t2.decision.find("seed mean") != std::string::npos);
    // gamma_1: S = 0.1 - 0.3 tanh((x - ln 2000) / 1), zero at ln 2000 + atanh(1/3) (2813).
    const TransitionSpec& s1 = transition_spec("gamma_1_columns_fit");
    const double z1 = std::log(2000.0) + std::atanh(1.0 / 3);
    const Transition t1 = locate_pooled_transition(
        s1, family(s1, 0.1, -0.3, std::log(2000.0), 1.0, 0.04, 6, rng), o, 75);
    REQUIRE(t1.status == "located");
    CHECK(near(t1, z1));
    CHECK(t1.present_below); // S > 0 at weak damping
    // A surface indicator positive throughout: the fitted step does not cross zero.
    const Transition none = locate_pooled_transition(
        s1, family(s1, 0.5, -0.2, std::log(2000.0), 1.0, 0.03, 6, rng), o, 75);
    CHECK(none.status == "absent");
    // One seed per grid value: no seed errors, nothing to fit.
    const Transition one =
        locate_pooled_transition(s2, family(s2, -0.2, -0.2, x2, 0.8, 0.05, 1, rng), o, 75);
    CHECK(one.status == "insufficient data");
    CHECK(one.note.find("two or more seeds") != std::string::npos);
}

TEST_CASE("column fit: the intervals cover the true step at their nominal level", "[transitions]") {
    // 400 families per seed count, seed noise sigma = 0.12 against a step of 0.4 (every grid
    // value's mean uncertain by 0.07 with 3 seeds, 0.035 with 12). If the 68.27 % intervals are
    // right, the number covering the truth is Binomial(400, 0.6827): sd of the rate
    // sqrt(0.6827 x 0.3173 / 400) = 0.0233, accepted within 3 sd, [0.613, 0.753]. Measured with
    // these seeds: 0.6475 (3 seeds), 0.6725 (6), 0.7025 (12); without the t scaling of the seed
    // errors (and 200 draws) 0.605, 0.655, 0.6925; with 2 seeds 0.555 even with it, below the
    // band, so 2 seeds are not tested here (docs/analysis.md says so).
    // The centre is median-unbiased: the located ln gamma_n lies above the truth in half the
    // families, Binomial(400, 1/2) / 400 with sd 0.025, accepted within 3 sd ([0.425, 0.575];
    // a mean would be ruled by the few families whose fit puts the step at the grid's edge).
    const TransitionSpec& s = transition_spec("gamma_2_columns_fit");
    AnalysisOptions o;
    o.bootstrap = 100;
    const double x0 = std::log(300.0);
    for (const int seeds : {3, 6, 12}) {
        INFO(seeds << " seeds");
        std::mt19937_64 rng(100 + static_cast<std::uint64_t>(seeds));
        int covered = 0, fitted = 0, above = 0;
        const int families = 400;
        for (int k = 0; k < families; ++k) {
            o.bootstrap_seed = 1000 + static_cast<std::uint64_t>(k);
            const Transition t = locate_pooled_transition(
                s, family(s, -0.2, -0.2, x0, 0.8, 0.12, seeds, rng), o, 75);
            if (!std::isfinite(t.total_lo) || !std::isfinite(t.total_hi)) continue;
            ++fitted;
            covered += t.total_lo <= 300 && 300 <= t.total_hi;
            above += t.estimate > 300;
        }
        REQUIRE(fitted == families);
        const double rate = static_cast<double>(covered) / fitted;
        CHECK(rate >= 0.613);
        CHECK(rate <= 0.753);
        const double up = static_cast<double>(above) / fitted;
        CHECK(up >= 0.425);
        CHECK(up <= 0.575);
    }
}
