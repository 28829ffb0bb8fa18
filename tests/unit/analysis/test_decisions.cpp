// Transitions decided by significance (analysis/transitions/crossing.hpp): the per-grid-value t
// tests against their design level, the expected direction enforced, the side of a transition
// outside the range, the bootstrap's unlocated fraction, and the coverage of the expanded
// percentile interval on synthetic families with a known crossing and 3 or 6 seeds. Rates are
// checked within binomial bands (3.3 sd: two-sided 1e-3).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/transitions/crossing.hpp"
#include "engine/core/rng.hpp"
#include "synthetic.hpp"

using namespace gs::analysis;
using gs::analysis::test::gauss;

namespace {

/// 12 grid values log-spaced over [100, 1e4]; each with n seeds of f(ln g) + sigma N(0, 1).
template <class F>
std::vector<SeriesPoint> family(F f, int n, double sigma, gs::engine::Rng& rng) {
    std::vector<SeriesPoint> pts;
    for (int k = 0; k < 12; ++k) {
        SeriesPoint sp;
        sp.gamma_n = 100.0 * std::pow(100.0, k / 11.0);
        for (int s = 0; s < n; ++s)
            sp.values.push_back(f(std::log(sp.gamma_n)) + sigma * gauss(rng));
        pts.push_back(sp);
    }
    return pts;
}

DecisionSpec spec(Expect e, const char* sym) {
    DecisionSpec d;
    d.significance = true;
    d.alpha = 0.5 * std::erfc(2.0 / std::numbers::sqrt2); // Phi(-2)
    d.expect = e;
    d.symbol = sym;
    return d;
}

} // namespace

TEST_CASE("analysis: t quantiles and distinct resamples", "[analysis][transitions]") {
    // Tabulated t quantiles: t_{0.975, 2} = 4.3027, t_{0.975, 5} = 2.5706, normal 1.95996.
    CHECK(t_quantile(0.975, 2) == Approx(4.3027).epsilon(1e-4));
    CHECK(t_quantile(0.975, 5) == Approx(2.5706).epsilon(1e-4));
    CHECK(t_quantile(0.975, HUGE_VAL) == Approx(1.95996).epsilon(1e-5));
    // Multisets of size n from n values: C(2n - 1, n) = 1, 3, 10, 35, 126, 462.
    CHECK(distinct_resamples(1) == 1);
    CHECK(distinct_resamples(2) == 3);
    CHECK(distinct_resamples(3) == 10);
    CHECK(distinct_resamples(6) == 462);
}

TEST_CASE("analysis: the grid-value tests keep their level with 3 seeds",
          "[analysis][transitions]") {
    // Seeds N(0, 1): the t statistic with 2 dof makes P(present) = P(absent) = alpha exactly.
    // 4000 tests: binomial sd sqrt(alpha (1 - alpha) / 4000) = 0.0024.
    const double alpha = spec(Expect::either, "g").alpha;
    gs::engine::Rng rng(5);
    int present = 0, absent = 0;
    const int R = 4000;
    for (int k = 0; k < R; ++k) {
        const PointTest t =
            point_test(1.0, {gauss(rng), gauss(rng), gauss(rng)}, PresentWhen::positive, alpha);
        present += t.state == "present";
        absent += t.state == "absent";
        REQUIRE(t.n == 3);
    }
    const double sd = std::sqrt(alpha * (1 - alpha) / R);
    CHECK(std::abs(static_cast<double>(present) / R - alpha) < 3.3 * sd);
    CHECK(std::abs(static_cast<double>(absent) / R - alpha) < 3.3 * sd);
    // A normal quantile in place of t (the former k se rule) would call 1 - F_t2(2) = 0.092 of
    // them present: 4 times the level.
    // One seed: no seed error, undetermined.
    CHECK(point_test(1.0, {5.0}, PresentWhen::positive, alpha).state == "undetermined");
}

TEST_CASE("analysis: a transition is located only in the expected direction",
          "[analysis][transitions]") {
    gs::engine::Rng rng(9);
    const double l1000 = std::log(1000.0);
    // S = ln 1000 - ln g: surface rolls present below 1000, the expected direction.
    const auto good = family([&](double l) { return l1000 - l; }, 6, 0.1, rng);
    const Transition t = find_transition(good, PresentWhen::positive, {300, 1},
                                         spec(Expect::present_below, "gamma_1"));
    REQUIRE(t.status == "located");
    CHECK(t.present_below);
    CHECK(std::abs(std::log(t.estimate / 1000.0)) < 0.2);
    CHECK(t.tests.size() == 12);
    CHECK(t.ci_lo < t.estimate);
    CHECK(t.ci_hi > t.estimate);
    // The reverse curve (present above): the sign rule would locate it; the decision refuses.
    const auto bad = family([&](double l) { return l - l1000; }, 6, 0.1, rng);
    CHECK(find_transition(bad, PresentWhen::positive, {100, 1}).status == "located");
    const Transition r = find_transition(bad, PresentWhen::positive, {100, 1},
                                         spec(Expect::present_below, "gamma_1"));
    CHECK(r.status == "undetermined");
    CHECK_THAT(r.note, Catch::Matchers::Contains("opposite direction"));
    // With no expectation it is located, present above.
    const Transition e =
        find_transition(bad, PresentWhen::positive, {100, 1}, spec(Expect::either, "g"));
    CHECK(e.status == "located");
    CHECK_FALSE(e.present_below);
}

TEST_CASE("analysis: a transition outside the range says on which side",
          "[analysis][transitions]") {
    gs::engine::Rng rng(13);
    // S < 0 everywhere (a bulk roll's return flow): surface rolls would appear below 100.
    const auto neg = family([](double) { return -0.5; }, 3, 0.05, rng);
    const Transition a = find_transition(neg, PresentWhen::positive, {100, 1},
                                         spec(Expect::present_below, "gamma_1"));
    CHECK(a.status == "absent");
    CHECK(a.side == "below");
    CHECK(a.bound == "gamma_1 < 100");
    // S > 0 everywhere: surface rolls already at 1e4, gamma_1 above the range.
    const auto pos = family([](double) { return 0.5; }, 3, 0.05, rng);
    const Transition b = find_transition(pos, PresentWhen::positive, {100, 1},
                                         spec(Expect::present_below, "gamma_1"));
    CHECK(b.status == "absent");
    CHECK(b.side == "above");
    CHECK(b.bound == "gamma_1 > 1e+04");
    // Bulk rolls (D_ho < 0) everywhere: they vanish below the range.
    const Transition c = find_transition(neg, PresentWhen::negative, {100, 1},
                                         spec(Expect::present_above, "gamma_2"));
    CHECK(c.status == "absent");
    CHECK(c.side == "below");
    CHECK(c.bound == "gamma_2 < 100");
    // Pure noise: undetermined (no side claimed) in most families; a side is claimed only when
    // the far end is significant, i.e. with probability <= 2 alpha per family.
    int claimed = 0;
    const int R = 300;
    for (int k = 0; k < R; ++k) {
        const auto z = family([](double) { return 0.0; }, 3, 0.05, rng);
        const Transition t = find_transition(z, PresentWhen::positive, {0, 1},
                                             spec(Expect::present_below, "gamma_1"));
        claimed += t.status != "undetermined";
    }
    INFO(claimed << " of " << R << " pure-noise families got a located or absent status");
    // P(located or absent) <= P(some grid value significant and the ordering holds); a bound
    // that holds whatever the ordering: 1 - (1 - 2 alpha)^12 = 0.42. The far-end requirement
    // and the ordering cut it well below; the band is that bound's binomial 3.3 sd.
    CHECK(claimed < (0.42 + 3.3 * std::sqrt(0.42 * 0.58 / R)) * R);
}

TEST_CASE("analysis: the bootstrap counts resamples without a crossing",
          "[analysis][transitions]") {
    gs::engine::Rng rng(17);
    // A weak transition (slope 0.1 per ln g against sigma 0.1, 3 seeds): many resamples cross
    // elsewhere or not at all in the expected direction.
    const auto w = family([](double l) { return 0.3 * (std::log(1000.0) - l); }, 3, 0.3, rng);
    const Transition t =
        find_transition(w, PresentWhen::positive, {400, 2}, spec(Expect::present_below, "g1"));
    CHECK(t.located_fraction + t.unlocated_fraction == Approx(1.0));
    if (t.status == "located") {
        if (t.unlocated_fraction > 0) CHECK_THAT(t.note, Catch::Matchers::Contains("do not"));
        CHECK_THAT(t.note, Catch::Matchers::Contains("10 distinct resamples"));
    }
}

TEST_CASE("analysis: the expanded percentile interval covers the true crossing at 68 %",
          "[analysis][transitions][bootstrap]") {
    // Family S = ln 1000 - ln g with seed noise sigma at 12 grid values (spacing 0.419 in ln g;
    // 1000 lies 0.209 from both bracketing points). The crossing is linear in the two
    // bracketing means (a/(a - b) weights), so studentised with the Welch-Satterthwaite dof it
    // is close to a t variable, and the expanded percentile interval (crossing.hpp) has
    // coverage near the nominal 68.27 %. The percentile 16-84 % interval, with the plug-in
    // variance and the normal tail, covers 2 Phi(0.994 sqrt((n - 1)/n)) - 1 = 0.58 (n = 3),
    // 0.64 (n = 6) before the t tail lowers it further. R families each: binomial sd
    // sqrt(0.68 0.32 / R).
    for (const int n : {3, 6}) {
        const double sigma = n == 3 ? 0.06 : 0.1; // bracket means >= 0.209 / (sigma / sqrt n)
        // = 6.0 and 5.1 se from zero: the bracket does not move and a/(a - b) is near-linear.
        const int R = 400;
        gs::engine::Rng rng(2026 + static_cast<std::uint64_t>(n));
        int cov = 0, cov_pct = 0, located = 0;
        for (int rep = 0; rep < R; ++rep) {
            const auto pts = family([](double l) { return std::log(1000.0) - l; }, n, sigma, rng);
            const Transition t = find_transition(pts, PresentWhen::positive,
                                                 {400, static_cast<std::uint64_t>(rep + 1)},
                                                 spec(Expect::present_below, "gamma_1"));
            if (t.status != "located") continue;
            ++located;
            cov += t.ci_lo <= 1000.0 && 1000.0 <= t.ci_hi;
            cov_pct += t.q16 <= 1000.0 && 1000.0 <= t.q84;
        }
        const double p = 0.6827, sd = std::sqrt(p * (1 - p) / R);
        const double c = static_cast<double>(cov) / R, cp = static_cast<double>(cov_pct) / R;
        INFO("n = " << n << ": expanded " << c << ", percentile " << cp << ", nominal " << p
                    << " +- " << 3.3 * sd);
        CHECK(located == R);
        CHECK(std::abs(c - p) < 3.3 * sd);
        CHECK(cp < p); // the plain percentile interval undercovers
    }
}

TEST_CASE("analysis: the expanded percentile interval with unequal seed counts at the bracket",
          "[analysis][transitions][bootstrap]") {
    // A refined sweep tops up bracket ends (study refine.replicas), so the two bracketing grid
    // values can have different seed counts: here 8 at a (mean 0.2) and 3 at b (mean -0.6), the
    // other grid values 3, seed noise sigma = 0.1, spacing 0.4 in ln g, S = 2 (ln g* - ln g) with
    // the crossing g* a quarter of the way from a to b. The crossing's variance is
    // c_a^2 s_a^2 / n_a + c_b^2 s_b^2 / n_b with c_a ~ b, c_b ~ a: 77 % of it from a, whose
    // resample means have the plug-in factor 7/8, b's 2/3; the expansion is
    // sqrt((va + vb) / (va 7/8 + vb 2/3)) = 1.10, not the sqrt(3/2) = 1.22 of the smaller count
    // (which would cover about 0.74). R families: binomial sd sqrt(0.68 0.32 / R).
    const double la = std::log(1000.0), step = 0.4, star = la + 0.1, sigma = 0.1;
    const int R = 2000;
    gs::engine::Rng rng(77);
    int cov = 0, located = 0;
    for (int rep = 0; rep < R; ++rep) {
        std::vector<SeriesPoint> pts;
        for (int k = -5; k <= 6; ++k) {
            SeriesPoint sp;
            const double l = la + step * k;
            sp.gamma_n = std::exp(l);
            const int n = k == 0 ? 8 : 3;
            for (int s = 0; s < n; ++s)
                sp.values.push_back(2.0 * (star - l) + sigma * gauss(rng));
            pts.push_back(sp);
        }
        const Transition t =
            find_transition(pts, PresentWhen::positive, {400, static_cast<std::uint64_t>(rep + 1)},
                            spec(Expect::present_below, "gamma_1"));
        if (t.status != "located") continue;
        ++located;
        cov += t.ci_lo <= std::exp(star) && std::exp(star) <= t.ci_hi;
    }
    const double p = 0.6827, sd = std::sqrt(p * (1 - p) / R);
    const double c = static_cast<double>(cov) / R;
    INFO("coverage " << c << ", nominal " << p << " +- " << 3.3 * sd);
    CHECK(located == R);
    CHECK(std::abs(c - p) < 3.3 * sd);
}

TEST_CASE("analysis: the sign test of binary seed values", "[analysis][transitions]") {
    // Seed values +-1/2 (a presence fraction minus 1/2): k of n towards "present" against
    // Binomial(n, 1/2). Hand values: P(X >= 6 | 6) = 1/64, P(X >= 5 | 5) = 1/32,
    // P(X >= 6 | 7) = 8/128, P(X >= 7 | 8) = 9/256, P(X >= 8 | 8) = 1/256.
    const double alpha = spec(Expect::either, "g").alpha; // 0.02275
    auto test = [&](int k, int n) {
        std::vector<double> v;
        for (int i = 0; i < n; ++i)
            v.push_back(i < k ? 0.5 : -0.5);
        v.push_back(std::nan("")); // a seed without a value: left out
        return point_test(1.0, v, PresentWhen::positive, alpha, true);
    };
    const PointTest a = test(6, 6);
    CHECK(a.p_present == Approx(1.0 / 64).epsilon(1e-12));
    CHECK(a.p_absent == Approx(1.0).epsilon(1e-12));
    CHECK(a.state == "present");
    CHECK(a.n == 6);
    CHECK(std::isnan(a.t));
    CHECK(test(5, 5).p_present == Approx(1.0 / 32).epsilon(1e-12));
    CHECK(test(5, 5).state == "undetermined"); // the t-test would call it certain (se = 0)
    CHECK(point_test(1.0, {0.5, 0.5, 0.5}, PresentWhen::positive, alpha).state == "present");
    CHECK(test(6, 7).p_present == Approx(8.0 / 128).epsilon(1e-12));
    CHECK(test(7, 8).p_present == Approx(9.0 / 256).epsilon(1e-12));
    CHECK(test(7, 8).state == "undetermined");
    CHECK(test(8, 8).p_present == Approx(1.0 / 256).epsilon(1e-12));
    const PointTest z = test(0, 6);
    CHECK(z.p_absent == Approx(1.0 / 64).epsilon(1e-12));
    CHECK(z.p_present == 1.0);
    CHECK(z.state == "absent");
    // p_present + p_absent = 1 + P(X = k): 3 of 6 gives 42/64 + 42/64.
    const PointTest h = test(3, 6);
    CHECK(h.p_present == Approx(42.0 / 64).epsilon(1e-12));
    CHECK(h.p_absent == Approx(42.0 / 64).epsilon(1e-12));
    CHECK(h.state == "undetermined");
    CHECK(point_test(1.0, {std::nan("")}, PresentWhen::positive, alpha, true).state ==
          "undetermined");
    // Undetermined runs (0) count against both decisions: 6 present and 2 undetermined is k = 6
    // of n = 8, (C(8,6) + C(8,7) + 1) / 256 = 37/256, no longer the 1/64 of the 6 decided ones;
    // 6 absent and 1 undetermined: P(X >= 6 | 7) = 8/128.
    const PointTest u = point_test(1.0, {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.0, 0.0},
                                   PresentWhen::positive, alpha, true);
    CHECK(u.n == 8);
    CHECK(u.p_present == Approx(37.0 / 256).epsilon(1e-12));
    CHECK(u.p_absent == 1.0);
    CHECK(u.state == "undetermined");
    const PointTest w = point_test(1.0, {-0.5, -0.5, -0.5, -0.5, -0.5, -0.5, 0.0},
                                   PresentWhen::positive, alpha, true);
    CHECK(w.p_absent == Approx(8.0 / 128).epsilon(1e-12));
    CHECK(w.p_present == 1.0);
    // Its size under the null: fair coins, 8 seeds, 20000 tests. P(present) = P(X >= 7 | 8) when
    // 9/256 > alpha, so only X = 8 counts: 1/256 (sd 0.00044).
    gs::engine::Rng rng(17);
    int present = 0;
    const int R = 20000;
    for (int r = 0; r < R; ++r) {
        std::vector<double> v;
        for (int i = 0; i < 8; ++i)
            v.push_back(rng.uniform() < 0.5 ? 0.5 : -0.5);
        present += point_test(1.0, v, PresentWhen::positive, alpha, true).state == "present";
    }
    const double p = 1.0 / 256, sd = std::sqrt(p * (1 - p) / R);
    CHECK(std::abs(static_cast<double>(present) / R - p) < 3.3 * sd);
}

TEST_CASE("analysis: a binary fraction is located only where the sign test decides both sides",
          "[analysis][transitions]") {
    // Every seed agrees: present (+1/2) below 1000, absent (-1/2) above, on 12 grid values. With
    // 3 seeds the sign rule locates it, the t-test would too (se = 0), the sign test decides no
    // grid value (p = 1/8): undetermined. Under Holm over the 24 one-sided tests the first level
    // is alpha / 24 = 9.5e-4: 6 agreeing seeds (1/64) decide nothing either (they did, per value,
    // before the grid was one family); 11 (2^-11 = 4.9e-4) decide every value, and the step is
    // located between the grid values beside 1000.
    auto step = [](int n) {
        std::vector<SeriesPoint> pts;
        for (int k = 0; k < 12; ++k) {
            SeriesPoint sp;
            sp.gamma_n = 100.0 * std::pow(100.0, k / 11.0);
            sp.values.assign(static_cast<std::size_t>(n), sp.gamma_n < 1000 ? 0.5 : -0.5);
            pts.push_back(sp);
        }
        return pts;
    };
    DecisionSpec d = spec(Expect::present_below, "gamma_1");
    CHECK(find_transition(step(3), PresentWhen::positive, {100, 1}).status == "located");
    CHECK(find_transition(step(3), PresentWhen::positive, {100, 1}, d).status == "located");
    d.sign_test = true;
    const Transition u = find_transition(step(3), PresentWhen::positive, {100, 1}, d);
    CHECK(u.status == "undetermined");
    CHECK_THAT(u.decision, Catch::Contains("exact sign test"));
    CHECK_THAT(u.evidence, Catch::Contains("0 of 12 grid values significantly present"));
    Transition w = u;
    add_transition_warnings(w, step(3));
    REQUIRE(!w.warnings.empty());
    CHECK_THAT(w.warnings.front(), Catch::Contains("the sign test has as few as 3 seeds"));
    // The seeds that can decide follow from the first level alpha / 24: 2^-11 < 9.48e-4 <=
    // 2^-10 at alpha = 0.02275; 2^-9 < 0.05 / 24 = 2.08e-3 <= 2^-8. Per value: 2^-6 < 0.02275.
    CHECK(u.sign_test_min_seeds == 11);
    CHECK(find_transition(step(6), PresentWhen::positive, {100, 1}, d).status == "undetermined");
    DecisionSpec per = d;
    per.grid_control = DecisionSpec::GridControl::per_value;
    CHECK(find_transition(step(3), PresentWhen::positive, {100, 1}, per).sign_test_min_seeds == 6);
    CHECK(find_transition(step(6), PresentWhen::positive, {100, 1}, per).status == "located");
    DecisionSpec d5 = d;
    d5.alpha = 0.05;
    Transition v = find_transition(step(9), PresentWhen::positive, {100, 1}, d5);
    CHECK(v.sign_test_min_seeds == 9);
    CHECK(v.status == "located"); // 9 agreeing seeds: p = 1/512 <= 0.05 / 24
    add_transition_warnings(v, step(9));
    for (const std::string& x : v.warnings)
        CHECK_THAT(x, !Catch::Contains("the sign test has as few as"));
    CHECK(find_transition(step(5), PresentWhen::positive, {100, 1}).sign_test_min_seeds == 0);
    const Transition t = find_transition(step(11), PresentWhen::positive, {100, 1}, d);
    REQUIRE(t.status == "located");
    CHECK(t.present_below);
    // The grid values beside 1000: 100 * 100^(5/11) = 811 and 100 * 100^(6/11) = 1233; the
    // seed-mean curve crosses zero midway in ln gamma_n.
    CHECK(t.bracket_lo == Approx(100.0 * std::pow(100.0, 5.0 / 11.0)));
    CHECK(t.bracket_hi == Approx(100.0 * std::pow(100.0, 6.0 / 11.0)));
    CHECK(t.estimate == Approx(100.0 * std::pow(100.0, 5.5 / 11.0)).epsilon(1e-12));
}

namespace {

/// A family of binary seed fractions: 30 grid values, n seeds each; at grid value i a seed is
/// present (+1/2) with probability pres(i), otherwise absent (-1/2) or, with probability
/// undet(i), undetermined (0).
template <class P, class U>
std::vector<SeriesPoint> coin_family(int n, P pres, U undet, gs::engine::Rng& rng) {
    std::vector<SeriesPoint> pts;
    for (int i = 0; i < 30; ++i) {
        SeriesPoint sp;
        sp.gamma_n = 50.0 * std::pow(200.0, i / 29.0);
        for (int s = 0; s < n; ++s) {
            const double u = rng.uniform();
            sp.values.push_back(u < pres(i) ? 0.5 : (u < pres(i) + undet(i) ? 0.0 : -0.5));
        }
        pts.push_back(sp);
    }
    return pts;
}

/// The states of a family under the sign test: per value at alpha, or Holm over the grid.
std::vector<PointTest> states(const std::vector<SeriesPoint>& pts, double alpha, bool grid) {
    std::vector<PointTest> t;
    for (const SeriesPoint& sp : pts)
        t.push_back(point_test(sp.gamma_n, sp.values, PresentWhen::positive, alpha, true));
    if (grid) control_grid(t, alpha);
    return t;
}

/// P(X >= k) for X ~ Binomial(n, p).
double binom_tail(int k, int n, double p) {
    double s = 0;
    for (int j = k; j <= n; ++j)
        s += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) +
                      j * std::log(p) + (n - j) * std::log1p(-p));
    return s;
}

} // namespace

TEST_CASE("analysis: the sign test over the grid keeps its family-wise size",
          "[analysis][transitions]") {
    // Fair coins over 30 grid values. Per value at alpha = Phi(-2) = 0.02275 with 6 seeds only 6
    // of 6 decide (1/64; 5 of 6 give 7/64), in either direction: P(some false decision) = 1 -
    // (1 - 2/64)^30 = 0.614. Under Holm over the 60 one-sided tests the first level is alpha / 60
    // = 3.8e-4 > 2^-12, so no grid value of 6 seeds is ever decided (exactly 0); with 12 seeds
    // only 12 of 12 (2^-12) passes any of Holm's levels (11 of 12: 13/4096 > alpha / 31), so
    // P(some decision) = 1 - (1 - 2/4096)^30 = 0.0145 <= alpha, exactly. Simulated rates are
    // checked against these within 3.3 binomial sd (sqrt(p (1 - p) / R)).
    const double alpha = spec(Expect::either, "g").alpha;
    gs::engine::Rng rng(2501);
    const int R = 4000;
    auto half = [](int) { return 0.5; };
    auto none = [](int) { return 0.0; };
    int per6 = 0, holm6 = 0, holm12 = 0, holm12u = 0;
    for (int r = 0; r < R; ++r) {
        const auto six = coin_family(6, half, none, rng);
        auto any = [](const std::vector<PointTest>& t) {
            for (const PointTest& x : t)
                if (x.state != "undetermined") return true;
            return false;
        };
        per6 += any(states(six, alpha, false));
        holm6 += any(states(six, alpha, true));
        holm12 += any(states(coin_family(12, half, none, rng), alpha, true));
        // A third of the runs undetermined, the rest fair coins: counted against, they make
        // every decision rarer (12 of 12 decided the same way: (1/3)^12 per direction).
        holm12u +=
            any(states(coin_family(
                           12, [](int) { return 1.0 / 3; }, [](int) { return 1.0 / 3; }, rng),
                       alpha, true));
    }
    auto band = [&](double p) { return 3.3 * std::sqrt(p * (1 - p) / R); };
    const double before = 1 - std::pow(1 - 2.0 / 64, 30),
                 after12 = 1 - std::pow(1 - 2.0 / 4096, 30);
    CHECK(before == Approx(0.614).margin(5e-4));
    CHECK(static_cast<double>(per6) / R == Approx(before).margin(band(before)));
    CHECK(holm6 == 0);
    CHECK(static_cast<double>(holm12) / R == Approx(after12).margin(band(after12)));
    CHECK(after12 <= alpha);
    CHECK(static_cast<double>(holm12u) / R <= alpha + band(alpha));
}

TEST_CASE("analysis: a plateau at 0.4 no longer locates a transition by one unanimous value",
          "[analysis][transitions]") {
    // A bulk-present fraction of 1 over the 12 largest grid values and a plateau at 0.4 over the
    // 18 below it (the rest absent): gamma_2 has no location, the fraction never reaches 0. Per
    // value, 6 seeds: a plateau value is decided "absent" when all 6 are absent, 0.6^6 = 0.047,
    // so P(some plateau value absent) = 1 - (1 - 0.6^6)^18 = 0.577, and the transition is then
    // "located" (present above, absent below). Under Holm nothing is decided with 6 seeds. With
    // 12 seeds Holm decides the 12 unanimous values present and then a plateau value absent only
    // at 12 of 12 (11 of 12: 13/4096 > alpha / 48): 1 - (1 - 0.6^12)^18 = 0.038; the majority
    // there is in fact absent (0.6), so this is not a false decision of the test, but it is 20
    // times rarer than per value at 12 seeds (P(a >= 10 | 12, 0.6) = 0.083 per value: 0.79 over
    // the plateau). Rates within 3.3 binomial sd of the exact values.
    const double alpha = spec(Expect::either, "g").alpha;
    gs::engine::Rng rng(2502);
    const int R = 3000;
    auto pres = [](int i) { return i >= 18 ? 1.0 : 0.4; };
    auto none = [](int) { return 0.0; };
    auto absent_on_plateau = [](const std::vector<PointTest>& t) {
        for (int i = 0; i < 18; ++i)
            if (t[static_cast<std::size_t>(i)].state == "absent") return true;
        return false;
    };
    int per6 = 0, holm6 = 0, per12 = 0, holm12 = 0, located6 = 0, located6_holm = 0;
    DecisionSpec d = spec(Expect::present_above, "gamma_2");
    d.sign_test = true;
    DecisionSpec per = d;
    per.grid_control = DecisionSpec::GridControl::per_value;
    for (int r = 0; r < R; ++r) {
        const auto six = coin_family(6, pres, none, rng);
        per6 += absent_on_plateau(states(six, alpha, false));
        holm6 += absent_on_plateau(states(six, alpha, true));
        const auto twelve = coin_family(12, pres, none, rng);
        per12 += absent_on_plateau(states(twelve, alpha, false));
        holm12 += absent_on_plateau(states(twelve, alpha, true));
        if (r < 600) { // the full transition (with a short bootstrap): located or not
            located6 +=
                find_transition(six, PresentWhen::positive, {20, 1}, per).status == "located";
            located6_holm +=
                find_transition(six, PresentWhen::positive, {20, 1}, d).status == "located";
        }
    }
    auto band = [](double p, int n) { return 3.3 * std::sqrt(p * (1 - p) / n); };
    const double e_per6 = 1 - std::pow(1 - std::pow(0.6, 6), 18);
    const double e_holm12 = 1 - std::pow(1 - std::pow(0.6, 12), 18);
    const double e_per12 = 1 - std::pow(1 - binom_tail(10, 12, 0.6), 18);
    CHECK(e_per6 == Approx(0.577).margin(5e-4));
    CHECK(static_cast<double>(per6) / R == Approx(e_per6).margin(band(e_per6, R)));
    CHECK(holm6 == 0);
    CHECK(static_cast<double>(per12) / R == Approx(e_per12).margin(band(e_per12, R)));
    CHECK(static_cast<double>(holm12) / R == Approx(e_holm12).margin(band(e_holm12, R)));
    // Located needs every plateau value decided absent to lie below every value decided present:
    // a plateau value of 6 present (0.4^6 = 0.004 each) can interleave, so located <= absent.
    CHECK(static_cast<double>(located6) / 600 <= e_per6 + band(e_per6, 600));
    // and it is located at least when no plateau value is decided present: >= 0.577 (1 -
    // 0.4^6)^18 = 0.535.
    const double e_lo = e_per6 * std::pow(1 - std::pow(0.4, 6), 18);
    CHECK(static_cast<double>(located6) / 600 >= e_lo - band(e_lo, 600));
    CHECK(located6_holm == 0);
}

TEST_CASE("analysis: the t-test over the grid keeps its family-wise size and finds a clear step",
          "[analysis][transitions]") {
    // Null grids: 12 values x 6 seeds N(0, 1), every value's true mean 0. The t-test is exact, and
    // p_present = 1 - p_absent, so per value at alpha some value is decided with probability
    // 1 - (1 - 2 alpha)^12 = 0.4281; under Holm over the 24 one-sided tests the first step is
    // Bonferroni's and nothing is decided unless it rejects, so P(some decision) = 1 - (1 -
    // alpha / 12)^12 = 0.02250 exactly (independent values). Rates within 3.3 binomial sd.
    const double alpha = spec(Expect::either, "g").alpha;
    gs::engine::Rng rng(2503);
    const int R = 4000;
    DecisionSpec holm = spec(Expect::present_below, "gamma_1");
    auto decided = [&](const std::vector<SeriesPoint>& pts, bool grid) {
        std::vector<PointTest> t;
        for (const SeriesPoint& sp : pts)
            t.push_back(point_test(sp.gamma_n, sp.values, PresentWhen::positive, alpha));
        if (grid) control_grid(t, alpha);
        for (const PointTest& x : t)
            if (x.state != "undetermined") return true;
        return false;
    };
    int per_any = 0, holm_any = 0, holm_located = 0;
    for (int r = 0; r < R; ++r) {
        const auto null = family([](double) { return 0.0; }, 6, 1.0, rng);
        per_any += decided(null, false);
        holm_any += decided(null, true);
        if (r < 400) {
            // The full rule on the null grid: a transition needs decisions on both sides.
            holm_located +=
                find_transition(null, PresentWhen::positive, {20, 1}, holm).status == "located";
        }
    }
    auto band = [&](double p, int n) { return 3.3 * std::sqrt(p * (1 - p) / n); };
    const double e_per = 1 - std::pow(1 - 2 * alpha, 12), e_holm = 1 - std::pow(1 - alpha / 12, 12);
    CHECK(e_per == Approx(0.4281).margin(5e-4));
    CHECK(e_holm == Approx(0.02250).margin(5e-5));
    CHECK(static_cast<double>(per_any) / R == Approx(e_per).margin(band(e_per, R)));
    CHECK(static_cast<double>(holm_any) / R == Approx(e_holm).margin(band(e_holm, R)));
    CHECK(static_cast<double>(holm_located) / 400 <= e_holm + band(e_holm, 400));
    // A clear step (mean +1 below gamma_n = 1000, -1 above, seed sd 0.3: t ~ 8 at 5 dof, p ~
    // 2.5e-4 < alpha / 24 = 9.5e-4) is still decided on both sides and located under Holm, within
    // the bracket around ln 1000.
    int located = 0, in_bracket = 0;
    const int S = 200;
    for (int r = 0; r < S; ++r) {
        const auto step =
            family([](double lg) { return lg < std::log(1000.0) ? 1.0 : -1.0; }, 6, 0.3, rng);
        const Transition t = find_transition(step, PresentWhen::positive, {50, 2}, holm);
        located += t.status == "located";
        in_bracket += t.status == "located" && t.estimate > 658 && t.estimate < 1520;
    }
    // Each of the 12 values is decided with probability >= 0.7 (t_5 beyond the Holm level at
    // its true t of 1 / (0.3 / sqrt 6) = 8.2); locating needs one decided value on each side of
    // the step, which all but (0.3)^6 of the grids have.
    CHECK(located >= S - 3);
    CHECK(in_bracket == located);
}
