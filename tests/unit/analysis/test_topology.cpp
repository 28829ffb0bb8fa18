// Roll cells and regimes from the topology of the folded stream function (topology.hpp): analytic
// stream functions of each regime at aspect ratios h/L = 0.3 to 1.2 and one to three cells per
// half, with noise at the level of real runs; the false-positive rate on noise-only fields
// against the design rate; a known-answer crossing of the dominance order parameter.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/flow/topology.hpp"
#include "analysis/transitions/crossing.hpp"
#include "engine/core/rng.hpp"
#include "synthetic.hpp"

using namespace gs::analysis;
using gs::analysis::test::gauss;

namespace {

/// A box of width L with the bed up to h, sampled at cell centres of edge `spacing` on the folded
/// left half (x in [0, L/2]).
struct Box {
    double L = 100, h = 60, spacing = 2;
    int nx() const { return static_cast<int>(std::lround(0.5 * L / spacing)); }
    int ny() const { return static_cast<int>(std::ceil(h / spacing)) + 3; } // rows above the bed
};

/// One roll cell of the analytic stream function: psi = a sin(pi (u - u1) / (u2 - u1))
/// sin(pi (v - v1) / (v2 - v1)) on the rectangle [u1, u2] x [v1, v2] and 0 outside, in units of
/// the half width W = L/2 (u = x / W) and of h (v = y / h); a > 0 counter-clockwise. Cells tile
/// the bed without overlapping, so each one's extremum, region, area and boundaries are known:
/// psi closes linearly on the rectangle's edges (zero on the side wall, the mirror plane, the
/// bottom and the surface where a cell meets them, as a closed stream function is).
struct Bump {
    double a, u1, u2, v1, v2;
};

double psi_of(const Box& b, const std::vector<Bump>& bumps, double x, double y) {
    const double u = x / (0.5 * b.L), v = y / b.h;
    for (const Bump& k : bumps)
        if (u > k.u1 && u < k.u2 && v > k.v1 && v < k.v2)
            return k.a * std::sin(std::numbers::pi * (u - k.u1) / (k.u2 - k.u1)) *
                   std::sin(std::numbers::pi * (v - k.v1) / (k.v2 - k.v1));
    return 0.0;
}

/// Noise structured as in the measured stream function: independent flux noise per cell,
/// integrated from the bottom (psi = acc + j dy / 2, as stream_function), in the left column and
/// its mirror, folded (psi_f = (psi_l - psi_r) / 2). Returns the noise and its exact standard
/// error, scaled so that the standard error averaged over the bed is `level`.
struct Noise {
    std::vector<double> value, se;
};

Noise folded_noise(const Box& b, double level, gs::engine::Rng& rng) {
    const int nx = b.nx(), ny = b.ny();
    Noise n;
    n.value.assign(static_cast<std::size_t>(nx * ny), 0.0);
    n.se.assign(n.value.size(), 0.0);
    double se_sum = 0;
    int in_bed = 0;
    for (int ix = 0; ix < nx; ++ix) {
        double al = 0, ar = 0;
        for (int iy = 0; iy < ny; ++iy) {
            const double jl = gauss(rng), jr = gauss(rng);
            const std::size_t c = static_cast<std::size_t>(iy * nx + ix);
            n.value[c] = 0.5 * ((al + 0.5 * jl) - (ar + 0.5 * jr));
            n.se[c] = 0.5 * std::sqrt(2.0 * (iy + 0.25));
            al += jl;
            ar += jr;
            if ((iy + 0.5) * b.spacing < b.h) {
                se_sum += n.se[c];
                ++in_bed;
            }
        }
    }
    const double k = level / (se_sum / in_bed);
    for (std::size_t c = 0; c < n.value.size(); ++c) {
        n.value[c] *= k;
        n.se[c] *= k;
    }
    return n;
}

TopologyInput lattice(const Box& b) {
    TopologyInput in;
    in.nx = b.nx();
    in.ny = b.ny();
    in.spacing = b.spacing;
    in.x0 = in.y0 = 0.5 * b.spacing;
    in.surface.assign(static_cast<std::size_t>(in.nx), b.h);
    in.bottom = 0;
    in.wall = 0;
    return in;
}

/// The analytic field of unit peak scale plus noise whose bed-averaged standard error is `level`
/// times the largest |psi|.
TopologyInput noisy(const Box& b, const std::vector<Bump>& bumps, double level,
                    std::uint64_t seed) {
    TopologyInput in = lattice(b);
    double mx = 0;
    in.psi.resize(static_cast<std::size_t>(in.nx * in.ny));
    for (int iy = 0; iy < in.ny; ++iy)
        for (int ix = 0; ix < in.nx; ++ix) {
            const double y = in.y(iy);
            const double v = y < b.h ? psi_of(b, bumps, in.x(ix), y) : 0.0;
            in.psi[in.at(ix, iy)] = v;
            mx = std::max(mx, std::abs(v));
        }
    gs::engine::Rng rng(seed);
    const Noise n = folded_noise(b, level * mx, rng);
    for (std::size_t c = 0; c < in.psi.size(); ++c)
        in.psi[c] += n.value[c];
    in.se = n.se;
    return in;
}

// Noise level of real runs: the bed-averaged standard error of the folded stream function over
// its largest |psi|, measured on the 218 complete runs of results/screen (60 averaged cycles,
// 6 blocks, psi of stream.hpp): median 0.024, 90th percentile 0.039, largest 0.050. The tests use
// the largest.
constexpr double kRealNoise = 0.05;

struct Case {
    std::string name;
    std::vector<Bump> bumps;
    std::string regime;
    int bulk = 0, surface = 0; // significant cells of either kind
};

std::vector<Case> cases() {
    return {
        {"one bulk roll", {{1, 0, 1, 0, 1}}, "bulk rolls only", 1, 0},
        {"two co-rotating bulk rolls",
         {{1, 0, 0.5, 0, 1}, {0.8, 0.5, 1, 0, 1}},
         "bulk rolls only",
         2,
         0},
        {"three co-rotating bulk rolls",
         {{1, 0, 0.34, 0, 1}, {0.8, 0.34, 0.67, 0, 1}, {0.9, 0.67, 1, 0, 1}},
         "bulk rolls only",
         3,
         0},
        {"surface roll over a bulk roll",
         {{1, 0, 1, 0, 0.6}, {-0.7, 0, 1, 0.6, 1}},
         "coexisting",
         1,
         1},
        {"surface roll beside a bulk roll",
         {{1, 0, 0.5, 0, 1}, {-1, 0.5, 1, 0, 1}},
         "coexisting",
         1,
         1},
        {"surface roll over two bulk rolls",
         {{1, 0, 0.5, 0, 0.65}, {1, 0.5, 1, 0, 0.65}, {-0.8, 0, 1, 0.65, 1}},
         "coexisting",
         2,
         1},
        {"one surface roll filling the bed", {{-1, 0, 1, 0, 1}}, "surface rolls only", 0, 1},
        {"surface roll over a resting bulk", {{-1, 0, 1, 0.6, 1}}, "surface rolls only", 0, 1},
        {"two surface rolls side by side",
         {{-1, 0, 0.5, 0.3, 1}, {-0.7, 0.5, 1, 0.3, 1}},
         "surface rolls only",
         0,
         2},
    };
}

int count(const Topology& t, const std::string& kind) {
    int n = 0;
    for (const RollCell& c : t.cells)
        n += c.kind == kind;
    return n;
}

} // namespace

TEST_CASE("topology: the critical values are Bonferroni quantiles of the normal and t") {
    // One point at alpha = 0.05 two-sided: 1.96; t with 5 dof: 2.571 (tables).
    CHECK(critical_z(1, 0.05, 0) == Approx(1.959964).epsilon(1e-6));
    CHECK(critical_z(1, 0.05, 5) == Approx(2.570582).epsilon(1e-6));
    // 500 points: the per-point tail alpha / 1000.
    CHECK(critical_z(500, 0.05, 0) == Approx(3.890592).epsilon(1e-5));
}

TEST_CASE("topology: each regime at aspect ratios 0.3 to 1.2 with real-run noise") {
    const double aspect[] = {0.3, 0.6, 0.9, 1.2};
    // Boxes of different widths and cell counts: L = 100 on 2 cm cells (25 columns per half) and
    // L = 60 on 1.5 cm cells (20 columns).
    const Box widths[] = {{100, 0, 2}, {60, 0, 1.5}};
    std::uint64_t seed = 11;
    for (const Box& w : widths)
        for (double ar : aspect)
            for (const Case& k : cases()) {
                Box b = w;
                b.h = ar * b.L;
                const TopologyInput in = noisy(b, k.bumps, kRealNoise, seed++);
                const Topology t = classify_topology(in, TopologySpec{});
                INFO(k.name << ", L = " << b.L << ", h/L = " << ar << ": " << t.regime << " "
                            << t.reason << ", cells " << t.cells.size());
                CHECK(t.regime == k.regime);
                CHECK(count(t, "bulk") == k.bulk);
                CHECK(count(t, "surface") == k.surface);
                CHECK(count(t, "buried") == 0);
                for (const RollCell& c : t.cells) {
                    CHECK(c.wall_flow == -c.sense);
                    CHECK(c.sense == (c.kind == "bulk" ? 1 : -1));
                    CHECK(c.area > 0);
                    CHECK(c.x_min <= c.cx);
                    CHECK(c.cx <= c.x_max);
                    CHECK(c.circulation == Approx(std::abs(c.extremum)));
                }
                // Touches and extents: each significant cell is one of the rectangles (its
                // extremum at the centre); it touches the boundaries its rectangle meets and no
                // other (a boundary it does not meet is at least 0.3 h or 0.33 W away, beyond
                // the touch band of 2 spacings plus 0.1 of the distance), and its region
                // lies inside the rectangle, where sin sin > region_level = 0.2: the rectangle
                // shrunk on each side by at least (1/pi) asin(0.2) = 0.064 of its size, area 0.68
                // of the rectangle's in the continuum (the lattice, the 2 se floor and the noise
                // blur it: bounds 0.5 and one spacing of slack on each side).
                for (const RollCell& c : t.cells) {
                    const double u = c.x / (0.5 * b.L), v = c.y / b.h;
                    const Bump* r = nullptr;
                    for (const Bump& k : k.bumps)
                        if (u > k.u1 && u < k.u2 && v > k.v1 && v < k.v2) r = &k;
                    REQUIRE(r != nullptr);
                    CHECK((r->a > 0) == (c.sense > 0));
                    CHECK(c.touches_wall == (r->u1 == 0));
                    CHECK(c.touches_centre == (r->u2 == 1));
                    CHECK(c.touches_bottom == (r->v1 == 0));
                    CHECK(c.touches_surface == (r->v2 == 1));
                    const double du = r->u2 - r->u1, dv = r->v2 - r->v1;
                    CHECK(c.x_min >= 0.5 * b.L * r->u1 - b.spacing);
                    CHECK(c.x_max <= 0.5 * b.L * r->u2 + b.spacing);
                    CHECK(c.y_min >= b.h * r->v1 - b.spacing);
                    CHECK(c.y_max <= b.h * r->v2 + b.spacing);
                    const double rect = 0.5 * b.L * du * b.h * dv;
                    CHECK(c.area > 0.5 * rect);
                    CHECK(c.area < 1.05 * rect + 2 * b.spacing * (0.5 * b.L * du + b.h * dv));
                    if (c.kind == "surface")
                        CHECK(std::abs(c.depth - b.h * dv) < 0.1 * b.h * dv + 2 * b.spacing);
                }
                // Order parameters: the dominance is negative without a surface cell, positive
                // without a bulk cell.
                if (k.surface == 0) CHECK(t.dominance < 0);
                if (k.bulk == 0) CHECK(t.dominance > 0);
            }
}

TEST_CASE("topology: a clockwise cell that does not reach the surface is buried, not decided") {
    Box b{100, 60, 2};
    const TopologyInput in = noisy(b, {{-1, 0, 1, 0, 0.5}}, kRealNoise, 3);
    const Topology t = classify_topology(in, TopologySpec{});
    REQUIRE(t.cells.size() == 1);
    CHECK(t.cells[0].kind == "buried");
    CHECK(t.regime == "undetermined");
}

TEST_CASE("topology: a weak cell between the detection and the decision levels is undetermined") {
    Box b{100, 60, 2};
    TopologyInput in = lattice(b);
    in.psi.assign(static_cast<std::size_t>(in.nx * in.ny), 0.0);
    in.se.assign(in.psi.size(), 1.0);
    const int m = in.nx * static_cast<int>(std::ceil(b.h / b.spacing)); // points in the bed
    const double lo = critical_z(m, 0.05, 0), hi = critical_z(m, 0.01, 0);
    const std::size_t c = in.at(10, 15);
    for (const double z : {0.5 * (lo + hi), hi + 0.1, lo - 0.1}) {
        in.psi[c] = z;
        const Topology t = classify_topology(in, TopologySpec{});
        CHECK(t.tests == m);
        if (z > hi)
            CHECK(t.regime == "bulk rolls only");
        else if (z > lo)
            CHECK(t.regime == "undetermined");
        else
            CHECK(t.regime == "none");
    }
    in.se.assign(in.psi.size(), std::nan(""));
    CHECK(classify_topology(in, TopologySpec{}).regime == "undetermined");
}

TEST_CASE("topology: noise-only fields come out none at the design false-positive rate") {
    // Design: P(regime != none) <= alpha = 0.05 and P(a cell called present) <= alpha_present =
    // 0.01 (Bonferroni over the m searched points). With N fields the measured rate's binomial
    // standard deviation is sqrt(alpha (1 - alpha) / N); bounds at 3 of them above the design.
    const TopologySpec spec;
    auto bound = [](double a, int n) { return a + 3.0 * std::sqrt(a * (1 - a) / n); };
    gs::engine::Rng rng(2024);
    const Box boxes[] = {{100, 30, 2}, {100, 120, 2}, {60, 54, 1.5}};

    SECTION("independent noise at every point: Bonferroni is nearly exact") {
        // For m independent two-sided tests at alpha / m each, P(any) = 1 - (1 - alpha/m)^m
        // = 0.0488 for m >= 300: the measured rate must be near it, not only below it (a
        // threshold too strict would also pass a one-sided bound).
        const int n = 1500;
        int not_none = 0, present = 0;
        for (int k = 0; k < n; ++k) {
            const Box& b = boxes[k % 3];
            TopologyInput in = lattice(b);
            in.psi.resize(static_cast<std::size_t>(in.nx * in.ny));
            in.se.assign(in.psi.size(), 1.0);
            for (double& v : in.psi)
                v = gauss(rng);
            const Topology t = classify_topology(in, spec);
            not_none += t.regime != "none";
            present += !t.cells.empty();
        }
        const double rate = static_cast<double>(not_none) / n;
        const double expect = 1 - std::pow(1 - spec.alpha / 400, 400);
        INFO("independent noise: not none " << rate << ", present "
                                            << static_cast<double>(present) / n);
        CHECK(rate < bound(expect, n));
        CHECK(rate > expect - 3.0 * std::sqrt(expect * (1 - expect) / n));
        CHECK(static_cast<double>(present) / n < bound(spec.alpha_present, n));
    }
    SECTION("noise integrated along y as in psi, standard errors known or from 6 blocks") {
        const int n = 600;
        int not_none = 0, present = 0, not_none_blocks = 0, present_blocks = 0;
        for (int k = 0; k < n; ++k) {
            const Box& b = boxes[k % 3];
            TopologyInput in = lattice(b);
            const Noise z = folded_noise(b, 1.0, rng);
            in.psi = z.value;
            in.se = z.se;
            const Topology t = classify_topology(in, spec);
            not_none += t.regime != "none";
            present += !t.cells.empty();
            // Six block fields: the mean and the standard error of their scatter, 5 dof.
            std::vector<Noise> blocks;
            for (int j = 0; j < 6; ++j)
                blocks.push_back(folded_noise(b, 1.0, rng));
            std::vector<const std::vector<double>*> ptr;
            for (const Noise& x : blocks)
                ptr.push_back(&x.value);
            in.se = scatter_se(ptr);
            for (std::size_t c = 0; c < in.psi.size(); ++c) {
                double s = 0;
                for (const Noise& x : blocks)
                    s += x.value[c];
                in.psi[c] = s / 6;
            }
            in.dof = 5;
            const Topology tb = classify_topology(in, spec);
            not_none_blocks += tb.regime != "none";
            present_blocks += !tb.cells.empty();
        }
        INFO("correlated noise, known se: not none " << static_cast<double>(not_none) / n
                                                     << "; from blocks: not none "
                                                     << static_cast<double>(not_none_blocks) / n);
        CHECK(static_cast<double>(not_none) / n < bound(spec.alpha, n));
        CHECK(static_cast<double>(present) / n < bound(spec.alpha_present, n));
        CHECK(static_cast<double>(not_none_blocks) / n < bound(spec.alpha, n));
        CHECK(static_cast<double>(present_blocks) / n < bound(spec.alpha_present, n));
    }
}

TEST_CASE("topology: the dominance order parameter crosses zero where the circulations match") {
    // Family: a bulk roll of unit amplitude below a surface roll of amplitude
    // a_s = (gamma_0 / gamma_n)^0.8 (it grows as the damping falls). The known answer: the
    // noise-free lattice's largest psi and largest -psi are equal at a_s*, found by bisection on
    // the analytic field alone (no classifier), so dominance = (G_s - G_b) / (G_s + G_b) = 0 at
    // gamma* = gamma_0 a_s*^(-1/0.8). Grid spacing 0.35 in ln gamma_n, 4 seeds of real-run noise
    // per point. Near gamma* the dominance is about -tanh(0.4 ln(gamma / gamma*)) (slope 0.4 per
    // ln unit); the extrema's noise (about 0.05 of the peak: 0.035 in the dominance per seed,
    // 0.018 for 4 seeds) moves the crossing by about 0.018 / 0.4 = 0.045 in ln gamma_n, and the
    // noise maximum biases both extrema alike; linear interpolation of the tanh between brackets
    // 0.35 apart adds less than 0.01. Bound: 0.15 (over 3 of these errors).
    const double g0 = 700;
    Box b{100, 60, 2};
    auto field = [&](double as) {
        return std::vector<Bump>{{1, 0, 1, 0, 0.6}, {-as, 0, 1, 0.6, 1}};
    };
    auto balance = [&](double as) { // largest psi minus largest -psi on the lattice, noise-free
        const TopologyInput in = noisy(b, field(as), 0.0, 1);
        double mx = 0, mn = 0;
        for (double v : in.psi) {
            mx = std::max(mx, v);
            mn = std::min(mn, v);
        }
        return mx + mn;
    };
    double lo = 0.1, hi = 10;
    REQUIRE(balance(lo) > 0);
    REQUIRE(balance(hi) < 0);
    for (int i = 0; i < 60; ++i)
        (balance(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
    const double g_true = g0 * std::pow(0.5 * (lo + hi), -1 / 0.8);
    std::vector<SeriesPoint> pts;
    std::uint64_t seed = 500;
    for (double lg = std::log(8000.0); lg > std::log(40.0); lg -= 0.35) {
        SeriesPoint p;
        p.gamma_n = std::exp(lg);
        const double as = std::pow(g0 / p.gamma_n, 0.8);
        for (int s = 0; s < 4; ++s) {
            const TopologyInput in = noisy(b, field(as), kRealNoise, seed++);
            p.values.push_back(classify_topology(in, TopologySpec{}).dominance);
            p.runs.push_back(std::to_string(seed));
        }
        pts.push_back(p);
    }
    const Transition t = find_transition(pts, PresentWhen::positive, BootstrapSpec{400, 9});
    INFO("true crossing " << g_true << ", located " << t.estimate << " [" << t.total_lo << ", "
                          << t.total_hi << "]");
    REQUIRE(t.status == "located");
    CHECK(std::abs(std::log(t.estimate / g_true)) < 0.15);
    CHECK(t.present_below); // surface rolls dominate below the crossing
    CHECK(t.total_lo < g_true);
    CHECK(t.total_hi > g_true);
}

namespace {

/// The mean of six block fields of folded noise (as a run of 60 cycles in 10-cycle blocks has)
/// and the standard error of their scatter, 5 dof. `shared`: the fraction of each block's flux
/// noise common to every column of a row (0: columns independent, as folded_noise).
void block_noise(TopologyInput& in, const Box& b, double level, double shared,
                 gs::engine::Rng& rng) {
    std::vector<Noise> blocks;
    for (int j = 0; j < 6; ++j) {
        Noise n = folded_noise(b, level, rng);
        if (shared > 0) {
            // Add a row-wise common flux noise integrated up every column the same way.
            const Noise c = folded_noise(b, level, rng);
            for (int iy = 0; iy < b.ny(); ++iy)
                for (int ix = 0; ix < b.nx(); ++ix) {
                    const std::size_t k = static_cast<std::size_t>(iy * b.nx() + ix);
                    const std::size_t k0 = static_cast<std::size_t>(iy * b.nx());
                    n.value[k] =
                        std::sqrt(1 - shared) * n.value[k] + std::sqrt(shared) * c.value[k0];
                }
        }
        blocks.push_back(n);
    }
    std::vector<const std::vector<double>*> ptr;
    for (const Noise& x : blocks)
        ptr.push_back(&x.value);
    in.se = scatter_se(ptr);
    for (std::size_t c = 0; c < in.psi.size(); ++c) {
        double s = 0;
        for (const Noise& x : blocks)
            s += x.value[c];
        in.psi[c] += s / 6;
    }
    in.dof = 5;
}

} // namespace

TEST_CASE("topology: pooled variance raises the power on known cells at the blocks' noise") {
    // One bulk cell filling the half of a deep bed (L = 60, h = 66, 2 cm spacing; ~500 points) and
    // a shallow bed's surface cell (L = 100, h = 26), the mean of six noise blocks (5 dof) scaled
    // so that the cell's extremum is 8 standard errors from zero. With each point's own se the
    // presence level is Bonferroni's t_5 quantile, ~12 (m ~ 500); the extremum's t is 8 /
    // sqrt(chi2_5 / 5), above 12 with P(chi2_5 < 5 (8 / 12)^2 = 2.2) = 0.18 (the search over the
    // points near the peak adds a little). Pooling the variance over a radius of 2 spacings (13
    // points; the columns' flux noise is independent, so r_x ~ 0 and r_y, integrated along y, is
    // high) gives k_eff ~ 4 and dof ~ 20, a level ~5.2: the t at the peak clears it unless chi2
    // is very low, P(chi2_20 / 20 > (8 / 5.2)^2)... ~1. Checked: power before < 0.35, after >
    // 0.9 (binomial sd of 200 fields <= 0.035); and the dof gained is in [10, 40].
    struct Known {
        Box box;
        Bump bump;
        const char* kind;
    };
    const Known known[] = {{{60, 66, 2}, {1, 0, 1, 0, 1}, "bulk"},
                           {{100, 26, 2}, {-1, 0, 1, 0, 1}, "surface"}};
    gs::engine::Rng rng(2503);
    for (const Known& k : known) {
        const int n = 200;
        int before = 0, after = 0;
        double dof = 0;
        for (int f = 0; f < n; ++f) {
            TopologyInput in = lattice(k.box);
            in.psi.assign(static_cast<std::size_t>(in.nx * in.ny), 0.0);
            block_noise(in, k.box, 1.0, 0.0, rng);
            // Scale the cell so that its extremum is 8 true standard errors: the true se of a
            // mean of six blocks is the block se / sqrt 6 (folded_noise's se is one block's).
            const Noise ref = folded_noise(k.box, 1.0, rng);
            double peak = 0;
            std::size_t at = 0;
            for (int iy = 0; iy < in.ny; ++iy)
                for (int ix = 0; ix < in.nx; ++ix) {
                    const double y = in.y(iy);
                    const double v = y < k.box.h ? psi_of(k.box, {k.bump}, in.x(ix), y) : 0.0;
                    if (std::abs(v) > peak) {
                        peak = std::abs(v);
                        at = in.at(ix, iy);
                    }
                }
            const double scale = 8 * ref.se[at] / std::sqrt(6.0);
            for (int iy = 0; iy < in.ny; ++iy)
                for (int ix = 0; ix < in.nx; ++ix) {
                    const double y = in.y(iy);
                    if (y < k.box.h)
                        in.psi[in.at(ix, iy)] +=
                            scale * psi_of(k.box, {k.bump}, in.x(ix), y) / peak;
                }
            TopologySpec old;
            old.pool_radius = 0;
            const Topology a = classify_topology(in, old), b = classify_topology(in, {});
            before += (std::string(k.kind) == "bulk" ? a.bulk : a.surface) == "present";
            after += (std::string(k.kind) == "bulk" ? b.bulk : b.surface) == "present";
            dof += b.dof / n;
        }
        INFO(k.kind << ": power before " << static_cast<double>(before) / n << ", after "
                    << static_cast<double>(after) / n << ", pooled dof " << dof);
        CHECK(static_cast<double>(before) / n < 0.35);
        CHECK(static_cast<double>(after) / n > 0.9);
        CHECK(dof > 10);
        CHECK(dof < 40);
    }
}

TEST_CASE("topology: pooled variance keeps the size on noise shared between columns") {
    // Noise-only fields, six blocks (5 dof), the columns' flux noise partly common (shared = 0,
    // 0.5, 0.9 of its variance): the more the columns share, the more correlated the variance
    // estimates of horizontal neighbours (r_x), the fewer independent estimates a pool holds, so
    // the dof stays honest. Design: P(not none) <= alpha = 0.05, P(a cell present) <= 0.01; 3
    // binomial sd above them for 400 fields per level.
    const TopologySpec spec;
    auto bound = [](double a, int n) { return a + 3.0 * std::sqrt(a * (1 - a) / n); };
    gs::engine::Rng rng(2504);
    const Box boxes[] = {{60, 66, 2}, {100, 26, 2}};
    for (const double shared : {0.0, 0.5, 0.9}) {
        const int n = 400;
        int not_none = 0, present = 0;
        double rx = 0;
        for (int k = 0; k < n; ++k) {
            const Box& b = boxes[k % 2];
            TopologyInput in = lattice(b);
            in.psi.assign(static_cast<std::size_t>(in.nx * in.ny), 0.0);
            block_noise(in, b, 1.0, shared, rng);
            const Topology t = classify_topology(in, spec);
            not_none += t.regime != "none";
            present += !t.cells.empty();
            rx += t.pool_rx / n;
        }
        INFO("shared " << shared << ": not none " << static_cast<double>(not_none) / n
                       << ", present " << static_cast<double>(present) / n << ", r_x " << rx);
        CHECK(static_cast<double>(not_none) / n < bound(spec.alpha, n));
        CHECK(static_cast<double>(present) / n < bound(spec.alpha_present, n));
    }
}
