// Global sensitivity estimators against analytic indices: the Ishigami function and the Sobol
// g-function (closed-form first, total and second-order indices), Morris on a function with
// inert factors, Spearman's rho of a bivariate normal, PRCC of a monotone model.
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
