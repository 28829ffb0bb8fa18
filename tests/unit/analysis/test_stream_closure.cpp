// The closing stream function (analysis/transitions/stream.hpp, docs/analysis.md "Stream
// function"): psi from exact face fluxes against analytic stream functions and synthetic grain
// paths (rigid rotation, random walks with storage), the closure bookkeeping, the block and seed
// standard errors, the Poisson-projection fallback's second-order convergence, wall-gap flags,
// re-binning and pooling of face fluxes, and one short real run: its closure residual within
// the bound derived from its own storage term, its block means reproducing its standard errors.
#include "analysis/fields/runs.hpp"
#include "analysis/flow/stream.hpp"
#include "engine/core/rng.hpp"
#include "engine/observe/field.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

#include "capture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

namespace fs = std::filesystem;
using namespace gs::analysis;
using gs::engine::DisplacementField;
using gs::engine::Particles;

namespace {

// FaceFluxes of an engine field (what the run file would hold).
FaceFluxes faces_of(const DisplacementField& d) {
    const DisplacementField::Result r = d.result();
    FaceFluxes f;
    f.grid = Grid{d.nx(), d.ny(), d.cell()};
    f.fx = r.flux_x;
    f.fy = r.flux_y;
    f.mass_start = r.mass_start;
    f.mass_end = r.mass_end;
    f.mass_mean = r.mass_mean;
    f.intervals = static_cast<double>(d.intervals());
    f.blocks = static_cast<std::size_t>(d.complete_blocks());
    f.block_intervals = d.block_intervals();
    f.block_fx = d.block_flux_x();
    f.block_fy = d.block_flux_y();
    f.block_ux = d.block_ux();
    f.block_uy = d.block_uy();
    f.block_samples = d.block_samples();
    return f;
}

// Face fluxes of a node stream function P(x, y): F_x = P(upper) - P(lower), F_y = P(left) -
// P(right) (j_x = dP/dy, j_y = -dP/dx).
template <class P>
FaceFluxes faces_from_psi(const Grid& g, P psi) {
    FaceFluxes f;
    f.grid = g;
    f.intervals = 1;
    f.fx.assign(f.nfx(), 0.0);
    f.fy.assign(f.nfy(), 0.0);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int i = 0; i <= g.nx; ++i)
            f.fx[f.at_x(i, iy)] = psi(i * g.cell, (iy + 1) * g.cell) - psi(i * g.cell, iy * g.cell);
    for (int j = 0; j <= g.ny; ++j)
        for (int ix = 0; ix < g.nx; ++ix)
            f.fy[f.at_y(ix, j)] = psi(ix * g.cell, j * g.cell) - psi((ix + 1) * g.cell, j * g.cell);
    f.mass_start.assign(g.size(), 1.0);
    f.mass_end.assign(g.size(), 1.0);
    f.mass_mean.assign(g.size(), 1.0);
    return f;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

} // namespace

TEST_CASE("stream: psi from face fluxes reproduces an analytic stream function",
          "[stream][closure]") {
    // P = A sin(pi x / W) sin(pi y / H) vanishes on the boundary: face fluxes from it give psi
    // back at every node to round-off (sums of <= nx + ny differences of O(A) values: error
    // <= (nx + ny) 4 eps A ~ 1e-13 A), and a closure residual of the same size.
    const Grid g{30, 20, 1.5};
    const double W = g.width(), H = g.height(), A = 3.7;
    auto P = [&](double x, double y) {
        return A * std::sin(std::numbers::pi * x / W) * std::sin(std::numbers::pi * y / H);
    };
    const StreamFunction s = stream_from_faces(faces_from_psi(g, P));
    REQUIRE(s.psi.size() == 31u * 21u);
    CHECK(s.exact);
    double err = 0;
    for (int j = 0; j <= g.ny; ++j)
        for (int i = 0; i <= g.nx; ++i)
            err = std::max(err, std::abs(s.psi[s.at(i, j)] - P(i * g.cell, j * g.cell)));
    CHECK(err < 1e-13 * A);
    CHECK(s.residual < 1e-13 * A);
    CHECK(s.storage == 0.0); // mass_start == mass_end
    CHECK(s.defect < 1e-13 * A);
}

TEST_CASE("stream: rigid rotation of grains gives psi = m inside the polygon, closure exact",
          "[stream][closure]") {
    // 36 grains on a regular polygon (centre (12, 9), radius 5) each step to the next vertex
    // counter-clockwise: one grain mass m crosses every ray from the centre per interval, so
    // psi = m (counter-clockwise: j_x > 0 below the centre) at nodes inside the inscribed circle,
    // 0 outside the polygon, and no storage; in 3 blocks of 2 intervals the flux is the same
    // in every block, so psi's block se is 0 to round-off.
    const int nv = 36;
    const double m = 1.7;
    DisplacementField d;
    d.setup(24, 18, 1.0, 2, 6);
    Particles p;
    p.resize(nv, nv);
    for (int k = 0; k <= 6; ++k) {
        for (int i = 0; i < nv; ++i) {
            const auto u = static_cast<std::size_t>(i);
            const double a = 2 * std::numbers::pi * ((i + k) % nv) / nv + 0.05;
            p.x[u] = 12 + 5 * std::cos(a);
            p.y[u] = 9 + 5 * std::sin(a);
            p.mass[u] = m;
            p.radius[u] = 0.3;
        }
        d.snapshot(p, 0.0);
    }
    const StreamFunction s = stream_from_faces(faces_of(d));
    const double inner = 5 * std::cos(std::numbers::pi / nv);
    for (int j = 0; j <= 18; ++j)
        for (int i = 0; i <= 24; ++i) {
            const double r = std::hypot(i - 12.0, j - 9.0);
            INFO("node " << i << ", " << j);
            if (r < inner - 1e-9) CHECK(std::abs(s.psi[s.at(i, j)] - m) < 1e-13);
            if (r > 5 + 1e-9) CHECK(std::abs(s.psi[s.at(i, j)]) < 1e-13);
        }
    CHECK(s.residual < 1e-13);
    CHECK(s.storage == 0.0);
    REQUIRE(s.se_blocks == 3);
    CHECK(*std::max_element(s.psi_se.begin(), s.psi_se.end()) < 1e-13);
}

TEST_CASE("stream: with storage and flux across the top, the residual is what they predict",
          "[stream][closure]") {
    // Random walks of 300 grains inside a 20 x 12 box whose grid stops at y = 9 (grains cross
    // the top line) for 20 intervals: the defect (residual not explained by the boundary flux
    // and the storage term) is round-off: face totals are signed sums of <= 300 * 20 masses
    // <= 2 g, rounding <= eps * 1.2e4 g per face; psi sums <= nx + ny + 1 = 25 of them per
    // route, so the defect <= 2 * 25 * 2.7e-12 g / 20 intervals ~ 1e-11 g per interval.
    DisplacementField d;
    d.setup(20, 9, 1.0, 5, 20);
    gs::engine::Rng rng(5);
    const std::size_t n = 300;
    Particles p;
    p.resize(n, n);
    for (std::size_t i = 0; i < n; ++i) {
        p.x[i] = rng.uniform(0.5, 19.5);
        p.y[i] = rng.uniform(0.5, 11.5);
        p.mass[i] = rng.uniform(0.5, 2.0);
        p.radius[i] = 0.3;
    }
    for (int k = 0; k <= 20; ++k) {
        if (k > 0)
            for (std::size_t i = 0; i < n; ++i) {
                p.x[i] = std::clamp(p.x[i] + rng.uniform(-1.5, 1.5), 0.5, 19.5);
                p.y[i] = std::clamp(p.y[i] + rng.uniform(-1.5, 1.5), 0.5, 11.5);
            }
        d.snapshot(p, 0.0);
    }
    const StreamFunction s = stream_from_faces(faces_of(d));
    CHECK(s.storage > 0.05);       // whole grains moved between columns
    CHECK(s.boundary_flux > 0.05); // and across the top line
    CHECK(s.defect < 1e-11);
    CHECK(s.residual <= s.boundary_flux + s.storage + s.defect);
    // Blocks: 4 blocks of 5 intervals; the plain block se from psi_block_se(merge 1) equals the
    // two-pass se of the per-block psi computed here by hand at one interior node.
    const FaceFluxes f = faces_of(d);
    std::size_t groups = 0;
    const std::vector<double> se = psi_block_se(f, 1, &groups, BlockError::plain);
    REQUIRE(groups == 4);
    const int ni = 7, nj = 5;
    std::vector<double> vals;
    for (std::size_t b = 0; b < 4; ++b) {
        FaceFluxes one = f;
        one.fx.assign(f.block_fx.begin() + static_cast<std::ptrdiff_t>(b * f.nfx()),
                      f.block_fx.begin() + static_cast<std::ptrdiff_t>((b + 1) * f.nfx()));
        one.fy.assign(f.block_fy.begin() + static_cast<std::ptrdiff_t>(b * f.nfy()),
                      f.block_fy.begin() + static_cast<std::ptrdiff_t>((b + 1) * f.nfy()));
        one.blocks = 0;
        vals.push_back(stream_from_faces(one).psi[s.at(ni, nj)]);
    }
    CHECK(se[s.at(ni, nj)] == Approx(block_se(vals, 1)).epsilon(1e-12));
    // The default splits each block into its divergence-free part and its storage: se =
    // sd(free) / sqrt 4 + sd(storage) / 4, by hand from the per-block parts.
    {
        const DivergenceFree split(f.grid);
        std::vector<double> free, store;
        for (std::size_t b = 0; b < 4; ++b) {
            FaceFluxes one = f;
            one.blocks = 0;
            split.apply(f.block_fx.data() + b * f.nfx(), f.block_fy.data() + b * f.nfy(),
                        one.fx.data(), one.fy.data());
            free.push_back(stream_from_faces(one).psi[s.at(ni, nj)]);
            store.push_back(vals[b] - free.back());
        }
        const std::vector<double> tel = psi_block_se(f, 1, &groups);
        CHECK(tel[s.at(ni, nj)] ==
              Approx(block_se(free, 1) + block_se(store, 1) * 2 / 4).epsilon(1e-9));
    }
    // Two blocks of 10: merge = 2 gives two groups.
    CHECK(std::isfinite(psi_block_se(f, 2, &groups)[s.at(ni, nj)]));
    CHECK(groups == 2);
    CHECK(std::isnan(psi_block_se(f, 3, &groups)[s.at(ni, nj)])); // one group of 3, one left
}

TEST_CASE("stream: block se, blocking curve and seed pooling against hand values",
          "[stream][closure]") {
    // Blocks 1, 3, 2, 6: se = sd / sqrt(4) with mean 3, sd^2 = (4 + 0 + 1 + 9) / 3.
    CHECK(block_se({1, 3, 2, 6}, 1) == Approx(std::sqrt(14.0 / 3.0 / 4.0)).epsilon(1e-15));
    // Merged pairs: 2, 4 -> mean 3, sd^2 = 2, se = 1.
    CHECK(block_se({1, 3, 2, 6}, 2) == Approx(1.0).epsilon(1e-15));
    CHECK(std::isnan(block_se({1, 3, 2, 6}, 4)));
    const auto curve = blocking_curve(std::vector<double>(16, 1.0), 4);
    REQUIRE(curve.size() == 3); // merge 1, 2, 4 (16 / 8 = 2 < 4 groups)
    CHECK(curve.back().first == 4);
    CHECK(curve.back().second == 0.0);
    // Three seeds psi_k = P + c_k with c = -1, 0, 4: mean P + 1, se = sd(c) / sqrt(3).
    const Grid g{4, 3, 1.0};
    std::vector<StreamFunction> runs(3);
    const double c[3] = {-1, 0, 4};
    for (int k = 0; k < 3; ++k) {
        runs[static_cast<std::size_t>(k)].grid = g;
        runs[static_cast<std::size_t>(k)].psi.assign(20, 0.0);
        for (std::size_t q = 0; q < 20; ++q)
            runs[static_cast<std::size_t>(k)].psi[q] = 0.5 * static_cast<double>(q) + c[k];
    }
    const SeedPsi sp = pool_seed_psi({&runs[0], &runs[1], &runs[2]});
    CHECK(sp.seeds == 3);
    const double sd = std::sqrt((4.0 + 1.0 + 9.0) / 2.0);
    for (std::size_t q = 0; q < 20; ++q) {
        CHECK(sp.mean[q] == Approx(0.5 * static_cast<double>(q) + 1.0).margin(1e-14));
        CHECK(sp.se[q] == Approx(sd / std::sqrt(3.0)).epsilon(1e-14));
    }
    StreamFunction other;
    other.grid = Grid{5, 3, 1.0};
    other.psi.assign(24, 0.0);
    CHECK_THROWS_AS(pool_seed_psi({&runs[0], &other}), std::invalid_argument);
}

TEST_CASE("stream: the projection fallback converges to the analytic psi at second order",
          "[stream][closure]") {
    // Cell-centred j = curl of P (P = 0 on the boundary) sampled at the cell centres; the face
    // estimate (mean of the two cells) and the 5-point projection are both second order in the
    // cell, so halving the cell divides the max error by about 4 (3 allows for the O(h^3)
    // terms at these resolutions), and at 40 x 30 cells the error is a small fraction of max P.
    const double W = 40, H = 30, A = 2.0;
    auto err_at = [&](int nx) {
        const Grid g{nx, nx * 3 / 4, W / nx};
        Field f;
        f.allocate(g);
        const double pi = std::numbers::pi;
        for (int iy = 0; iy < g.ny; ++iy)
            for (int ix = 0; ix < g.nx; ++ix) {
                const double x = g.x(ix), y = g.y(iy);
                f.jx[g.at(ix, iy)] = A * pi / H * std::sin(pi * x / W) * std::cos(pi * y / H);
                f.jy[g.at(ix, iy)] = -A * pi / W * std::cos(pi * x / W) * std::sin(pi * y / H);
            }
        const StreamFunction s = stream_projection(f);
        CHECK_FALSE(s.exact);
        double e = 0;
        for (int j = 0; j <= g.ny; ++j)
            for (int i = 0; i <= g.nx; ++i)
                e = std::max(e, std::abs(s.psi[s.at(i, j)] - A * std::sin(pi * i * g.cell / W) *
                                                                 std::sin(pi * j * g.cell / H)));
        return e;
    };
    const double e1 = err_at(20), e2 = err_at(40);
    INFO("errors " << e1 << ", " << e2);
    CHECK(e1 / e2 > 3.0);
    CHECK(e2 < 0.01 * A);
    // A field with face fluxes uses them (stream_of), one without the projection.
    Field f;
    f.allocate(Grid{4, 4, 1.0});
    CHECK(stream_of(f).method.find("projection") != std::string::npos);
    f.faces =
        std::make_shared<FaceFluxes>(faces_from_psi(f.grid, [](double, double) { return 0.0; }));
    CHECK(stream_of(f).method == "face fluxes");
}

TEST_CASE("stream: re-binning and pooling keep face fluxes exact", "[stream][closure]") {
    // Re-binning sums fine faces along coarse faces: psi of the coarse field equals the fine psi
    // at the coarse nodes (the same partial sums, regrouped: round-off only).
    const Grid g{12, 9, 1.0};
    auto P = [](double x, double y) {
        return std::sin(0.3 * x) * std::sin(0.4 * y) + 0.01 * x * y;
    };
    Field f;
    f.allocate(g);
    std::fill(f.samples.begin(), f.samples.end(), 1.0);
    std::fill(f.phi.begin(), f.phi.end(), 0.5);
    f.faces = std::make_shared<FaceFluxes>(faces_from_psi(g, P));
    const Field r = rebin(f, 3);
    REQUIRE(r.faces);
    const StreamFunction fine = stream_from_faces(*f.faces), coarse = stream_from_faces(*r.faces);
    for (int j = 0; j <= 3; ++j)
        for (int i = 0; i <= 4; ++i)
            CHECK(std::abs(coarse.psi[coarse.at(i, j)] - fine.psi[fine.at(3 * i, 3 * j)]) < 1e-13);
    CHECK(r.faces->mass_start[0] == 9.0);
    // Pooling two fields averages their faces: psi of the pool is the mean psi.
    Field h = f;
    h.faces = std::make_shared<FaceFluxes>(
        faces_from_psi(g, [&](double x, double y) { return 3 * P(x, y); }));
    const Field pooled = pool({&f, &h});
    REQUIRE(pooled.faces);
    const StreamFunction ps = stream_from_faces(*pooled.faces);
    CHECK(max_abs_diff(ps.psi, [&] {
              std::vector<double> v = fine.psi;
              for (double& x : v)
                  x *= 2;
              return v;
          }()) < 1e-13);
}

TEST_CASE("stream: wall-gap cells are the wall columns the bed leaves", "[stream][closure]") {
    const Grid g{10, 4, 2.0};
    Field f;
    f.allocate(g);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix)
            f.phi[g.at(ix, iy)] = iy < 3 ? 0.8 : 0.0; // bed in rows 0..2
    f.phi[g.at(0, 1)] = 0.5;                          // left wall gap in row 1 (0.5 < 0.8 * 0.8)
    f.phi[g.at(9, 2)] = 0.7;                          // right column dense enough: not a gap
    const std::vector<int> gap = wall_gap_cells(f);
    int count = 0;
    for (const int v : gap)
        count += v;
    CHECK(count == 1);
    CHECK(gap[g.at(0, 1)] == 1);
    CHECK(gap[g.at(0, 3)] == 0); // above the bed: the reference cell is empty
}

TEST_CASE("stream: a short real run closes within its storage bound, block means reproduce "
          "its standard errors",
          "[stream][closure]") {
    // small.yaml, 1 transient and 4 averaged cycles (blocks of 1 cycle). The walls and the bottom
    // carry no flux (grain centres stay a radius inside the lines x = 0, x = W, y = 0), so psi
    // vanishes on the whole right wall exactly (it is reached through those faces alone). The
    // top line y = 40 cm does carry flux (thrown grains cross it; a net crossing stays when a
    // grain is above it at the last snapshot). On the top, the residual is then the top
    // flux's part plus the storage term: residual <= boundary_flux + storage + defect, the defect
    // being round-off (face totals of 8 intervals x 150 grains of < 20 g: eps * 2.4e4 g per
    // face, <= 36 faces per route: < 3e-10 g per interval).
    gs::analysis::test::ScratchDir dir("gs_stream_closure");
    gs::engine::Scene s =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 4;
    s.output.block_cycles = 1;
    s.integrator.dt = 1e-5;
    fs::create_directories(dir.path() / "runs" / "a");
    gs::engine::RunOptions o;
    o.out_file = (dir.path() / "runs" / "a" / "run.h5").string();
    o.provenance = {{"sweep", "closure"}, {"run_id", "a"}};
    gs::engine::run_scene(s, o);
    const Discovery d = discover_runs(dir.path().string());
    REQUIRE(d.used.size() == 1);
    const Field f = load_binned_field(d.used.front());
    REQUIRE(f.faces);
    const FaceFluxes& ff = *f.faces;
    CHECK(ff.intervals == 4 * s.schedule.snapshots_per_cycle);
    REQUIRE(ff.blocks == 4);
    const StreamFunction sf = stream_from_faces(ff);
    INFO("residual " << sf.residual << ", storage " << sf.storage << ", boundary "
                     << sf.boundary_flux << ", defect " << sf.defect);
    for (int iy = 0; iy < f.grid.ny; ++iy) {
        CHECK(ff.fx[ff.at_x(0, iy)] == 0.0);
        CHECK(ff.fx[ff.at_x(f.grid.nx, iy)] == 0.0);
    }
    for (int ix = 0; ix < f.grid.nx; ++ix)
        CHECK(ff.fy[ff.at_y(ix, 0)] == 0.0);
    for (int j = 0; j <= f.grid.ny; ++j)
        CHECK(sf.psi[sf.at(f.grid.nx, j)] == 0.0);
    CHECK(sf.defect < 3e-10);
    CHECK(sf.residual <= sf.boundary_flux + sf.storage + sf.defect);
    // Every cell's balance: net outflow = storage term.
    for (int iy = 0; iy < f.grid.ny; ++iy)
        for (int ix = 0; ix < f.grid.nx; ++ix)
            CHECK(std::abs(ff.divergence(ix, iy) - ff.storage(ix, iy)) < 1e-11);
    // The stored block means of ux reproduce ux_se (the same formula: to round-off).
    const std::size_t nc = f.grid.size();
    int compared = 0;
    for (std::size_t c = 0; c < nc; ++c) {
        double sum = 0, sum2 = 0, k = 0;
        for (std::size_t b = 0; b < ff.blocks; ++b)
            if (ff.block_samples[b * nc + c] > 0) {
                const double u = ff.block_ux[b * nc + c];
                sum += u;
                sum2 += u * u;
                k += 1;
            }
        CHECK(k == f.blocks[c]);
        if (k < 2) continue;
        const double se = std::sqrt(std::max(0.0, (sum2 - sum * sum / k) / (k - 1)) / k);
        CHECK(std::abs(se - f.ux_se[c]) <= 1e-12 * std::max(1e-3, f.ux_se[c]));
        ++compared;
    }
    CHECK(compared > 50);
}

TEST_CASE("stream: the divergence-free split and the telescoping storage of blocks",
          "[stream][closure]") {
    // A 12 x 8 grid of unit cells. (1) A divergence-free flux (from a node stream function) is
    // left unchanged; (2) a gradient flux (grad phi with no flux through the boundary) is
    // removed entirely; (3) the split of any flux has zero divergence in every cell (round-off).
    const Grid g{12, 8, 1.0};
    auto P = [](double x, double y) { return std::sin(0.3 * x) * std::sin(0.4 * y) * x * y; };
    const FaceFluxes rot = faces_from_psi(g, P);
    gs::engine::Rng rng(31);
    std::vector<double> phi(g.size());
    for (double& v : phi)
        v = rng.uniform(-1.0, 1.0);
    FaceFluxes grad = rot;
    std::fill(grad.fx.begin(), grad.fx.end(), 0.0);
    std::fill(grad.fy.begin(), grad.fy.end(), 0.0);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int i = 1; i < g.nx; ++i)
            grad.fx[grad.at_x(i, iy)] = phi[g.at(i, iy)] - phi[g.at(i - 1, iy)];
    for (int j = 1; j < g.ny; ++j)
        for (int ix = 0; ix < g.nx; ++ix)
            grad.fy[grad.at_y(ix, j)] = phi[g.at(ix, j)] - phi[g.at(ix, j - 1)];
    const DivergenceFree split(g);
    std::vector<double> ox(rot.nfx()), oy(rot.nfy());
    split.apply(rot.fx.data(), rot.fy.data(), ox.data(), oy.data());
    CHECK(max_abs_diff(ox, rot.fx) < 1e-12);
    CHECK(max_abs_diff(oy, rot.fy) < 1e-12);
    split.apply(grad.fx.data(), grad.fy.data(), ox.data(), oy.data());
    CHECK(max_abs_diff(ox, std::vector<double>(ox.size(), 0.0)) < 1e-12);
    CHECK(max_abs_diff(oy, std::vector<double>(oy.size(), 0.0)) < 1e-12);
    FaceFluxes sum = rot, out = rot;
    for (std::size_t k = 0; k < sum.fx.size(); ++k)
        sum.fx[k] += grad.fx[k];
    for (std::size_t k = 0; k < sum.fy.size(); ++k)
        sum.fy[k] += grad.fy[k];
    split.apply(sum.fx.data(), sum.fy.data(), out.fx.data(), out.fy.data());
    double div = 0;
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix)
            div = std::max(div, std::abs(out.divergence(ix, iy)));
    CHECK(div < 1e-12);

    // Blocks of a steady flow whose only fluctuation is storage that telescopes: block b adds the
    // gradient of (phi_{b-1} - phi_b), so the mean over B blocks holds only (phi_0 - phi_B) / B.
    // The plain block se is sd_b / sqrt B; the split's is sd_b / B (the divergence-free parts are
    // all equal): their ratio is 1 / sqrt B.
    const std::size_t B = 6;
    std::vector<std::vector<double>> pot(B + 1, std::vector<double>(g.size()));
    for (auto& p : pot)
        for (double& v : p)
            v = rng.uniform(-1.0, 1.0);
    FaceFluxes f = rot;
    f.blocks = B;
    f.block_intervals = 1;
    for (std::size_t b = 0; b < B; ++b) {
        std::vector<double> bx = rot.fx, by = rot.fy;
        auto d = [&](int ix, int iy) { return pot[b][g.at(ix, iy)] - pot[b + 1][g.at(ix, iy)]; };
        for (int iy = 0; iy < g.ny; ++iy)
            for (int i = 1; i < g.nx; ++i)
                bx[f.at_x(i, iy)] += d(i, iy) - d(i - 1, iy);
        for (int j = 1; j < g.ny; ++j)
            for (int ix = 0; ix < g.nx; ++ix)
                by[f.at_y(ix, j)] += d(ix, j) - d(ix, j - 1);
        f.block_fx.insert(f.block_fx.end(), bx.begin(), bx.end());
        f.block_fy.insert(f.block_fy.end(), by.begin(), by.end());
    }
    const std::vector<double> plain = psi_block_se(f, 1, nullptr, BlockError::plain);
    const std::vector<double> tel = psi_block_se(f, 1);
    const std::size_t n = static_cast<std::size_t>(4 * (g.nx + 1) + 5); // node (5, 4)
    REQUIRE(plain[n] > 0);
    CHECK(tel[n] == Approx(plain[n] / std::sqrt(6.0)).epsilon(1e-9));
}

TEST_CASE("stream: the folded psi's block error sees fluctuations common to both halves",
          "[stream][closure]") {
    // Blocks of a mirror-antisymmetric roll pair (kept by the fold) plus a whole-box cell whose
    // strength fluctuates from block to block; the whole-box cell is mirror-symmetric, so the
    // fold removes it: the folded psi is the same in every block, its se 0, while the two mirror
    // nodes' own se combined as independent (the former rule) is not.
    const Grid g{20, 10, 1.0};
    const double L = 20, H = 10, pi = std::numbers::pi;
    const std::size_t B = 5;
    FaceFluxes f;
    for (std::size_t b = 0; b < B; ++b) {
        const double c = 1.0 + 0.5 * static_cast<double>(b % 3);
        const FaceFluxes one = faces_from_psi(g, [&](double x, double y) {
            return std::sin(2 * pi * x / L) * std::sin(pi * y / H) +
                   c * std::sin(pi * x / L) * std::sin(pi * y / H);
        });
        if (b == 0) f = one;
        f.block_fx.insert(f.block_fx.end(), one.fx.begin(), one.fx.end());
        f.block_fy.insert(f.block_fy.end(), one.fy.begin(), one.fy.end());
    }
    f.blocks = B;
    f.block_intervals = 1;
    const StreamFunction s = stream_from_faces(f);
    REQUIRE(s.psi_fold_se.size() == s.psi.size());
    const std::size_t n = s.at(5, 5), r = s.at(15, 5);
    CHECK(s.psi_se[n] > 0.1);
    CHECK(s.psi_fold_se[n] < 1e-12);
    CHECK(0.5 * std::hypot(s.psi_se[n], s.psi_se[r]) > 0.05);
    CHECK(s.psi_fold_se[s.at(10, 5)] == 0.0); // the mirror plane: the fold is identically 0
}
