// Order-parameter steps and grid-wide decisions (analysis/order): the step fit against exact and
// synthetic data with known parameters (recovery, interval coverage, unresolved steps), and the
// family-wise rules against hand-computed values and their size on synthetic families.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/flow/indicators.hpp"
#include "analysis/order/family.hpp"
#include "analysis/order/half_range.hpp"
#include "analysis/order/step_fit.hpp"

using namespace gs::analysis;

namespace {

// 12 values log-spaced over [50, 4e4], as sweeps/convergence-narrow.yaml.
std::vector<double> grid_x() {
    std::vector<double> x;
    for (int i = 0; i < 12; ++i)
        x.push_back(std::log(50.0) + i * (std::log(4e4) - std::log(50.0)) / 11);
    return x;
}

std::vector<CurvePoint> synthetic(double m, double d, double x0, double w, double se,
                                  std::mt19937_64* rng) {
    std::vector<CurvePoint> pts;
    std::normal_distribution<double> n(0, 1);
    for (double x : grid_x())
        pts.push_back({x, step_value(m, d, x0, w, x) + (rng ? se * n(*rng) : 0.0), se});
    return pts;
}

} // namespace

TEST_CASE("order: the step fit recovers a step from exact data", "[order]") {
    const double x0 = std::log(2000.0), w = 0.9;
    StepFitSpec spec;
    spec.draws = 50;
    const StepFit f = fit_step(synthetic(7, -3, x0, w, 1e-6, nullptr), spec);
    REQUIRE(f.ok);
    CHECK(f.centre.value == Approx(x0).margin(1e-6));
    CHECK(f.width.value == Approx(w).margin(1e-6));
    CHECK(f.low.value == Approx(10).margin(1e-6));
    CHECK(f.high.value == Approx(4).margin(1e-6));
    // 10 % and 90 % of the rise at x0 -+ w atanh(0.8).
    CHECK(f.onset_low.value == Approx(x0 - w * std::atanh(0.8)).margin(1e-6));
    CHECK(f.onset_high.value == Approx(x0 + w * std::atanh(0.8)).margin(1e-6));
    CHECK(std::isnan(f.zero.value)); // 7 - 3 tanh never reaches 0
    CHECK(f.centre_inside);
}

TEST_CASE("order: the step's zero crossing is where m + d tanh((x - x0)/w) = 0", "[order]") {
    const double x0 = std::log(3000.0), w = 1.2;
    StepFitSpec spec;
    spec.draws = 100;
    const StepFit f = fit_step(synthetic(-0.2, -0.6, x0, w, 1e-5, nullptr), spec);
    REQUIRE(f.ok);
    REQUIRE(std::isfinite(f.zero.value));
    CHECK(f.zero.value == Approx(x0 + w * std::atanh(-0.2 / 0.6)).margin(1e-5));
}

TEST_CASE("order: the step centre's 95 % interval covers the truth in 95 % of noisy grids",
          "[order]") {
    // 300 synthetic grids, noise se = 0.4 against a rise of 6: the fraction of intervals that
    // cover the true centre is Binomial(300, 0.95) / 300 if the intervals are right, sd 0.0126;
    // accept within 3 sd below (0.912) and above (0.988).
    const double x0 = std::log(2000.0), w = 0.9;
    std::mt19937_64 rng(7);
    StepFitSpec spec;
    spec.draws = 300;
    int covered = 0, fits = 0;
    for (int k = 0; k < 300; ++k) {
        spec.seed = 100 + static_cast<std::uint64_t>(k);
        const StepFit f = fit_step(synthetic(7, -3, x0, w, 0.4, &rng), spec);
        if (!f.ok) continue;
        ++fits;
        if (f.centre.lo <= x0 && x0 <= f.centre.hi) ++covered;
    }
    REQUIRE(fits == 300);
    const double c = static_cast<double>(covered) / fits;
    CHECK(c >= 0.912);
    CHECK(c <= 0.988);
}

TEST_CASE("order: a flat curve or a step beyond the grid is not located inside it", "[order]") {
    std::mt19937_64 rng(3);
    StepFitSpec spec;
    spec.draws = 300;
    // No step at all: the centre is not pinned inside the grid.
    const StepFit flat = fit_step(synthetic(5, 0, 6.0, 1.0, 0.3, &rng), spec);
    CHECK_FALSE(flat.centre_inside);
    // A step centred at 2e5, two grid spacings beyond the highest value (4e4).
    const StepFit beyond = fit_step(synthetic(7, -3, std::log(2e5), 0.5, 0.2, &rng), spec);
    CHECK_FALSE(beyond.centre_inside);
    // The share of refits that locate it inside the grid: a step centred mid-grid with errors a
    // tenth of its rise lands inside in every refit (its 95 % interval is a fraction of the grid),
    // the one centred beyond the grid's end in few (by symmetry at most about half would if it
    // sat on the edge; two spacings beyond, far fewer).
    const StepFit mid = fit_step(synthetic(7, -3, 7.0, 1.0, 0.3, &rng), spec);
    REQUIRE(mid.ok);
    CHECK(mid.centre_in_grid == 1.0);
    CHECK(beyond.centre_in_grid < 0.5);
    CHECK(mid.zero_in_grid == 0.0); // 7 - 3 tanh never reaches 0
    // Too few points.
    std::vector<CurvePoint> few = synthetic(7, -3, 7.0, 1.0, 0.1, nullptr);
    few.resize(4);
    CHECK_FALSE(fit_step(few, spec).ok);
}

TEST_CASE("order: sign-test p-values and undetermined runs counted against", "[order]") {
    CHECK(sign_test_p(6, 6) == Approx(1.0 / 64));
    CHECK(sign_test_p(5, 6) == Approx(7.0 / 64));
    CHECK(sign_test_p(0, 6) == 1.0);
    CHECK(sign_test_p(12, 12) == Approx(1.0 / 4096));
    // 6 present and 2 undetermined: k = 6 of n = 8, (C(8,6) + C(8,7) + C(8,8)) / 256 = 37 / 256.
    const SignPValues s = sign_p_values({6, 0, 2});
    CHECK(s.present == Approx(37.0 / 256));
    CHECK(s.absent == 1.0);
}

TEST_CASE("order: Holm and Benjamini-Hochberg against hand-worked examples", "[order]") {
    const std::vector<double> p = {0.01, 0.04, 0.03, 0.005};
    // Holm at 0.05: 0.005 <= 0.05/4, 0.01 <= 0.05/3, 0.03 > 0.05/2 stops.
    CHECK(holm(p, 0.05) == std::vector<bool>{true, false, false, true});
    // BH at 0.05: p_(4) = 0.04 <= 4 * 0.05 / 4, so all four.
    CHECK(benjamini_hochberg(p, 0.05) == std::vector<bool>{true, true, true, true});
    // BH at 0.03: ranks 1..4 thresholds 0.0075, 0.015, 0.0225, 0.03: the largest r with p_(r)
    // <= r q / m is 2 (0.01 <= 0.015; 0.03 > 0.0225; 0.04 > 0.03).
    CHECK(benjamini_hochberg(p, 0.03) == std::vector<bool>{true, false, false, true});
}

TEST_CASE("order: family-wise size over a grid of fair coins", "[order]") {
    // 30 grid values x 6 seeds with presence a fair coin: the per-value one-sided sign test at
    // alpha = Phi(-2) = 0.0228 decides a value only when all 6 agree (p = 1/64; 5 of 6 give
    // 7/64), in either direction with probability 2/64, so P(some false decision over the grid)
    // = 1 - (1 - 1/32)^30 = 0.614. Holm's rule over the 60 tests keeps it <= alpha. 20000
    // families: sd of an estimated rate p is sqrt(p (1 - p) / 20000) <= 0.0035; checks at 3 sd.
    std::mt19937_64 rng(11);
    std::bernoulli_distribution coin(0.5);
    const int families = 20000;
    int any_per_value = 0, any_holm = 0;
    const double alpha = 0.0227501319; // Phi(-2)
    for (int f = 0; f < families; ++f) {
        std::vector<SeedCounts> grid(30);
        bool per_value = false;
        for (SeedCounts& c : grid) {
            for (int s = 0; s < 6; ++s)
                (coin(rng) ? c.present : c.absent) += 1;
            const SignPValues sp = sign_p_values(c);
            per_value = per_value || sp.present <= alpha || sp.absent <= alpha;
        }
        any_per_value += per_value;
        for (int d : decide_grid(grid, alpha))
            if (d != 0) {
                ++any_holm;
                break;
            }
    }
    const double expected = 1 - std::pow(1 - 1.0 / 32, 30);
    CHECK(static_cast<double>(any_per_value) / families ==
          Approx(expected).margin(3 * std::sqrt(expected * (1 - expected) / families)));
    CHECK(static_cast<double>(any_holm) / families <=
          alpha + 3 * std::sqrt(alpha * (1 - alpha) / families));
}

TEST_CASE("order: Holm over the grid still decides unanimous 12-seed values", "[order]") {
    // 12 of 12 agreeing: p = 1/4096 = 2.4e-4 <= Phi(-2) / 60 = 3.8e-4, so a clear grid is
    // decided everywhere even as the last of 60 tests; 6 of 6 (1/64) never can be.
    std::vector<SeedCounts> grid(30, SeedCounts{12, 0, 0});
    for (int d : decide_grid(grid, 0.0227501319))
        CHECK(d == 1);
    std::vector<SeedCounts> six(30, SeedCounts{0, 6, 0});
    for (int d : decide_grid(six, 0.0227501319))
        CHECK(d == 0);
}

TEST_CASE("order: the half-way crossing reads a symmetric step at its centre, and its interval "
          "covers at the nominal rate",
          "[order]") {
    // The 12-value grid is symmetric about the midpoint of its 6th and 7th values: a step
    // centred there has its largest and smallest points symmetric about m, so the level is m
    // and the linear interpolant crosses it exactly at x0.
    const std::vector<double> x = grid_x();
    const double x0 = 0.5 * (x[5] + x[6]);
    StepFitSpec spec;
    spec.draws = 300;
    spec.confidence = 0.6827;
    const HalfRange exact = fit_half_range(synthetic(5, 3, x0, 1.0, 0.1, nullptr), spec);
    REQUIRE(exact.ok);
    CHECK(exact.level == Approx(5).margin(1e-12));
    CHECK(exact.crossing.value == Approx(x0).margin(1e-12));
    CHECK(exact.located == 1.0);
    // Coverage of the 68 % interval over 200 noisy grids (errors a thirtieth of the rise):
    // Binomial(200, 0.6827) has sd 0.033, so 3 sd is [0.584, 0.782].
    std::mt19937_64 rng(11);
    int covered = 0, n = 0;
    for (int k = 0; k < 200; ++k) {
        spec.seed = 100 + static_cast<std::uint64_t>(k);
        const HalfRange h = fit_half_range(synthetic(5, 3, x0, 1.0, 0.2, &rng), spec);
        if (!std::isfinite(h.crossing.lo)) continue;
        ++n;
        covered += h.crossing.lo <= x0 && x0 <= h.crossing.hi;
    }
    REQUIRE(n == 200);
    const double rate = static_cast<double>(covered) / n;
    CHECK(rate >= 0.584);
    CHECK(rate <= 0.782);
    // A flat noisy curve crosses its own half-way level many times: rarely exactly once.
    const HalfRange flat = fit_half_range(synthetic(5, 0, x0, 1.0, 0.3, &rng), spec);
    CHECK(flat.located < 0.5);
    // Too few points.
    std::vector<CurvePoint> two = synthetic(5, 3, x0, 1.0, 0.1, nullptr);
    two.resize(2);
    CHECK_FALSE(fit_half_range(two, spec).ok);
}
