// Coverage of the transitions' bootstrap intervals (analysis/transitions/crossing.hpp) on a
// synthetic family with a known transition: how often [q16, q84] contains the true gamma_n.
#include "analysis/transitions/crossing.hpp"
#include "engine/core/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace gs::analysis;

TEST_CASE("analysis: the bootstrap 16-84 % interval of a transition covers the true one",
          "[analysis][transitions][bootstrap]") {
    // Family: S(g) = ln g* - ln g (present below g* = 1000) at 12 gamma_n log-spaced over
    // [100, 1e4], each of n = 6 seeds with independent noise N(0, sigma = 0.1). The grid
    // spacing is 0.419 in ln g and g* lies 0.209 from both bracketing points, 5 standard errors
    // of a point's mean (0.041): the bracket never changes, and the crossing, linear in the two
    // bracketing means, is nearly normal with some sd s in ln g. The percentile bootstrap over
    // seeds resamples with the plug-in variance, (n - 1)/n of the unbiased one, so [q16, q84]
    // is ln g^ +- 0.994 s sqrt((n - 1)/n) and covers ln g* with probability
    // p = 2 Phi(0.994 sqrt(5/6)) - 1 = 0.636.
    // Over R = 400 independent families the observed coverage is binomial: sd
    // sqrt(p (1 - p) / R) = 0.024; the bound 3.3 sd (two-sided 1e-3) is 0.080. The bootstrap's
    // own finite count (400 resamples) moves each end by ~0.07 s, a second-order change of p.
    // A wrong interval fails it: q25-q75 covers 0.43, no resampling 0, nominal +-s (no (n-1)/n)
    // 0.68 (inside: the test does not resolve that factor).
    const int n = 6, R = 400;
    const double sigma = 0.1, lgstar = std::log(1000.0);
    const double p = std::erf(0.994 * std::sqrt((n - 1.0) / n) / std::numbers::sqrt2);
    REQUIRE(p == Approx(0.636).margin(0.001));
    gs::engine::Rng rng(2026);
    auto normal = [&]() { // Box-Muller
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    };
    int covered = 0, located = 0;
    double bias = 0;
    for (int rep = 0; rep < R; ++rep) {
        std::vector<SeriesPoint> pts;
        for (int k = 0; k < 12; ++k) {
            SeriesPoint sp;
            sp.gamma_n = 100.0 * std::pow(100.0, k / 11.0);
            for (int s = 0; s < n; ++s)
                sp.values.push_back(lgstar - std::log(sp.gamma_n) + sigma * normal());
            pts.push_back(sp);
        }
        const Transition t =
            find_transition(pts, PresentWhen::positive, {400, static_cast<std::uint64_t>(rep + 1)});
        if (t.status != "located") continue;
        ++located;
        bias += (std::log(t.estimate) - lgstar) / R;
        if (t.q16 <= 1000.0 && 1000.0 <= t.q84) ++covered;
    }
    REQUIRE(located == R); // the transition is 5 standard errors from either bracket point
    const double cov = static_cast<double>(covered) / R;
    const double sd = std::sqrt(p * (1 - p) / R);
    INFO("coverage " << cov << " expected " << p << " +- " << 3.3 * sd << ", mean bias " << bias);
    CHECK(std::abs(cov - p) < 3.3 * sd);
    // The estimate itself: unbiased to within its standard error over R families (s ~ 0.05 in
    // ln g: mean over 400 within 3.3 s / 20 = 0.008).
    CHECK(std::abs(bias) < 0.008);
}

TEST_CASE("analysis: the bootstrap quantiles interpolate between order statistics (type 7)",
          "[analysis][transitions][bootstrap]") {
    // With two resamples whose crossings la < lb (ln gamma_n), the type-7 quantile at q is
    // la + q (lb - la): the median is their midpoint, and ln q84 - ln q16 = 0.68 (lb - la) is
    // twice ln median - ln q16 = 0.34 (lb - la). A quantile without the interpolation
    // (the lower order statistic) gives q16 = median = q84 = la.
    std::vector<SeriesPoint> pts;
    for (int k = 0; k < 12; ++k) {
        SeriesPoint sp;
        sp.gamma_n = 100.0 * std::pow(100.0, k / 11.0);
        for (int s = 0; s < 4; ++s) // 4 seeds, deterministic scatter +-0.1
            sp.values.push_back(std::log(1000.0) - std::log(sp.gamma_n) +
                                0.1 * ((s * 7 + k * 3) % 5 - 2) / 2.0);
        pts.push_back(sp);
    }
    const Transition t = find_transition(pts, PresentWhen::positive, {2, 5});
    REQUIRE(t.status == "located");
    REQUIRE(t.located_fraction == 1.0);
    const double l16 = std::log(t.q16), l50 = std::log(t.median), l84 = std::log(t.q84);
    REQUIRE(l84 - l16 > 1e-6); // the two resamples differ (else the seed would need changing)
    CHECK((l84 - l16) / (l50 - l16) == Approx(2.0).epsilon(1e-9));
}
