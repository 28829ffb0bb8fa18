// Global sensitivity estimators against analytic indices: the Ishigami function and the Sobol
// g-function (closed-form first, total and second-order indices), shifted and scaled Ishigami
// (the centred estimators), Morris on a function with inert factors, Spearman's rho of a
// bivariate normal, PRCC of a monotone model, nominal factors (eta^2, level indicators) and
// the trajectory-cluster bootstrap on Morris designs.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "analysis/gsa/estimators.hpp"
#include "engine/core/rng.hpp"
#include "study/design/design.hpp"

using namespace gs::analysis::gsa;
namespace sd = gs::study::design;

namespace {

using Fn = std::function<double(const std::vector<double>&)>;

/// Outputs of f on a Saltelli design over [lo, hi]^k (points from the design generator).
SaltelliOutputs run_saltelli(const Fn& f, int k, int n, double lo, double hi, bool second) {
    sd::Design d;
    d.method = sd::Method::saltelli;
    d.count = n;
    d.second_order = second;
    for (int j = 0; j < k; ++j)
        d.factors.push_back({std::string("x").append(std::to_string(j)), sd::Uniform{lo, hi}});
    SaltelliOutputs y;
    y.AB.assign(static_cast<std::size_t>(k), {});
    if (second) y.BA.assign(static_cast<std::size_t>(k), {});
    for (const sd::Point& p : sd::generate(d, 1)) {
        std::vector<double> x;
        for (int j = 0; j < k; ++j)
            x.push_back(sd::map_unit(d.factors[static_cast<std::size_t>(j)].dist,
                                     p.u[static_cast<std::size_t>(j)])
                            .number);
        const double v = f(x);
        if (p.block == "A")
            y.A.push_back(v);
        else if (p.block == "B")
            y.B.push_back(v);
        else if (p.block.rfind("AB", 0) == 0)
            y.AB[std::stoul(p.block.substr(2)) - 1].push_back(v);
        else
            y.BA[std::stoul(p.block.substr(2)) - 1].push_back(v);
    }
    return y;
}

/// The same blocks from i.i.d. uniform points (plain Monte Carlo), for the N^-1/2 rate.
SaltelliOutputs run_mc(const Fn& f, int k, int n, double lo, double hi, std::uint64_t seed) {
    gs::engine::Rng r(seed);
    SaltelliOutputs y;
    y.AB.assign(static_cast<std::size_t>(k), {});
    for (int q = 0; q < n; ++q) {
        std::vector<double> a(static_cast<std::size_t>(k)), b(static_cast<std::size_t>(k));
        for (auto& v : a)
            v = r.uniform(lo, hi);
        for (auto& v : b)
            v = r.uniform(lo, hi);
        y.A.push_back(f(a));
        y.B.push_back(f(b));
        for (int i = 0; i < k; ++i) {
            auto ab = a;
            ab[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)];
            y.AB[static_cast<std::size_t>(i)].push_back(f(ab));
        }
    }
    return y;
}

constexpr double kA = 7, kB = 0.1;
double ishigami(const std::vector<double>& x) {
    return std::sin(x[0]) + kA * std::sin(x[1]) * std::sin(x[1]) +
           kB * std::pow(x[2], 4) * std::sin(x[0]);
}
struct Analytic {
    std::vector<double> S1, ST;
};
Analytic ishigami_indices() {
    const double pi4 = std::pow(M_PI, 4), pi8 = pi4 * pi4;
    const double V1 = 0.5 * std::pow(1 + kB * pi4 / 5, 2), V2 = kA * kA / 8;
    const double V13 = kB * kB * pi8 * (1.0 / 18 - 1.0 / 50);
    const double V = V1 + V2 + V13;
    return {{V1 / V, V2 / V, 0.0}, {(V1 + V13) / V, V2 / V, V13 / V}};
}

const std::vector<double> kG = {0, 1, 4.5, 9, 99, 99, 99, 99};
double gfun(const std::vector<double>& x) {
    double f = 1;
    for (std::size_t i = 0; i < kG.size(); ++i)
        f *= (std::abs(4 * x[i] - 2) + kG[i]) / (1 + kG[i]);
    return f;
}

double total_error(const SaltelliIndices& s, const Analytic& a) {
    double e = 0;
    for (std::size_t i = 0; i < a.S1.size(); ++i)
        e += std::abs(s.S1[i].estimate - a.S1[i]) + std::abs(s.ST[i].estimate - a.ST[i]);
    return e;
}

} // namespace

TEST_CASE("gsa: Ishigami indices from a Saltelli design lie within their intervals", "[gsa]") {
    const Analytic a = ishigami_indices();
    // The published values (a = 7, b = 0.1) as a check of the closed forms above.
    CHECK(a.S1[0] == Approx(0.3139).margin(5e-5));
    CHECK(a.S1[1] == Approx(0.4424).margin(5e-5));
    CHECK(a.ST[0] == Approx(0.5576).margin(5e-5));
    CHECK(a.ST[2] == Approx(0.2437).margin(5e-5));
    Options o;
    o.confidence = 0.99;
    o.bootstrap = 500;
    const SaltelliIndices s = saltelli(run_saltelli(ishigami, 3, 2048, -M_PI, M_PI, false), o);
    for (std::size_t i = 0; i < 3; ++i) {
        INFO("factor " << i + 1 << ": S1 " << s.S1[i].estimate << " [" << s.S1[i].lo << ", "
                       << s.S1[i].hi << "], ST " << s.ST[i].estimate << " [" << s.ST[i].lo << ", "
                       << s.ST[i].hi << "]");
        CHECK(s.S1[i].lo <= a.S1[i]);
        CHECK(a.S1[i] <= s.S1[i].hi);
        CHECK(s.ST[i].lo <= a.ST[i]);
        CHECK(a.ST[i] <= s.ST[i].hi);
        // Informative intervals: they tell the influential factors from the inert one.
        CHECK((s.S1[i].lo > 0) == (a.S1[i] > 0));
        CHECK(s.ST[i].lo > 0);
    }
}

TEST_CASE("gsa: Sobol g-function first, total and second-order indices", "[gsa]") {
    // V_i = 1 / (3 (1 + a_i)^2), V = prod(1 + V_i) - 1, S_i = V_i / V,
    // S_Ti = V_i prod_{j != i} (1 + V_j) / V, S_ij = V_i V_j / V.
    std::vector<double> Vi;
    double prod = 1;
    for (const double a : kG) {
        Vi.push_back(1.0 / (3 * (1 + a) * (1 + a)));
        prod *= 1 + Vi.back();
    }
    const double V = prod - 1;
    Options o;
    o.confidence = 0.99;
    o.bootstrap = 300;
    const SaltelliIndices s = saltelli(run_saltelli(gfun, 8, 4096, 0, 1, true), o);
    for (std::size_t i = 0; i < kG.size(); ++i) {
        const double S1 = Vi[i] / V, ST = Vi[i] * prod / (1 + Vi[i]) / V;
        INFO("factor " << i + 1 << ": S1 " << s.S1[i].estimate << " vs " << S1 << ", ST "
                       << s.ST[i].estimate << " vs " << ST);
        CHECK(s.S1[i].lo <= S1);
        CHECK(S1 <= s.S1[i].hi);
        CHECK(s.ST[i].lo <= ST);
        CHECK(ST <= s.ST[i].hi);
    }
    const double S12 = Vi[0] * Vi[1] / V;
    INFO("S12 " << s.S2[0][1].estimate << " [" << s.S2[0][1].lo << ", " << s.S2[0][1].hi << "] vs "
                << S12);
    CHECK(s.S2[0][1].lo <= S12);
    CHECK(S12 <= s.S2[0][1].hi);
    const double S58 = Vi[4] * Vi[7] / V; // ~1e-8: inert pair
    CHECK(s.S2[4][7].lo <= S58);
    CHECK(S58 <= s.S2[4][7].hi);
}

TEST_CASE("gsa: index errors fall as N^-1/2 with random points, faster with Sobol points",
          "[gsa]") {
    const Analytic a = ishigami_indices();
    Options o;
    o.bootstrap = 0;
    // Plain Monte Carlo: the RMS over 8 seeds of the summed error. From N = 256 to 16384 the
    // error falls by sqrt(64) = 8; the RMS of 8 seeds of a sum of 6 errors has a relative
    // scatter of about 1/sqrt(2 * 8) = 25 %, so the ratio lies in [8/1.6, 8*1.6] but for rare
    // seeds sets (the seeds are fixed).
    auto rms = [&](int n) {
        double s2 = 0;
        for (std::uint64_t seed = 1; seed <= 8; ++seed) {
            const double e = total_error(saltelli(run_mc(ishigami, 3, n, -M_PI, M_PI, seed), o), a);
            s2 += e * e;
        }
        return std::sqrt(s2 / 8);
    };
    const double mc_ratio = rms(256) / rms(16384);
    INFO("Monte Carlo error ratio N = 256 / 16384: " << mc_ratio);
    CHECK(mc_ratio > 8 / 1.6);
    CHECK(mc_ratio < 8 * 1.6);
    // Sobol points: at least the Monte Carlo rate at every step of 4x in N, and better overall.
    std::vector<double> err;
    for (const int n : {256, 1024, 4096, 16384})
        err.push_back(
            total_error(saltelli(run_saltelli(ishigami, 3, n, -M_PI, M_PI, false), o), a));
    INFO("Sobol errors " << err[0] << " " << err[1] << " " << err[2] << " " << err[3]);
    CHECK(err[0] / err[3] > 8);
    CHECK(err[3] < rms(16384));
}

TEST_CASE("gsa: Morris finds the inert factors and the ranking", "[gsa]") {
    // f = 10 x1 + 5 x2^2 + 0 x3 + 0 x4 + x1 x5 on [0, 1]^5: EE_1 = 10 + x5 (varies with x5),
    // EE_2 = 5 (2 x2 + Delta) in [10/3, 20/3] for levels {0, 1/3} below, EE_3 = EE_4 = 0,
    // EE_5 = x1 in [0, 1].
    sd::Design d;
    d.method = sd::Method::morris;
    d.count = 30;
    d.levels = 4;
    for (int j = 0; j < 5; ++j)
        d.factors.push_back({std::string("x").append(std::to_string(j)), sd::Uniform{0, 1}});
    const double delta = sd::morris_delta(4);
    const auto pts = sd::generate(d, 3);
    std::vector<MorrisTrajectory> t(30);
    for (std::size_t q = 0; q < pts.size(); ++q) {
        const auto& u = pts[q].u;
        MorrisTrajectory& tr = t[static_cast<std::size_t>(pts[q].group)];
        tr.y.push_back(10 * u[0] + 5 * u[1] * u[1] + u[0] * u[4]);
        if (pts[q].step > 0) {
            const auto& prev = pts[q - 1].u;
            for (int j = 0; j < 5; ++j)
                if (u[j] != prev[j]) {
                    tr.factor.push_back(j);
                    tr.sign.push_back(u[j] > prev[j] ? 1.0 : -1.0);
                }
        }
    }
    const MorrisIndices m = morris(t, 5, delta, Options{});
    CHECK(m.mu_star[2].estimate == 0.0);
    CHECK(m.mu_star[3].estimate == 0.0);
    CHECK(m.sigma[2].estimate == 0.0);
    CHECK(m.mu_star[0].estimate > m.mu_star[1].estimate);
    CHECK(m.mu_star[1].estimate > m.mu_star[4].estimate);
    CHECK(m.mu_star[4].estimate > 0.0);
    CHECK(m.mu_star[0].estimate >= 10.0);
    CHECK(m.mu_star[0].estimate <= 11.0);
    CHECK(m.mu_star[1].estimate >= 10.0 / 3 - 1e-12);
    CHECK(m.mu_star[1].estimate <= 20.0 / 3 + 1e-12);
    CHECK(m.mu[0].lo <= m.mu[0].estimate);
    CHECK(m.mu[0].estimate <= m.mu[0].hi);
}

TEST_CASE("gsa: Spearman's rho of a bivariate normal and PRCC of a monotone model", "[gsa]") {
    // For a bivariate normal with correlation r, Spearman's rho = (6 / pi) asin(r / 2).
    gs::engine::Rng rng(17);
    auto normal = [&] {
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    };
    const int n = 4000;
    const double r = 0.6;
    std::vector<double> x1, x2, y;
    for (int q = 0; q < n; ++q) {
        const double a = normal(), b = normal();
        x1.push_back(a);
        x2.push_back(b);
        y.push_back(r * a + std::sqrt(1 - r * r) * normal());
    }
    const auto s = spearman({x1, x2}, y, 0.999);
    const double rho = 6 / M_PI * std::asin(r / 2);
    INFO("rho " << s[0].estimate << " [" << s[0].lo << ", " << s[0].hi << "] vs " << rho);
    CHECK(s[0].lo <= rho);
    CHECK(rho <= s[0].hi);
    CHECK(s[1].lo <= 0.0);
    CHECK(0.0 <= s[1].hi);
    // y = exp(x1) + 0 x2 + x3: PRCC(x1) and PRCC(x3) near 1 (monotone), PRCC(x2) ~ 0.
    std::vector<double> x3, z;
    for (int q = 0; q < n; ++q) {
        x3.push_back(rng.uniform());
        z.push_back(std::exp(x1[q]) + 0.001 * x3.back());
    }
    const auto p = prcc({x1, x2, x3}, z, 0.999);
    CHECK(p[0].estimate > 0.999);
    CHECK(p[1].lo <= 0.0);
    CHECK(0.0 <= p[1].hi);
    CHECK(p[2].estimate > 0.0);
    // Ranks: ties share their average rank.
    CHECK(ranks({3, 1, 3, 2}) == std::vector<double>{3.5, 1, 3.5, 2});
}

TEST_CASE("gsa: Sobol indices of Ishigami + 1000 and x 1e6 equal those of Ishigami", "[gsa]") {
    // Analytic indices of f = sin x1 + a sin^2 x2 + b x3^4 sin x1 on U(-pi, pi)^3, a = 7,
    // b = 0.1: with E sin^2 = 1/2, E sin^4 = 3/8, E x^4 = pi^4/5, E x^8 = pi^8/9,
    //   V1 = Var((1 + b E x3^4) sin x1) = (1 + b pi^4/5)^2 / 2,
    //   V2 = a^2 Var(sin^2 x2) = a^2 (3/8 - 1/4) = a^2/8,   V3 = 0,
    //   V13 = Var(b sin x1 (x3^4 - pi^4/5)) = b^2/2 (pi^8/9 - pi^8/25) = b^2 pi^8 (1/18 - 1/50),
    //   V12 = V23 = 0, V = V1 + V2 + V13; S_i = V_i / V, S_ij = V_ij / V.
    const double pi4 = std::pow(M_PI, 4), pi8 = pi4 * pi4;
    const double V1 = 0.5 * std::pow(1 + kB * pi4 / 5, 2), V2 = kA * kA / 8;
    const double V13 = kB * kB * pi8 * (1.0 / 18 - 1.0 / 50), V = V1 + V2 + V13;
    const double S1[3] = {V1 / V, V2 / V, 0.0};
    const double S2[3][3] = {{0, 0, V13 / V}, {0, 0, 0}, {0, 0, 0}};
    Options o;
    o.confidence = 0.99;
    o.bootstrap = 400;
    const SaltelliOutputs y = run_saltelli(ishigami, 3, 2048, -M_PI, M_PI, true);
    auto transformed = [&](double a, double c) {
        SaltelliOutputs t = y;
        auto tr = [&](std::vector<double>& v) {
            for (double& x : v)
                x = a * x + c;
        };
        tr(t.A);
        tr(t.B);
        for (auto& b : t.AB)
            tr(b);
        for (auto& b : t.BA)
            tr(b);
        return t;
    };
    const SaltelliIndices base = saltelli(y, o);
    for (const auto& [a, c] : {std::pair{1.0, 0.0}, std::pair{1.0, 1000.0}, std::pair{1e6, 0.0}}) {
        const SaltelliIndices s = saltelli(transformed(a, c), o);
        // The centred sums are invariant up to rounding: for + 1000 the outputs carry absolute
        // errors of ~1e-13 (ulp of 1000) against a spread of ~3.7, ~1e-13 relative in each
        // index; 1e-9 leaves a wide margin and is far below any estimator difference (the
        // uncentred S1 of x2 moved by ~0.2 at + 1000).
        for (std::size_t i = 0; i < 3; ++i) {
            INFO("a " << a << ", c " << c << ", factor " << i + 1 << ": S1 " << s.S1[i].estimate
                      << " [" << s.S1[i].lo << ", " << s.S1[i].hi << "] vs " << S1[i]);
            CHECK(s.S1[i].lo <= S1[i]);
            CHECK(S1[i] <= s.S1[i].hi);
            CHECK(s.S1[i].estimate == Approx(base.S1[i].estimate).margin(1e-9));
            CHECK(s.ST[i].estimate == Approx(base.ST[i].estimate).margin(1e-9));
            // Intervals no wider than for Y itself (the same resamples).
            CHECK(s.S1[i].hi - s.S1[i].lo <= base.S1[i].hi - base.S1[i].lo + 1e-9);
            for (std::size_t j = i + 1; j < 3; ++j) {
                INFO("S2 " << i + 1 << j + 1 << " " << s.S2[i][j].estimate << " [" << s.S2[i][j].lo
                           << ", " << s.S2[i][j].hi << "] vs " << S2[i][j]);
                CHECK(s.S2[i][j].lo <= S2[i][j]);
                CHECK(S2[i][j] <= s.S2[i][j].hi);
                CHECK(s.S2[i][j].estimate == Approx(base.S2[i][j].estimate).margin(1e-9));
                CHECK(s.S2[i][j].hi - s.S2[i][j].lo <= base.S2[i][j].hi - base.S2[i][j].lo + 1e-9);
            }
        }
    }
    // Informative: S13 is told from zero, S12 and S23 are not.
    CHECK(base.S2[0][2].lo > 0.0);
    // Without bootstrap resamples there are no bounds (NaN), only estimates.
    Options none = o;
    none.bootstrap = 0;
    const SaltelliIndices e = saltelli(y, none);
    CHECK(e.S1[0].estimate == Approx(base.S1[0].estimate).margin(1e-15));
    CHECK(std::isnan(e.S1[0].lo));
}

TEST_CASE("gsa: a nominal factor enters rank indices by its levels, never by a code", "[gsa]") {
    // eta^2_H by hand: y = 1..6, levels a a b b c c: ranks 1..6, level means 1.5, 3.5, 5.5
    // around 3.5: SS_between = 2 (4 + 0 + 4) = 16, SS_total = sum (r - 3.5)^2 = 17.5, so
    // H = (n - 1) 16 / 17.5 = 32/7 and eta^2_H = (H - L + 1) / (n - L) = (32/7 - 2) / 3 = 6/7.
    RankData h;
    h.x = {{0, 0, 1, 1, 2, 2}};
    h.nominal = {true};
    h.y = {1, 2, 3, 4, 5, 6};
    Options o;
    o.bootstrap = 200;
    const RankIndices hi = rank_indices(h, o);
    CHECK(hi.eta2[0].estimate == Approx(6.0 / 7.0).margin(1e-14));
    CHECK(std::isnan(hi.spearman[0].estimate));
    CHECK(std::isnan(hi.prcc[0].estimate));

    // y = x1 + 3 [law = b] + noise, law in {a, b, c}: non-monotone in any order of the codes.
    gs::engine::Rng rng(5);
    const int n = 300;
    RankData d;
    d.x.assign(3, {});
    d.nominal = {false, true, false};
    for (int q = 0; q < n; ++q) {
        const double x1 = rng.uniform(), x3 = rng.uniform();
        const int law = q % 3;
        d.x[0].push_back(x1);
        d.x[1].push_back(law);
        d.x[2].push_back(x3);
        d.y.push_back(x1 + (law == 1 ? 3.0 : 0.0) + 0.1 * rng.uniform());
    }
    const RankIndices r = rank_indices(d, o);
    // The level indicators remove the law's effect: the PRCC of x1 is near 1 (the residual is
    // the 0.1 noise against x1's unit range). Coding the law 0, 1, 2 as a number would leave
    // the b-bump in the residual, PRCC(x1) ~ 0.3 (checked below with the old prcc()).
    INFO("prcc x1 " << r.prcc[0].estimate << ", eta2 law " << r.eta2[1].estimate);
    CHECK(r.prcc[0].estimate > 0.95);
    CHECK(r.eta2[1].lo > 0.5);
    CHECK(std::isnan(r.spearman[1].estimate));
    CHECK(std::isnan(r.eta2[0].estimate));
    CHECK(r.prcc[2].lo <= 0.0);
    CHECK(0.0 <= r.prcc[2].hi);
    const auto coded = prcc(d.x, d.y, 0.95);
    CHECK(coded[0].estimate < 0.8);
    // Any other codes of the levels (here b, c, a -> 7, -1, 2) give the same numbers.
    RankData p = d;
    for (double& v : p.x[1])
        v = v == 0 ? 2.0 : v == 1 ? 7.0 : -1.0;
    const RankIndices s = rank_indices(p, o);
    for (std::size_t j = 0; j < 3; ++j) {
        CHECK((std::isnan(s.prcc[j].estimate) ||
               s.prcc[j].estimate == Approx(r.prcc[j].estimate).margin(1e-12)));
        CHECK((std::isnan(s.spearman[j].estimate) ||
               s.spearman[j].estimate == Approx(r.spearman[j].estimate).margin(1e-12)));
    }
    CHECK(s.eta2[1].estimate == Approx(r.eta2[1].estimate).margin(1e-12));
    CHECK(s.eta2[1].lo == Approx(r.eta2[1].lo).margin(1e-12));
}

TEST_CASE("gsa: eta2 of a nominal factor without effect is 0 within its interval", "[gsa]") {
    // y independent of a 3-level factor, n = 36: Kruskal-Wallis H has the null mean L - 1 = 2
    // and variance ~2 (L - 1) = 4, so eta^2_H = (H - 2) / 33 has mean 0 and SD ~2/33 = 0.061;
    // the mean over 300 data sets has an SE of 0.0035 (bound: 4 SE). The raw share
    // SS_between / SS_total = H / 35 would have the mean 2/35 = 0.057 and a percentile interval
    // that never holds 0. Measured coverage of 0 by the 95 % intervals: 0.98 (the bootstrap of
    // a statistic bounded below at -(L - 1)/(n - L) is conservative); bound 0.93 (5 binomial
    // SDs of 0.008 below).
    gs::engine::Rng rng(3);
    const int reps = 300, n = 36;
    int covered = 0;
    double mean = 0;
    for (int m = 0; m < reps; ++m) {
        RankData d;
        d.x.assign(1, {});
        d.nominal = {true};
        for (int q = 0; q < n; ++q) {
            d.x[0].push_back(q % 3);
            d.y.push_back(rng.uniform());
        }
        Options o;
        o.bootstrap = 200;
        o.seed = static_cast<std::uint64_t>(m + 1);
        const RankIndices r = rank_indices(d, o);
        covered += r.eta2[0].lo <= 0 && 0 <= r.eta2[0].hi;
        mean += r.eta2[0].estimate / reps;
    }
    INFO("mean " << mean << ", coverage " << covered / double(reps));
    CHECK(std::abs(mean) < 4 * 0.0035);
    CHECK(covered / double(reps) >= 0.93);
}

TEST_CASE("gsa: correlation intervals on Morris designs resample whole trajectories", "[gsa]") {
    // A response that is a trajectory's own level plus small noise, y = c_t + 0.1 e, c_t and e
    // standard normal: independent of every factor, so the true rank correlations are 0. The
    // k + 1 = 7 points of a trajectory share c_t and all factors but one, so the 140 points are
    // far fewer independent units: with y constant in a trajectory, Var(rho) grows by the design
    // effect 1 + (m - 1) ICC_x (m = 7 points, ICC_x the factor's intra-trajectory correlation,
    // ~0.2 for Morris steps of 2/3). Intervals that treat the points as independent (Fisher's z,
    // a point bootstrap) then cover 0 less often than their 95 %; resampling trajectories keeps
    // the level. Measured over 100 designs x 6 factors (600 intervals, fixed seeds): trajectories
    // 0.948, points 0.787, Fisher 0.828, width ratio 1.57. The coverage of 600 intervals has a
    // binomial SD of 0.009 at 0.95 (~0.015 allowing for the 6 factors of a design being
    // correlated): the bounds below sit >= 3 such SDs from the measured values, on the side the
    // method would fail towards.
    sd::Design des;
    des.method = sd::Method::morris;
    des.count = 20;
    des.levels = 4;
    for (int j = 0; j < 6; ++j)
        des.factors.push_back({std::string("x").append(std::to_string(j)), sd::Uniform{0, 1}});
    Options o;
    o.bootstrap = 100;
    int covered_cluster = 0, covered_point = 0, covered_fisher = 0;
    double width_cluster = 0, width_point = 0;
    const int designs = 100;
    gs::engine::Rng rng(11);
    auto normal = [&] {
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    };
    for (int m = 0; m < designs; ++m) {
        const auto pts = sd::generate(des, static_cast<std::uint64_t>(m + 1));
        std::vector<double> level(20);
        for (double& c : level)
            c = normal();
        RankData d;
        d.x.assign(6, {});
        for (const auto& p : pts) {
            for (std::size_t j = 0; j < 6; ++j)
                d.x[j].push_back(p.u[j]);
            d.y.push_back(level[static_cast<std::size_t>(p.group)] + 0.1 * normal());
            d.cluster.push_back(p.group);
        }
        o.seed = static_cast<std::uint64_t>(m + 1);
        const RankIndices c = rank_indices(d, o);
        RankData pd = d;
        for (std::size_t q = 0; q < pd.cluster.size(); ++q)
            pd.cluster[q] = static_cast<int>(q);
        const RankIndices p = rank_indices(pd, o);
        RankData fd = d;
        fd.cluster.clear();
        const RankIndices f = rank_indices(fd, o);
        for (std::size_t j = 0; j < 6; ++j) {
            covered_cluster += c.spearman[j].lo <= 0 && 0 <= c.spearman[j].hi;
            covered_point += p.spearman[j].lo <= 0 && 0 <= p.spearman[j].hi;
            covered_fisher += f.spearman[j].lo <= 0 && 0 <= f.spearman[j].hi;
            width_cluster += c.spearman[j].hi - c.spearman[j].lo;
            width_point += p.spearman[j].hi - p.spearman[j].lo;
        }
    }
    const double total = 6.0 * designs;
    const double cc = covered_cluster / total, cp = covered_point / total,
                 cf = covered_fisher / total;
    INFO("coverage: trajectories " << cc << ", points " << cp << ", Fisher " << cf
                                   << "; width ratio " << width_cluster / width_point);
    CHECK(cc >= 0.90);
    CHECK(cp <= 0.87);
    CHECK(cf <= 0.90);
    CHECK(width_cluster / width_point > 1.3);
    // The estimate itself does not depend on the intervals.
    RankData d;
    d.x = {{1, 2, 3, 4, 5, 6}};
    d.y = {2, 1, 4, 3, 6, 5};
    d.cluster = {0, 0, 1, 1, 2, 2};
    CHECK(rank_indices(d, o).spearman[0].estimate ==
          Approx(spearman(d.x, d.y, 0.95)[0].estimate).margin(1e-15));
}
