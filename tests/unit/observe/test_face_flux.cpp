// Exact face fluxes of the displacement field (engine/observe/field.hpp): paths with a known
// crossing pattern (a translation over several lines, a diagonal through a grid node, grains
// leaving the grid), the flux balance of every cell against the recorded mass content on random
// walks, rigid rotation on a polygon (one unit of circulation), and the stored block means
// against the totals and against the existing standard errors.
#include "engine/observe/field.hpp"

#include "engine/core/rng.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace gs::engine;

namespace {

// One grain of mass m per entry; positions are set by the caller.
Particles grains(std::size_t n, double m) {
    Particles p;
    p.resize(static_cast<Index>(n), static_cast<Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
        p.radius[i] = 0.3;
        p.mass[i] = m;
    }
    return p;
}

// Index helpers of the staggered arrays ([ny][nx + 1] and [ny + 1][nx]).
std::size_t fxi(const DisplacementField& f, int i, int iy) {
    return static_cast<std::size_t>(iy * (f.nx() + 1) + i);
}
std::size_t fyi(const DisplacementField& f, int ix, int j) {
    return static_cast<std::size_t>(j * f.nx() + ix);
}

double sum_abs(const std::vector<double>& v) {
    double s = 0;
    for (const double x : v)
        s += std::abs(x);
    return s;
}

// Net outflow of cell (ix, iy) per interval from the face fluxes.
double divergence(const DisplacementField& f, const DisplacementField::Result& r, int ix, int iy) {
    return r.flux_x[fxi(f, ix + 1, iy)] - r.flux_x[fxi(f, ix, iy)] + r.flux_y[fyi(f, ix, iy + 1)] -
           r.flux_y[fyi(f, ix, iy)];
}

} // namespace

TEST_CASE("face flux: a translation across three vertical lines, in both directions",
          "[field][observe][flux]") {
    // Grid 10 x 6, cells of 2. Grain 0 goes (0.5, 1) -> (7.5, 1): crosses x = 2, 4, 6 in row 0.
    // Grain 1 goes (9.5, 5) -> (3.1, 5.5): crosses x = 8, 6, 4 in row 2 in -x. The lab-frame
    // offset x_box shifts both snapshots and must not enter.
    DisplacementField f;
    f.setup(10, 6, 2, 1);
    const double m0 = 0.7, m1 = 1.3;
    Particles p = grains(2, m0);
    p.mass[1] = m1;
    const double xb0 = 3.25, xb1 = -1.5; // exact binary fractions: no rounding of x - x_box
    p.x = {0.5 + xb0, 9.5 + xb0};
    p.y = {1.0, 5.0};
    f.snapshot(p, xb0);
    p.x = {7.5 + xb1, 3.1 + xb1};
    p.y = {1.0, 5.5};
    f.snapshot(p, xb1);
    const auto r = f.result();
    REQUIRE(r.flux_x.size() == 6 * 3);
    REQUIRE(r.flux_y.size() == 5 * 4);
    for (int i = 1; i <= 3; ++i)
        CHECK(r.flux_x[fxi(f, i, 0)] == m0);
    for (int i = 2; i <= 4; ++i)
        CHECK(r.flux_x[fxi(f, i, 2)] == -m1);
    // Nothing else was crossed: the total |flux| is 3 m0 + 3 m1 (sums of a few exact products).
    CHECK(sum_abs(r.flux_x) == Approx(3 * m0 + 3 * m1).epsilon(1e-15));
    CHECK(sum_abs(r.flux_y) == 0.0);
    CHECK(r.mass_start[0] == m0);
    CHECK(r.mass_end[3] == m0);
    CHECK(r.mass_start[2 * 5 + 4] == m1);
    CHECK(r.mass_end[2 * 5 + 1] == m1);
}

TEST_CASE("face flux: a diagonal path through a grid node crosses one line of each kind",
          "[field][observe][flux]") {
    // (1, 1) -> (3, 3) passes exactly through the node (2, 2): one vertical and one horizontal
    // crossing, either through cell (1, 0) or (0, 1); whichever, cell balances hold exactly.
    // (9, 1) -> (7, 3) through node (8, 2) in the -x +y direction.
    DisplacementField f;
    f.setup(10, 6, 2, 1);
    Particles p = grains(2, 1.0);
    p.x = {1.0, 9.0};
    p.y = {1.0, 1.0};
    f.snapshot(p, 0.0);
    p.x = {3.0, 7.0};
    p.y = {3.0, 3.0};
    f.snapshot(p, 0.0);
    const auto r = f.result();
    CHECK(sum_abs(r.flux_x) == 2.0);
    CHECK(sum_abs(r.flux_y) == 2.0);
    for (int iy = 0; iy < f.ny(); ++iy)
        for (int ix = 0; ix < f.nx(); ++ix) {
            const auto c = static_cast<std::size_t>(iy * f.nx() + ix);
            CHECK(divergence(f, r, ix, iy) == r.mass_start[c] - r.mass_end[c]);
        }
    // First grain: from (0, 0) to (1, 1); second: from (4, 0) to (3, 1).
    CHECK(r.mass_start[0] == 1.0);
    CHECK(r.mass_end[1 * 5 + 1] == 1.0);
    CHECK(r.mass_start[4] == 1.0);
    CHECK(r.mass_end[1 * 5 + 3] == 1.0);
}

TEST_CASE("face flux: paths leaving the grid cross only the grid's boundary faces",
          "[field][observe][flux]") {
    // (3, 5) -> (3, 9): leaves through the top line y = 6 (column 1); (3, 50) -> (7, 50) never
    // touches the grid; (-1, 1) -> (1, 1) enters through x = 0 (row 0).
    DisplacementField f;
    f.setup(10, 6, 2, 1);
    Particles p = grains(3, 2.0);
    p.x = {3.0, 3.0, -1.0};
    p.y = {5.0, 50.0, 1.0};
    f.snapshot(p, 0.0);
    p.x = {3.0, 7.0, 1.0};
    p.y = {9.0, 50.0, 1.0};
    f.snapshot(p, 0.0);
    const auto r = f.result();
    CHECK(r.flux_y[fyi(f, 1, 3)] == 2.0);
    CHECK(r.flux_x[fxi(f, 0, 0)] == 2.0);
    CHECK(sum_abs(r.flux_x) == 2.0);
    CHECK(sum_abs(r.flux_y) == 2.0);
}

TEST_CASE("face flux: every cell's balance equals its change of mass content (random walks)",
          "[field][observe][flux]") {
    // 400 grains of random masses take random steps of up to 3 cells for 40 intervals, many
    // leaving and re-entering the grid. For every cell, intervals * (net outflow) must equal
    // mass_start - mass_end. Each face total is a signed sum of <= 400 * 40 masses of O(1):
    // rounding ~ eps * (sum of |terms|) <= 2.2e-16 * 1.6e4 * 2 ~ 7e-12 per face, four faces, so
    // 1e-10 bounds the discrepancy (divided by intervals for the per-interval fluxes).
    DisplacementField f;
    f.setup(20, 12, 1.7, 5);
    Rng rng(11);
    const std::size_t n = 400;
    Particles p = grains(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        p.mass[i] = rng.uniform(0.5, 2.0);
        p.x[i] = rng.uniform(-2.0, 22.0);
        p.y[i] = rng.uniform(-1.0, 14.0);
    }
    const int intervals = 40;
    for (int k = 0; k <= intervals; ++k) {
        const double xb = rng.uniform(-1.0, 1.0);
        if (k > 0)
            for (std::size_t i = 0; i < n; ++i) {
                p.x[i] += rng.uniform(-5.0, 5.0);
                p.y[i] += rng.uniform(-5.0, 5.0);
                p.x[i] = std::clamp(p.x[i], -3.0, 23.0);
                p.y[i] = std::clamp(p.y[i], -3.0, 15.0);
            }
        for (std::size_t i = 0; i < n; ++i)
            p.x[i] += xb; // to the lab frame and back: the field subtracts xb
        f.snapshot(p, xb);
        for (std::size_t i = 0; i < n; ++i)
            p.x[i] -= xb;
    }
    const auto r = f.result();
    REQUIRE(f.intervals() == intervals);
    double max_defect = 0, max_storage = 0;
    for (int iy = 0; iy < f.ny(); ++iy)
        for (int ix = 0; ix < f.nx(); ++ix) {
            const auto c = static_cast<std::size_t>(iy * f.nx() + ix);
            const double storage = r.mass_start[c] - r.mass_end[c];
            max_storage = std::max(max_storage, std::abs(storage));
            max_defect =
                std::max(max_defect, std::abs(intervals * divergence(f, r, ix, iy) - storage));
        }
    CHECK(max_storage > 1.0); // the test has teeth: content changes by whole grains
    CHECK(max_defect < 1e-10);
    // Block means: 8 blocks of 5 intervals; their mean is the total flux per interval.
    REQUIRE(f.complete_blocks() == 8);
    const std::size_t nfx = r.flux_x.size();
    REQUIRE(f.block_flux_x().size() == 8 * nfx);
    for (std::size_t face = 0; face < nfx; ++face) {
        double s = 0;
        for (std::size_t b = 0; b < 8; ++b)
            s += f.block_flux_x()[b * nfx + face];
        CHECK(std::abs(s / 8 - r.flux_x[face]) < 1e-12);
    }
}

TEST_CASE("face flux: rigid rotation on a polygon carries one grain mass around its centre",
          "[field][observe][flux]") {
    // N grains on the vertices of a regular N-gon (centre (10, 6), radius 4.3) each move to the
    // next vertex counter-clockwise per interval: the configuration is the same at every
    // snapshot, and every ray from the centre is crossed by exactly one edge per interval. So the
    // sum of flux_x up any vertical line from the bottom to a node inside the polygon is +m
    // (crossing the lower edges in +x), and 0 to a node above it; no storage.
    const int nv = 24;
    const double cx = 10.0, cy = 6.0, rad = 4.3, m = 0.9;
    DisplacementField f;
    f.setup(20, 12, 1.0, 3);
    Particles p = grains(nv, m);
    auto place = [&](int k) {
        for (int i = 0; i < nv; ++i) {
            const double a = 2 * std::numbers::pi * (i + k) / nv + 0.1;
            p.x[static_cast<std::size_t>(i)] = cx + rad * std::cos(a);
            p.y[static_cast<std::size_t>(i)] = cy + rad * std::sin(a);
        }
    };
    for (int k = 0; k <= 6; ++k) {
        place(k);
        f.snapshot(p, 0.0);
    }
    const auto r = f.result();
    // The inscribed circle of the polygon has radius rad cos(pi / nv) = 4.26; nodes within 4
    // of the centre are inside, nodes beyond 4.3 outside.
    for (int i = 0; i <= f.nx(); ++i) {
        double psi = 0;
        for (int j = 1; j <= f.ny(); ++j) {
            psi += r.flux_x[fxi(f, i, j - 1)];
            const double d = std::hypot(i - cx, j - cy);
            INFO("node (" << i << ", " << j << ")");
            if (d < 4.0) CHECK(std::abs(psi - m) < 1e-14);
            if (d > 4.3) CHECK(std::abs(psi) < 1e-14);
        }
    }
    for (std::size_t c = 0; c < r.mass_start.size(); ++c)
        CHECK(std::abs(r.mass_start[c] - r.mass_end[c]) < 1e-15);
}

TEST_CASE("face flux: stored block means reproduce the cell standard errors",
          "[field][observe][flux]") {
    // The block means of ux stored per block are the values whose scatter gives ux_se: the
    // standard error recomputed from them by the same one-pass formula is the same number (the
    // same operations in the same order), and the counts add up to the samples.
    DisplacementField f;
    f.setup(8, 6, 2, 4, 4 * 6);
    Rng rng(3);
    const std::size_t n = 60;
    Particles p = grains(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        p.x[i] = rng.uniform(0.0, 8.0);
        p.y[i] = rng.uniform(0.0, 6.0);
    }
    const double* reserved = nullptr;
    for (int k = 0; k <= 26; ++k) { // 26 intervals: 6 blocks of 4 and a partial block of 2
        for (std::size_t i = 0; i < n; ++i) {
            p.x[i] = std::clamp(p.x[i] + rng.uniform(-0.8, 0.8), 0.1, 7.9);
            p.y[i] = std::clamp(p.y[i] + rng.uniform(-0.8, 0.8), 0.1, 5.9);
        }
        f.snapshot(p, 0.0);
        if (k == 1) reserved = f.block_ux().data();
    }
    CHECK(f.block_ux().data() == reserved); // storage reserved in setup(): no reallocation
    REQUIRE(f.complete_blocks() == 6);
    const auto r = f.result();
    const std::size_t nc = r.ux.size();
    for (std::size_t c = 0; c < nc; ++c) {
        double s = 0, s2 = 0, k = 0, cnt = 0;
        for (std::size_t b = 0; b < 6; ++b) {
            const double u = f.block_ux()[b * nc + c];
            cnt += f.block_samples()[b * nc + c];
            if (f.block_samples()[b * nc + c] > 0) {
                s += u;
                s2 += u * u;
                k += 1;
            } else {
                CHECK(std::isnan(u));
            }
        }
        CHECK(k == r.blocks[c]);
        CHECK(cnt <= r.samples[c]); // the partial block's samples are in the totals only
        if (k >= 2) {
            const double se = std::sqrt(std::max(0.0, (s2 - s * s / k) / (k - 1)) / k);
            CHECK(se == r.ux_se[c]);
        }
    }
}
