// Displacement field (engine/observe/field.hpp, docs/model.md §5.1) on synthetic snapshots with
// known container-frame displacements: cell geometry, per-cell means and sample counts, binning
// at the start of each interval, samples outside the grid, block standard errors against a hand
// computation, area fraction and mass flux, and the mirror symmetry of the grid.
#include "engine/observe/field.hpp"

#include "engine/core/rng.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using namespace gs::engine;

namespace {

// Container-frame positions are O(10) cm; converting to the lab frame (+ x_box) and back rounds
// at ~1e-15 cm per step, so displacements and their means are exact to ~1e-14 cm.
constexpr double tol = 1e-12;

// Grid of the main scenario: width 10, height 6, requested cell 2.1 -> 5 x 3 cells of edge 2.
constexpr double width = 10, height = 6;
constexpr int snaps = 7;       // snapshots 0..6: 6 intervals
constexpr int block_len = 2;   // intervals per block: 3 blocks
constexpr double x_box0 = 0.3; // drive offsets x_box(k) = 0.3 + 1.5 sin(k): nonzero, varying

double x_box(int k) {
    return x_box0 + 1.5 * std::sin(static_cast<double>(k));
}

// Cell (ix, iy) index of the row-major result.
std::size_t at(const DisplacementField& f, int ix, int iy) {
    return static_cast<std::size_t>(iy * f.nx() + ix);
}

// Grains of the main scenario; container-frame positions as functions of the snapshot k.
enum Grain { A, B, C, G, E, D, F, count };
const double c_x[snaps] = {4.2, 5.0, 4.3, 5.9, 4.1, 5.5, 4.6}; // grain C, cell (2, 1)

std::array<double, 2> position(int g, int k) {
    const double kk = static_cast<double>(k);
    switch (g) {
    case A:
        return {0.5 + 0.1 * kk, 1.5 - 0.2 * kk}; // cell (0, 0), u = (0.1, -0.2)
    case B:
        return {1.0 + 0.15 * kk, 1.0}; // cell (0, 0), u = (0.15, 0)
    case C:
        return {c_x[k], 3.0}; // cell (2, 1), varying u
    case G:
        return {k % 2 == 0 ? 1.9 : 2.1, 5.0}; // alternates between cells (0, 2), (1, 2)
    case E:
        return {k == 0 ? 9.0 : 11.0, 1.0}; // starts in (4, 0), then leaves the grid
    case D:
        return {5.0, 50.0}; // above the grid
    default:
        return {-0.5, 1.0}; // F: left of the grid
    }
}

const double radius[count] = {0.6, 0.8, 1.0, 0.7, 0.9, 1.1, 1.2};

double mass(int g) {
    const double r = radius[g];
    return 2.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Grains plus one wall particle sitting in cell (0, 0), which the field must ignore.
Particles scenario_particles() {
    Particles p;
    p.resize(count + 1, count);
    for (int g = 0; g <= count; ++g) {
        const auto u = static_cast<std::size_t>(g);
        p.radius[u] = g < count ? radius[g] : 1.4;
        p.mass[u] = g < count ? mass(g) : 1e3;
    }
    return p;
}

void move_to(Particles& p, int k) {
    for (int g = 0; g < count; ++g) {
        const auto [xc, y] = position(g, k);
        p.x[static_cast<std::size_t>(g)] = xc + x_box(k);
        p.y[static_cast<std::size_t>(g)] = y;
    }
    p.x[count] = 1.0 + x_box(k) + 0.5 * k; // the wall particle moves; it must not be counted
    p.y[count] = 1.0;
}

DisplacementField run_scenario() {
    DisplacementField f;
    f.setup(width, height, 2.1, block_len);
    Particles p = scenario_particles();
    for (int k = 0; k < snaps; ++k) {
        move_to(p, k);
        f.snapshot(p, x_box(k));
    }
    return f;
}

// Standard error of the mean of block means, two-pass formula.
double block_se(const std::vector<double>& m) {
    const double k = static_cast<double>(m.size());
    double mean = 0;
    for (const double v : m)
        mean += v / k;
    double ss = 0;
    for (const double v : m)
        ss += (v - mean) * (v - mean);
    return std::sqrt(ss / (k - 1) / k);
}

} // namespace

TEST_CASE("field: cell edge is width / round(width / cell), rows fill the height",
          "[field][observe]") {
    struct G {
        double width, height, cell;
        int nx, ny;
        double edge;
    };
    const G cases[] = {
        {10, 6, 2.1, 5, 3, 2.0},      // 10 / 2.1 = 4.76 -> 5
        {10, 6, 2.6, 4, 2, 2.5},      // 3.85 -> 4; 6 / 2.5 = 2.4 -> 2 rows
        {30, 40, 2.0, 15, 20, 2.0},   // small.yaml
        {100, 100, 2.0, 50, 50, 2.0}, // paper.yaml
    };
    for (const G& g : cases) {
        DisplacementField f;
        f.setup(g.width, g.height, g.cell, 1);
        INFO("width " << g.width << ", cell " << g.cell);
        CHECK(f.nx() == g.nx);
        CHECK(f.ny() == g.ny);
        CHECK(f.cell() == g.edge);
        CHECK(f.intervals() == 0);
        CHECK(f.snapshots() == 0);
    }
}

TEST_CASE("field: a square grid (height == width) has as many rows as columns",
          "[field][observe]") {
    // Regression: ny = floor(height / cell_) with cell_ = width / nx: for width = height = 100,
    // cell 4.5, nx = 22 and cell_ = 4.545454545454546 (rounded up), so height / cell_
    // = 21.999999999999996 and floor() drops the top row: grains in y in [95.45, 100) are counted
    // as outside.
    DisplacementField f;
    f.setup(100, 100, 4.5, 1);
    CHECK(f.nx() == 22);
    CHECK(f.ny() == 22);
    Particles p;
    p.resize(1, 1);
    p.x[0] = 50.0;
    p.y[0] = 99.0;
    p.radius[0] = 1.0;
    p.mass[0] = 1.0;
    f.snapshot(p, 0.0);
    f.snapshot(p, 0.0);
    CHECK(f.outside() == 0);
}

TEST_CASE("field: means, samples and outside counts from known displacements", "[field][observe]") {
    const DisplacementField f = run_scenario();
    REQUIRE(f.nx() == 5);
    REQUIRE(f.ny() == 3);
    REQUIRE(f.cell() == 2.0);
    CHECK(f.snapshots() == snaps);
    CHECK(f.intervals() == snaps - 1);
    // E leaves after interval 0 (5 outside samples); D and F are outside in all 6 intervals.
    CHECK(f.outside() == 5 + 6 + 6);
    const DisplacementField::Result r = f.result();

    SECTION("container-frame means: the drive offset does not enter") {
        // Cell (0, 0): A (0.1, -0.2) and B (0.15, 0) in every interval; the wall particle there
        // (moving 0.5 per interval) is ignored.
        const std::size_t c00 = at(f, 0, 0);
        CHECK(r.samples[c00] == 12);
        CHECK(std::abs(r.ux[c00] - 0.125) < tol);
        CHECK(std::abs(r.uy[c00] - (-0.1)) < tol);
        // Cell (4, 0): E's single sample (2, 0) from interval 0.
        const std::size_t c40 = at(f, 4, 0);
        CHECK(r.samples[c40] == 1);
        CHECK(std::abs(r.ux[c40] - 2.0) < tol);
        CHECK(std::abs(r.uy[c40]) < tol);
    }

    SECTION("binning at the start of each interval") {
        // G at x = 1.9 (cell 0) at even k moves +0.2 into cell 1, then -0.2 back: the +0.2
        // samples belong to cell (0, 2), the -0.2 samples to cell (1, 2).
        const std::size_t c02 = at(f, 0, 2), c12 = at(f, 1, 2);
        CHECK(r.samples[c02] == 3);
        CHECK(r.samples[c12] == 3);
        CHECK(std::abs(r.ux[c02] - 0.2) < tol);
        CHECK(std::abs(r.ux[c12] + 0.2) < tol);
    }

    SECTION("cells without samples hold NaN") {
        const std::size_t c31 = at(f, 3, 1);
        CHECK(r.samples[c31] == 0);
        CHECK(std::isnan(r.ux[c31]));
        CHECK(std::isnan(r.uy[c31]));
        CHECK(std::isnan(r.ux_se[c31]));
        CHECK(r.area_fraction[c31] == 0);
        CHECK(r.jx[c31] == 0);
    }

    SECTION("block standard errors against a hand computation") {
        // C's displacements u_k = x_{k+1} - x_k, blocks of 2 intervals.
        std::vector<double> blocks;
        for (int b = 0; b < 3; ++b)
            blocks.push_back(0.5 *
                             ((c_x[2 * b + 1] - c_x[2 * b]) + (c_x[2 * b + 2] - c_x[2 * b + 1])));
        const std::size_t c21 = at(f, 2, 1);
        CHECK(r.samples[c21] == 6);
        CHECK(r.blocks[c21] == 3);
        CHECK(std::abs(r.ux[c21] - (c_x[6] - c_x[0]) / 6.0) < tol);
        const double se = block_se(blocks); // block means 0.05, -0.1, 0.25 -> se ~ 0.10
        CHECK(std::abs(r.ux_se[c21] - se) < tol);
        CHECK(r.uy_se[c21] == 0.0); // uy == 0 exactly in every block
        // Cell (0, 0): both blocks' means are (0.125, -0.1); the one-pass variance
        // (sum m^2 - (sum m)^2 / k) / (k - 1) cancels to O(eps m^2), so the s.e. is zero only to
        // O(sqrt(eps) |m|) ~ 2e-9 cm.
        const std::size_t c00 = at(f, 0, 0);
        CHECK(r.blocks[c00] == 3);
        CHECK(r.ux_se[c00] < 4.0 * std::sqrt(3.0 * 2.2e-16) * 0.125);
        CHECK(r.uy_se[c00] < 4.0 * std::sqrt(3.0 * 2.2e-16) * 0.1);
        // G's cells: 3 blocks each with one constant sample per block.
        CHECK(r.blocks[at(f, 0, 2)] == 3);
        // E's cell: one block only -> no standard error.
        CHECK(r.blocks[at(f, 4, 0)] == 1);
        CHECK(std::isnan(r.ux_se[at(f, 4, 0)]));
    }

    SECTION("area fraction: time average of sum pi R^2 over all snapshots") {
        const double cell_area = 4.0, pi = std::numbers::pi;
        auto disc = [&](int g) { return pi * radius[g] * radius[g]; };
        // Relative roundoff of a sum of a few products: <= 1e-15; 1e-13 is generous.
        CHECK(r.area_fraction[at(f, 0, 0)] ==
              Approx((disc(A) + disc(B)) / cell_area).epsilon(1e-13));
        CHECK(r.area_fraction[at(f, 2, 1)] == Approx(disc(C) / cell_area).epsilon(1e-13));
        // G: 4 of 7 snapshots (k even) in (0, 2), 3 in (1, 2); E: snapshot 0 only.
        CHECK(r.area_fraction[at(f, 0, 2)] ==
              Approx(4.0 / 7.0 * disc(G) / cell_area).epsilon(1e-13));
        CHECK(r.area_fraction[at(f, 1, 2)] ==
              Approx(3.0 / 7.0 * disc(G) / cell_area).epsilon(1e-13));
        CHECK(r.area_fraction[at(f, 4, 0)] ==
              Approx(1.0 / 7.0 * disc(E) / cell_area).epsilon(1e-13));
    }

    SECTION("mass flux jx = sum m ux / (cell area * intervals)") {
        const double cell_area = 4.0, n_int = 6.0;
        // Per-interval momenta are exact to ~1e-14 relative (tol / |u|), far below 1e-11.
        CHECK(
            r.jx[at(f, 0, 0)] ==
            Approx(n_int * (mass(A) * 0.1 + mass(B) * 0.15) / (cell_area * n_int)).epsilon(1e-11));
        CHECK(r.jy[at(f, 0, 0)] ==
              Approx(n_int * mass(A) * -0.2 / (cell_area * n_int)).epsilon(1e-11));
        CHECK(r.jx[at(f, 4, 0)] == Approx(mass(E) * 2.0 / (cell_area * n_int)).epsilon(1e-11));
        CHECK(r.jx[at(f, 0, 2)] == Approx(3 * mass(G) * 0.2 / (cell_area * n_int)).epsilon(1e-11));
    }
}

TEST_CASE("field: the grid is mirror-symmetric about the box centre", "[field][observe]") {
    // Random points and their mirror images x -> width - x land in mirrored columns. A point
    // hitting a cell edge exactly (probability ~0 for 53-bit random draws) would break this.
    for (const double cell : {2.0, 2.2, 1.7, 3.3}) {
        const double w = 30, h = 20;
        DisplacementField f, g;
        f.setup(w, h, cell, 1);
        g.setup(w, h, cell, 1);
        INFO("cell " << cell << " -> " << f.nx() << " columns of " << f.cell());
        CHECK(std::abs(f.nx() * f.cell() - w) <= 1e-12 * w);
        Rng rng(7);
        Particles p, q;
        const Index n = 2000;
        p.resize(n, n);
        q.resize(n, n);
        for (Index i = 0; i < n; ++i) {
            const auto u = static_cast<std::size_t>(i);
            p.x[u] = rng.uniform(0.0, w);
            p.y[u] = q.y[u] = rng.uniform(0.0, h - 1.0);
            q.x[u] = w - p.x[u];
            p.radius[u] = q.radius[u] = 1.0;
        }
        for (int k = 0; k < 2; ++k) {
            f.snapshot(p, 0.0);
            g.snapshot(q, 0.0);
        }
        const auto rf = f.result(), rg = g.result();
        for (int iy = 0; iy < f.ny(); ++iy)
            for (int ix = 0; ix < f.nx(); ++ix)
                CHECK(rf.samples[at(f, ix, iy)] == rg.samples[at(g, f.nx() - 1 - ix, iy)]);
    }
}
