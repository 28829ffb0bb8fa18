// The emulator and history matching (analysis/emulate) on analytic functions: predictions
// within their stated uncertainty, leave-one-out validation that accepts a good emulator and
// refuses a bad one, and the waves on a noisy synthetic simulator of 6 factors and a categorical
// factor whose truth is known: the true point is never ruled out, the space shrinks, the loop
// stops by itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "analysis/emulate/emulator.hpp"
#include "analysis/emulate/figures.hpp"
#include "analysis/emulate/history_match.hpp"
#include "engine/core/errors.hpp"

using namespace gs::analysis;

namespace {

double smooth2(double a, double b) {
    return std::sin(3 * a) + b * b;
}

// "x1", "f2", ...: appended rather than built with operator+ (GCC 12 warns falsely with
// -Wrestrict on a literal + std::to_string).
std::string indexed(const char* stem, int i) {
    std::string s(stem);
    s.append(std::to_string(i));
    return s;
}

// n factors over [0, 1], named x1 ... xn.
std::vector<CalibrationFactor> unit_factors(int n) {
    std::vector<CalibrationFactor> factors;
    for (int j = 0; j < n; ++j)
        factors.push_back({indexed("x", j + 1), 0.0, 1.0});
    return factors;
}

} // namespace

TEST_CASE("emulate: predictions of a smooth function are within their uncertainty", "[emulate]") {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> n(0, 1);
    TrainingSet t;
    const double sd = 0.02;
    for (int i = 0; i < 40; ++i) {
        const double a = u(rng), b = u(rng);
        t.x.push_back({a, b});
        t.y.push_back(smooth2(a, b) + sd * n(rng));
        t.noise_var.push_back(sd * sd);
    }
    const Emulator e = Emulator::fit(t, {0, 0}, {1, 1});
    // 200 fresh points: the share of |error| / sd_pred <= 2 is ~95 % for a calibrated emulator;
    // Binomial(200, 0.95) has sd 0.015, so at least 0.85 (more than 6 sd below) must hold, and
    // the errors must be small against the function's range (~2): rmse < 0.05.
    int within = 0;
    double se2 = 0;
    for (int i = 0; i < 200; ++i) {
        const double a = u(rng), b = u(rng);
        const Prediction p = e.predict({a, b});
        const double err = p.mean - smooth2(a, b);
        within += std::abs(err) <= 2 * std::sqrt(p.var);
        se2 += err * err;
    }
    CHECK(within >= 170);
    CHECK(std::sqrt(se2 / 200) < 0.05);
    const LooDiagnostics l = e.leave_one_out();
    CHECK(l.passed);
    CHECK(l.z.size() == 40);
}

// A calibration replays its waves in every `study run` and must design the same next wave
// from the same runs: a fit of the same data gives bit-identical predictions and leave-one-out
// errors, for a training set as large as a calibration's (110 points of 8 inputs), where
// OpenTURNS would otherwise share the likelihood's work among threads in a varying order.
TEST_CASE("emulate: the same data give bit-identical emulators", "[emulate]") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    TrainingSet t;
    for (int i = 0; i < 110; ++i) {
        std::vector<double> x(8);
        double y = 0;
        for (int j = 0; j < 8; ++j) {
            x[j] = u(rng);
            y += std::sin(3 * x[j] + j) / (1 + j);
        }
        t.x.push_back(x);
        t.y.push_back(y + 0.05 * (u(rng) - 0.5));
        t.noise_var.push_back(0.05 * 0.05 / 12);
    }
    const std::vector<double> lo(8, 0.0), hi(8, 1.0);
    const Emulator a = Emulator::fit(t, lo, hi);
    for (int k = 0; k < 3; ++k) {
        const Emulator b = Emulator::fit(t, lo, hi);
        for (int i = 0; i < 50; ++i) {
            std::vector<double> x(8);
            for (double& v : x)
                v = u(rng);
            const Prediction pa = a.predict(x), pb = b.predict(x);
            REQUIRE(pa.mean == pb.mean);
            REQUIRE(pa.var == pb.var);
        }
        const LooDiagnostics la = a.leave_one_out(), lb = b.leave_one_out();
        REQUIRE(la.z == lb.z);
    }
}

TEST_CASE("emulate: leave-one-out refuses an emulator whose noise is understated", "[emulate]") {
    // The responses carry noise of sd 0.3 but are declared with sd 0.001 and the function is
    // rough on the design's scale: the standardised errors are far beyond 3.
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> n(0, 1);
    TrainingSet t;
    for (int i = 0; i < 30; ++i) {
        const double a = u(rng);
        t.x.push_back({a});
        t.y.push_back(std::sin(40 * a) + 0.3 * n(rng));
        t.noise_var.push_back(1e-6);
    }
    const Emulator e = Emulator::fit(t, {0}, {1});
    const LooDiagnostics l = e.leave_one_out();
    CHECK_FALSE(l.passed);
    CHECK(l.verdict.find("not valid") == 0);
}

TEST_CASE("emulate: bad training sets are refused with the reason", "[emulate]") {
    TrainingSet t;
    t.x = {{0.1}, {0.2}, {0.3}};
    t.y = {1, 2, 3};
    CHECK_THROWS_AS(Emulator::fit(t, {0}, {1}), gs::InputError); // 3 points < d + 3 = 4
    t.x.push_back({0.4});
    t.y.push_back(4);
    CHECK_THROWS_AS(Emulator::fit(t, {1}, {1}), gs::InputError); // empty range
    t.noise_var = {0.1};
    CHECK_THROWS_AS(Emulator::fit(t, {0}, {1}), gs::InputError); // sizes differ
}

namespace {

// Three responses of six factors in [0, 1] and a two-level categorical factor c.
std::vector<double> synthetic_truth(int c, const std::vector<double>& x) {
    const double pi = 3.14159265358979323846;
    return {2 * std::sin(pi * x[0]) + x[1] + 0.5 * x[2] * x[2] + 0.8 * c,
            x[0] * x[3] + std::exp(x[4]) - x[5] + 0.3 * c * x[1],
            (x[1] - 0.5) * (x[1] - 0.5) + x[2] * x[4] + 0.5 * x[3]};
}

} // namespace

TEST_CASE("emulate: history matching keeps the true point, shrinks the space and stops",
          "[emulate]") {
    const std::vector<double> truth = {0.3, 0.6, 0.4, 0.7, 0.2, 0.5};
    const int true_level = 1;
    const double noise = 0.1;
    const std::vector<CalibrationFactor> factors = unit_factors(6);
    const std::vector<double> z = synthetic_truth(true_level, truth);
    std::vector<CalibrationTarget> targets;
    for (int t = 0; t < 3; ++t)
        targets.push_back(
            {indexed("f", t + 1), z[static_cast<std::size_t>(t)], noise * noise, 0.0});
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0, 1);
    int calls = 0;
    const Simulator sim = [&](int level, const std::vector<std::vector<double>>& pts) {
        ++calls;
        std::vector<SimulatorOutput> out;
        for (const auto& p : pts) {
            SimulatorOutput o;
            for (double v : synthetic_truth(level, p)) {
                o.mean.push_back(v + noise * n(rng));
                o.var.push_back(noise * noise);
            }
            out.push_back(o);
        }
        return out;
    };
    HistoryMatchSpec spec;
    spec.levels = 2;
    spec.first_wave_runs = 40;
    spec.runs_per_wave = 30;
    spec.candidates = 3000;
    spec.max_waves = 5;
    const HistoryMatch hm = history_match(factors, targets, sim, spec);
    REQUIRE_FALSE(hm.waves.empty());
    CHECK_FALSE(hm.waves.back().stop.empty()); // it stopped by itself, with a reason
    // The true point stays non-implausible after every wave.
    for (std::size_t w = 1; w <= hm.waves.size(); ++w)
        CHECK(hm.non_implausible(true_level, truth, static_cast<int>(w)));
    // The first wave's emulators were valid and cut; the space shrank to a small share.
    CHECK(hm.waves.front().used[static_cast<std::size_t>(true_level)][0]);
    // Against the exact non-implausible set of the true level (the function itself, observation
    // error only, cut at 3), on 20000 fresh points: the emulated space keeps at least 90 % of it
    // (only points near its boundary, where emulator error moves I across 3, may be lost) and is
    // at most twice its size (the emulators' own variance widens it; a factor 2 in 6 dimensions
    // is a boundary moved by about 12 % of the set's radius).
    int exact = 0, exact_kept = 0, kept = 0;
    for (const auto& x : sobol_points(factors, 20000, 99)) {
        const std::vector<double> f = synthetic_truth(true_level, x);
        double I = 0;
        for (std::size_t t = 0; t < 3; ++t)
            I = std::max(I, std::abs(f[t] - z[t]) / noise);
        const bool k = hm.non_implausible(true_level, x);
        exact += I <= 3;
        exact_kept += I <= 3 && k;
        kept += k;
    }
    REQUIRE(exact > 100);
    CHECK(exact_kept >= 0.9 * exact);
    CHECK(kept <= 2 * exact);
    for (std::size_t w = 1; w < hm.waves.size(); ++w)
        CHECK(hm.waves[w].fraction <= hm.waves[w - 1].fraction);
}

TEST_CASE("emulate: an unreachable target empties the space and says so", "[emulate]") {
    // f1 <= 2 + 1 + 0.5 + 0.8 = 4.3 everywhere: a target of 10 with sd 0.1 is 57 sd away.
    const std::vector<CalibrationFactor> factors = unit_factors(6);
    const std::vector<CalibrationTarget> targets = {{"f1", 10.0, 0.01, 0.0}};
    const Simulator sim = [](int level, const std::vector<std::vector<double>>& pts) {
        std::vector<SimulatorOutput> out;
        for (const auto& p : pts)
            out.push_back({{synthetic_truth(level, p)[0]}, {1e-4}, true});
        return out;
    };
    HistoryMatchSpec spec;
    spec.levels = 2;
    spec.first_wave_runs = 30;
    spec.candidates = 2000;
    const HistoryMatch hm = history_match(factors, targets, sim, spec);
    REQUIRE(hm.waves.size() == 1);
    CHECK(hm.waves.front().fraction == 0);
    CHECK(hm.waves.front().stop.find("empty") == 0);
}

// Two targets each met on a strip of the box but never together: q1 = x1 + x2 / 2 observed 0.3,
// q2 = x1 - x2 / 2 observed 0.9 (sd 0.03 each; noise-free linear responses, which the emulator's
// linear trend reproduces). Together they need x2 = q1 - q2 = -0.6 +- 0.18, outside [0, 1]: the
// pair keeps nothing, and target_compatibility must say that the pair, not either target alone,
// empties the box.
TEST_CASE("emulate: target compatibility finds the pair that cannot be met together", "[emulate]") {
    const std::vector<CalibrationFactor> factors = unit_factors(3);
    const std::vector<CalibrationTarget> targets = {{"q1", 0.3, 0.03 * 0.03, 0.0},
                                                    {"q2", 0.9, 0.03 * 0.03, 0.0}};
    const Simulator sim = [](int, const std::vector<std::vector<double>>& pts) {
        std::vector<SimulatorOutput> out;
        for (const auto& p : pts)
            out.push_back({{p[0] + p[1] / 2, p[0] - p[1] / 2}, {1e-8, 1e-8}, true});
        return out;
    };
    HistoryMatchSpec spec;
    spec.first_wave_runs = 20;
    spec.candidates = 4000;
    spec.max_waves = 1;
    const HistoryMatch hm = history_match(factors, targets, sim, spec);
    REQUIRE(hm.waves.size() == 1);
    REQUIRE(hm.waves[0].used[0][0]);
    REQUIRE(hm.waves[0].used[0][1]);
    const TargetCompatibility tc = target_compatibility(hm, factors, spec, 1, 0);
    CHECK(tc.candidates == spec.candidates);
    CHECK(tc.judged[0]);
    CHECK(tc.judged[1]);
    // Exact shares alone (x3 plays no part): the area of each strip |q - z| <= 3 sd = 0.09 in the
    // unit square, by a fine grid (q1's by hand: 0.42 x 0.18 + 0.36 x 0.18 / 2 = 0.108, the strip
    // full width for x2 <= 0.42 and tapering to 0 at x2 = 0.78). The emulator's variance widens
    // each strip slightly: tolerance 0.02.
    double exact1 = 0, exact2 = 0;
    const int n = 600;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x1 = (i + 0.5) / n, x2 = (j + 0.5) / n;
            exact1 += std::abs(x1 + x2 / 2 - 0.3) <= 0.09;
            exact2 += std::abs(x1 - x2 / 2 - 0.9) <= 0.09;
        }
    exact1 /= n * n;
    exact2 /= n * n;
    CHECK(exact1 == Approx(0.108).margin(0.002));
    CHECK(tc.kept[0][0] == Approx(exact1).margin(0.02));
    CHECK(tc.kept[1][1] == Approx(exact2).margin(0.02));
    CHECK(tc.kept[0][1] == 0);
    CHECK(tc.kept[1][0] == 0);
    CHECK(tc.kept_all == 0);
    CHECK(tc.kept_all == hm.waves[0].level_fraction[0]);
    // Each target's emulated response: the linear responses reproduced within 3 sd of the
    // prediction (plus 1e-3 for the noise-free fit's numerical floor).
    for (const std::vector<double>& x : {std::vector<double>{0.3, 0.4, 0.5}, {0.8, 0.1, 0.9}}) {
        const auto p1 = hm.target_prediction(0, x, 0);
        const auto p2 = hm.target_prediction(0, x, 1);
        REQUIRE(p1);
        REQUIRE(p2);
        CHECK(std::abs(p1->mean - (x[0] + x[1] / 2)) <= 3 * std::sqrt(p1->var) + 1e-3);
        CHECK(std::abs(p2->mean - (x[0] - x[1] / 2)) <= 3 * std::sqrt(p2->var) + 1e-3);
    }
    // What stops the candidates: every one is ruled out, by whichever target is further off.
    CHECK(tc.stops[0] + tc.stops[1] == Approx(1.0 - tc.kept_all));
    CHECK(tc.stops[0] > 0.3);
    CHECK(tc.stops[1] > 0.3);
    const std::string csv = compatibility_csv({tc}, {"all"}, {"q1@1", "q2@1"});
    CHECK_THAT(csv, Catch::Contains("\n1,all,q1@1,q2@1,1,1,"));
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 2 + 3);
}

// A small wave in a small NROY space: wave 1 (8 points over 3 factors) keeps the strip
// |x1 - 0.2| <= 3 x 0.03 (plus the emulator's variance), about 0.2 of the box, so only one or two
// of its points lie inside; with wave 2's 3 new points that is fewer than the 3 + 3 an emulator
// needs. Wave 2's emulator then trains on every run of the level (all 11) instead of none.
TEST_CASE("emulate: too few runs inside the space train on every run of the level", "[emulate]") {
    const std::vector<CalibrationFactor> factors = unit_factors(3);
    const std::vector<CalibrationTarget> targets = {{"q", 0.2, 0.03 * 0.03, 0.0}};
    const Simulator sim = [](int, const std::vector<std::vector<double>>& pts) {
        std::vector<SimulatorOutput> out;
        for (const auto& p : pts)
            out.push_back({{p[0] + 0.1 * p[1] * p[2]}, {1e-8}, true});
        return out;
    };
    HistoryMatchSpec spec;
    spec.first_wave_runs = 8;
    spec.runs_per_wave = 3;
    spec.candidates = 2000;
    spec.max_waves = 2;
    spec.min_shrink = 1.0; // never stop for shrinking: wave 2 is what the test looks at
    const HistoryMatch hm = history_match(factors, targets, sim, spec);
    REQUIRE(hm.waves.size() == 2);
    REQUIRE(hm.waves[0].used[0][0]);
    int inside = 0;
    for (const auto& r : hm.runs)
        inside += hm.non_implausible(0, r.x, 1);
    REQUIRE(inside < 6); // too few inside wave 1's space for an emulator
    REQUIRE(hm.runs.size() == 11);
    REQUIRE(hm.emulators[1].em[0][0] != nullptr);
    CHECK(hm.emulators[1].em[0][0]->size() == 11);
    CHECK(hm.waves[1].used[0][0]);
    CHECK(hm.non_implausible(0, {0.2, 0.5, 0.5}));
}

TEST_CASE("emulate: maximin subsets spread out and avoid existing points", "[emulate]") {
    std::vector<CalibrationFactor> f = {{"a", 0, 1}};
    std::vector<std::vector<double>> pts;
    for (int i = 0; i <= 10; ++i)
        pts.push_back({i / 10.0});
    const auto s = maximin_subset(pts, {{0.0}}, f, 2);
    REQUIRE(s.size() == 2);
    CHECK(s[0][0] == Approx(1.0)); // farthest from the existing point at 0
    CHECK(s[1][0] == Approx(0.5)); // then farthest from both
}

TEST_CASE("emulate: an integer factor's candidates are integers in equal shares", "[emulate]") {
    // 500 .. 503: four values. The first Sobol coordinate is van der Corput's sequence: each
    // aligned block of 4 consecutive points is {c, c + 1/4, c + 2/4, c + 3/4} (c < 1/4), and a
    // shift mod 1 keeps one of them in each quarter of [0, 1): 4000 points give each value
    // exactly 1000.
    const std::vector<CalibrationFactor> f = {{"n", 500, 503, true}, {"x", 0, 1}};
    int count[4] = {0, 0, 0, 0};
    for (const auto& p : sobol_points(f, 4000, 3)) {
        REQUIRE(p[0] == std::round(p[0]));
        REQUIRE(p[0] >= 500);
        REQUIRE(p[0] <= 503);
        ++count[static_cast<int>(p[0]) - 500];
    }
    for (int c : count)
        CHECK(c == 1000);
}

namespace {

// A transition of known location: r(x, g) = a(x) (g - c(x)) with g = ln gamma_n crosses 0 at
// g = c(x) = ln 200 + 3 (x1 - 0.4) + 0.5 x2^2, with slope a(x) = 0.1 (1 + 0.5 x3). The true
// point (0.4, 0, 0.5) crosses at gamma_n 200 exactly.
double crossing_c(const std::vector<double>& x) {
    return std::log(200.0) + 3 * (x[0] - 0.4) + 0.5 * x[1] * x[1];
}
double crossing_slope(const std::vector<double>& x) {
    return 0.1 * (1 + 0.5 * x[2]);
}

// The transition tests' target (r crosses 0 at gamma_n 200, read with ln_sd) and grid (gamma_n
// 50 ... 800, doubling).
CalibrationTarget crossing_at_200(double ln_sd) {
    CalibrationTarget tg{"r", 0.0, 0.0, 0.0};
    tg.crossing = true;
    tg.ln_gamma = std::log(200.0);
    tg.ln_sd = ln_sd;
    return tg;
}
std::vector<double> doubling_grid() {
    std::vector<double> grid;
    for (double g : {50.0, 100.0, 200.0, 400.0, 800.0})
        grid.push_back(std::log(g));
    return grid;
}

} // namespace

TEST_CASE("emulate: a transition target keeps the true crossing and cuts one 3.5 ln_sd off",
          "[emulate]") {
    const double ln_sd = 0.26, noise = 0.005;
    const std::vector<CalibrationFactor> factors = unit_factors(3);
    const CalibrationTarget tg = crossing_at_200(ln_sd);
    HistoryMatchSpec spec;
    spec.ln_gamma_grid = doubling_grid();
    spec.first_wave_runs = 20;
    spec.runs_per_wave = 15;
    spec.candidates = 2000;
    spec.max_waves = 4;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n(0, 1);
    const Simulator sim = [&](int, const std::vector<std::vector<double>>& pts) {
        std::vector<SimulatorOutput> out;
        for (const auto& p : pts) {
            SimulatorOutput o{{0.0}, {0.0}, true, {{}}, {{}}};
            for (double g : spec.ln_gamma_grid) {
                o.curve_mean[0].push_back(crossing_slope(p) * (g - crossing_c(p)) + noise * n(rng));
                o.curve_var[0].push_back(noise * noise);
            }
            out.push_back(o);
        }
        return out;
    };
    const HistoryMatch hm = history_match(factors, {tg}, sim, spec);
    REQUIRE_FALSE(hm.waves.empty());
    REQUIRE(hm.waves.front().used[0][0]); // the emulator of (x, ln gamma_n) passed its LOO
    const std::vector<double> truth = {0.4, 0.0, 0.5};
    for (std::size_t w = 1; w <= hm.waves.size(); ++w)
        CHECK(hm.non_implausible(0, truth, static_cast<int>(w)));
    // The delta method on a response linear in ln gamma_n: I = |c - ln 200| / ln_sd /
    // sqrt(1 + Var_em / (slope ln_sd)^2). A crossing 3 ln_sd off (x1 = 0.66) sits on the cut's
    // boundary: I just below 3 by the emulator's variance, and within the emulator's error of
    // the mean (about 0.002 of a slope x ln_sd of 0.029: 0.07 in I) of it; 3.5 ln_sd off
    // (x1 = 0.703) is cut. The emulated slope matches a(x) to 5 % (the central difference of a
    // mean fitted to 5 grid values with noise 0.005 over a span of 2.8 in ln gamma_n).
    const Emulator& em = *hm.emulators.front().em[0][0];
    // The response at the target's gamma_n by the latest validated emulator: 0 at the truth
    // (r = a (g - c) with c = ln 200), within 3 sd of the prediction and the runs' noise.
    const auto at_truth = hm.target_prediction(0, truth, 0);
    REQUIRE(at_truth);
    CHECK(std::abs(at_truth->mean) <= 3 * std::sqrt(at_truth->var + noise * noise));
    const std::vector<double> at3 = {0.4 + 3 * ln_sd / 3, 0.0, 0.5};
    const std::vector<double> at35 = {0.4 + 3.5 * ln_sd / 3, 0.0, 0.5};
    const CrossingTerms c3 = crossing_implausibility(em, at3, tg);
    CHECK(c3.slope == Approx(crossing_slope(at3)).epsilon(0.05));
    CHECK(c3.implausibility > 2.8);
    CHECK(c3.implausibility < 3.15);
    CHECK(crossing_implausibility(em, at35, tg).implausibility > 3.2);
    CHECK_FALSE(hm.non_implausible(0, at35));
    // The transition's own units: I by hand from the terms.
    CHECK(c3.implausibility ==
          Approx(std::abs(c3.mean) / std::sqrt(c3.var + c3.slope * c3.slope * ln_sd * ln_sd)));
    // Against the exact non-implausible set |c(x) - ln 200| <= 3 ln_sd on 20000 fresh points:
    // kept at least 90 % of it and at most twice its size (as the test of point targets).
    int exact = 0, exact_kept = 0, kept = 0;
    for (const auto& x : sobol_points(factors, 20000, 99)) {
        const bool in = std::abs(crossing_c(x) - std::log(200.0)) <= 3 * ln_sd;
        const bool k = hm.non_implausible(0, x);
        exact += in;
        exact_kept += in && k;
        kept += k;
    }
    REQUIRE(exact > 1000);
    CHECK(exact_kept >= 0.9 * exact);
    CHECK(kept <= 2 * exact);

    // The figures' data (one level; the map's y is the runner-up factor). The maps are made from
    // the wave's own NROY candidates: their share kept is the wave's NROY share exactly, cell by
    // cell the counts and depths add up to it.
    for (const WaveReport& r : hm.waves) {
        const ImplausibilityMap m = implausibility_map(hm, factors, spec, r.wave, 0);
        CHECK(m.candidates == spec.candidates);
        CHECK(static_cast<double>(m.kept) / m.candidates == r.level_fraction[0]);
        int cells = 0;
        double kept_cells = 0;
        for (std::size_t k = 0; k < m.count.size(); ++k) {
            cells += m.count[k];
            if (m.count[k] > 0) kept_cells += m.depth[k] * m.count[k];
        }
        CHECK(cells == m.candidates);
        CHECK(kept_cells == Approx(m.kept).margin(1e-9));
        // The crossing moves with x1 (3 per unit) and x2 (0.5 x2^2), not with x3 (the slope
        // only); x1 can make up for any x2, so only x1 constrains on its own: every slice of
        // x2 or x3 holds a candidate near the crossing (min I ~ 0), while the outer slices of x1
        // hold none (x1 in [0.9, 1]: 1.5 above ln 200, 5.8 ln_sd). x1 is the map's x.
        CHECK(m.fx == 0);
        CHECK(m.scores[0] > 1.5);
        CHECK(m.scores[1] < 0.5);
        CHECK(m.scores[2] < 0.5);
        // Cells with x1 >= 0.75 - 0.025 (the cell's lower edge) put the crossing at least
        // 3 (0.725 - 0.4) = 0.975 = 3.75 ln_sd above ln 200 (x2 only adds): every candidate
        // there is cut; the cells holding the true point's band keep some.
        for (int ix = 0; ix < m.nx; ++ix)
            for (int iy = 0; iy < m.ny; ++iy) {
                const auto k = static_cast<std::size_t>(ix * m.ny + iy);
                if ((ix + 0.5) / m.nx >= 0.75 && m.count[k] > 0) {
                    CHECK(m.min_implausibility[k] > 3);
                    CHECK(m.depth[k] == 0);
                }
            }
        const int truth_cell = static_cast<int>(0.4 * m.nx) * m.ny + 0;
        CHECK(m.depth[static_cast<std::size_t>(truth_cell)] > 0);
    }
    // The NROY file: one row per wave with its shares.
    const std::string nroy = nroy_csv(hm, {"all"});
    CHECK_THAT(nroy, Catch::Contains("wave,nroy,nroy_all\n1,"));
    CHECK(std::count(nroy.begin(), nroy.end(), '\n') == 2 + static_cast<long>(hm.waves.size()));
    // The emulator-against-run file: a row per training point (a design point's 5 gamma_n each),
    // z as defined by its columns.
    const std::string loo = loo_csv(hm, 1, {"all"}, {"r=0@200"});
    std::istringstream in(loo);
    std::string line;
    int rows = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'p') continue;
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');)
            f.push_back(c);
        REQUIRE(f.size() == 10);
        CHECK(f[2] == "r=0@200");
        const double y = std::stod(f[4]), m = std::stod(f[5]), sd = std::stod(f[6]),
                     nsd = std::stod(f[7]), z = std::stod(f[8]);
        // 10 significant digits each: y - m is off by at most 1e-10 (|y| + |m|) ~ 3e-11 against
        // a denominator of ~0.005, so z agrees to 1e-7.
        CHECK(z == Approx((y - m) / std::sqrt(sd * sd + nsd * nsd)).epsilon(1e-7).margin(1e-7));
        ++rows;
    }
    CHECK(rows == static_cast<int>(hm.emulators.front().em[0][0]->size()));
    CHECK(rows == 5 * spec.first_wave_runs);
}

// Guard stops: a point whose runs failed at some gamma_n (NaN entries) trains the emulators on
// the entries it has; a point whose runs all failed is reported, not emulated. The simulator is
// the transition above plus a point target q(x) = x1 + x2 at the grid's top; its runs "fail" at
// the two lowest gamma_n wherever x3 > 0.5 (half the box: a drive that throws grains out at low
// damping), everywhere (all entries, ok = false) where x3 > 0.9.
TEST_CASE("emulate: a point with failed gamma_n trains on the entries it has", "[emulate]") {
    const double ln_sd = 0.26, noise = 0.005;
    const std::vector<CalibrationFactor> factors = unit_factors(3);
    const CalibrationTarget tg = crossing_at_200(ln_sd);
    CalibrationTarget tq;
    tq.response = "q";
    tq.value = 0.4; // the true point's x1 + x2
    tq.obs_var = 0.05 * 0.05;
    HistoryMatchSpec spec;
    spec.ln_gamma_grid = doubling_grid();
    spec.first_wave_runs = 24;
    spec.runs_per_wave = 12;
    spec.candidates = 2000;
    spec.max_waves = 2;
    std::mt19937_64 rng(12);
    std::normal_distribution<double> n(0, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    int points = 0, all_failed = 0, entries = 0;
    const Simulator sim = [&](int, const std::vector<std::vector<double>>& pts) {
        std::vector<SimulatorOutput> out;
        for (const auto& p : pts) {
            const bool dead = p[2] > 0.9;
            SimulatorOutput o{{0.0, dead ? nan : p[0] + p[1] + noise * n(rng)},
                              {0.0, noise * noise},
                              !dead,
                              {{}, {}},
                              {{}, {}}};
            for (std::size_t k = 0; k < spec.ln_gamma_grid.size(); ++k) {
                const double g = spec.ln_gamma_grid[k];
                const bool failed = dead || (p[2] > 0.5 && k < 2);
                o.curve_mean[0].push_back(
                    failed ? nan : crossing_slope(p) * (g - crossing_c(p)) + noise * n(rng));
                o.curve_var[0].push_back(noise * noise);
                entries += !failed;
            }
            ++points;
            all_failed += dead;
            out.push_back(o);
        }
        return out;
    };
    const HistoryMatch hm = history_match(factors, {tg, tq}, sim, spec);
    REQUIRE_FALSE(hm.waves.empty());
    const WaveReport& w1 = hm.waves.front();
    // The failures are real in the design, and both emulators were fitted and passed.
    REQUIRE(all_failed > 0);
    REQUIRE(entries < 5 * (points - all_failed));
    REQUIRE(w1.used[0][0]);
    REQUIRE(w1.used[0][1]);
    CHECK(w1.failed_runs > 0);
    // Wave 1: the crossing emulator holds exactly the measured (point, gamma_n) entries of its
    // points, the point target's emulator a row per point that did not fail everywhere.
    int wave1_entries = 0, wave1_alive = 0;
    for (const auto& r : hm.runs) {
        if (r.wave != 1) continue;
        wave1_alive += r.out.ok;
        for (double y : r.out.curve_mean[0])
            wave1_entries += std::isfinite(y);
    }
    CHECK(static_cast<int>(hm.emulators.front().em[0][0]->size()) == wave1_entries);
    CHECK(static_cast<int>(hm.emulators.front().em[0][1]->size()) == wave1_alive);
    CHECK(wave1_alive < spec.first_wave_runs);
    // The true point is kept, and the failed half of the box is judged, not ruled out by its
    // failures: the crossing is known there from the three gamma_n that ran. Against the exact
    // set (|c(x) - ln 200| <= 3 ln_sd and |x1 + x2 - 0.4| <= 3 sd), restricted to x3 in
    // (0.5, 0.9], most of it is kept.
    CHECK(hm.non_implausible(0, {0.4, 0.0, 0.5}));
    CHECK(hm.non_implausible(0, {0.4, 0.0, 0.7}));
    int exact = 0, exact_kept = 0;
    for (const auto& x : sobol_points(factors, 20000, 98)) {
        if (x[2] <= 0.5 || x[2] > 0.9) continue;
        const bool in = std::abs(crossing_c(x) - std::log(200.0)) <= 3 * ln_sd &&
                        std::abs(x[0] + x[1] - 0.4) <= 3 * 0.05;
        exact += in;
        exact_kept += in && hm.non_implausible(0, x);
    }
    REQUIRE(exact > 200);
    CHECK(exact_kept >= 0.9 * exact);
}

TEST_CASE("emulate: leave-one-out groups leave a point's grid out together", "[emulate]") {
    // y = x + g on a 12 x 3 grid with noise 0.01: grouped by x, the LOO prediction of a point
    // comes from the other x only; its values are reported in response units.
    std::mt19937_64 rng(4);
    std::normal_distribution<double> n(0, 1);
    TrainingSet t;
    for (int i = 0; i < 12; ++i)
        for (int k = 0; k < 3; ++k) {
            const double x = (i + 0.5) / 12, g = k / 2.0;
            t.x.push_back({x, g});
            t.y.push_back(x + g + 0.01 * n(rng));
            t.noise_var.push_back(1e-4);
            t.group.push_back(i);
        }
    const Emulator e = Emulator::fit(t, {0, 0}, {1, 1});
    const LooDiagnostics l = e.leave_one_out();
    REQUIRE(l.y.size() == 36);
    for (std::size_t p = 0; p < 36; ++p) {
        CHECK(l.y[p] == Approx(t.y[p]));
        CHECK(l.noise_sd[p] == Approx(0.01).epsilon(1e-6));
        CHECK(l.z[p] == Approx((l.y[p] - l.mean[p]) /
                               std::sqrt(l.sd[p] * l.sd[p] + l.noise_sd[p] * l.noise_sd[p])));
    }
    CHECK(l.passed);
    t.group.assign(36, 0); // one group: nothing left to predict it from
    CHECK_THROWS_AS(Emulator::fit(t, {0, 0}, {1, 1}), gs::InputError);
}
