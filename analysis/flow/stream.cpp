// Stream function of the mass flux and its circulation cells (see stream.hpp).
#include "analysis/flow/stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <Eigen/Sparse>

namespace gs::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::size_t node_count(const Grid& g) {
    return static_cast<std::size_t>(g.nx + 1) * static_cast<std::size_t>(g.ny + 1);
}

// psi at the nodes from one layout of face fluxes (fx [ny][nx + 1], fy [ny + 1][nx]).
void integrate(const Grid& g, const double* fx, const double* fy, double* psi) {
    const auto nx = static_cast<std::size_t>(g.nx), ny = static_cast<std::size_t>(g.ny);
    auto at = [&](std::size_t i, std::size_t j) { return j * (nx + 1) + i; };
    psi[at(0, 0)] = 0;
    for (std::size_t i = 0; i < nx; ++i)
        psi[at(i + 1, 0)] = psi[at(i, 0)] - fy[i];
    for (std::size_t i = 0; i <= nx; ++i)
        for (std::size_t j = 0; j < ny; ++j)
            psi[at(i, j + 1)] = psi[at(i, j)] + fx[j * (nx + 1) + i];
}

// Means of `merge` consecutive values (a trailing incomplete group left out).
std::vector<double> merged(const std::vector<double>& v, int merge) {
    std::vector<double> out;
    const auto m = static_cast<std::size_t>(std::max(1, merge));
    for (std::size_t b = 0; b + m <= v.size(); b += m) {
        double s = 0;
        for (std::size_t k = 0; k < m; ++k)
            s += v[b + k];
        out.push_back(s / static_cast<double>(m));
    }
    return out;
}

} // namespace

struct DivergenceFree::Impl {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    bool ok = false;
};

DivergenceFree::DivergenceFree(const Grid& g)
    : g_(g)
    , impl_(new Impl) {
    // Unknowns: phi at the cells 1 .. n - 1 (cell 0 pinned at 0); the matrix is minus the
    // Neumann Laplacian, symmetric positive definite once one cell is pinned.
    const int nx = g.nx, ny = g.ny, n = nx * ny;
    if (n < 2) return;
    std::vector<Eigen::Triplet<double>> trip;
    auto id = [&](int ix, int iy) { return iy * nx + ix - 1; };
    for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
            const int a = id(ix, iy);
            if (a < 0) continue;
            const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
            double diag = 0;
            for (const auto& d : nb) {
                const int jx = ix + d[0], jy = iy + d[1];
                if (jx < 0 || jx >= nx || jy < 0 || jy >= ny) continue;
                diag += 1;
                const int b = id(jx, jy);
                if (b >= 0) trip.emplace_back(a, b, -1.0);
            }
            trip.emplace_back(a, a, diag);
        }
    Eigen::SparseMatrix<double> A(n - 1, n - 1);
    A.setFromTriplets(trip.begin(), trip.end());
    impl_->solver.compute(A);
    impl_->ok = impl_->solver.info() == Eigen::Success;
}

DivergenceFree::~DivergenceFree() = default;

void DivergenceFree::apply(const double* fx, const double* fy, double* fx_out,
                           double* fy_out) const {
    const int nx = g_.nx, ny = g_.ny, n = nx * ny;
    const auto ax = [&](int i, int iy) { return static_cast<std::size_t>(iy * (nx + 1) + i); };
    const auto ay = [&](int ix, int j) { return static_cast<std::size_t>(j * nx + ix); };
    std::copy(fx, fx + static_cast<std::size_t>((nx + 1) * ny), fx_out);
    std::copy(fy, fy + static_cast<std::size_t>(nx * (ny + 1)), fy_out);
    if (!impl_->ok || n < 2) return;
    // -L phi = -div: the gradient flux through an interior face is phi(right) - phi(left), so
    // its divergence in a cell is the Laplacian of phi there.
    Eigen::VectorXd rhs(n - 1);
    for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
            const int a = iy * nx + ix - 1;
            if (a < 0) continue;
            rhs(a) = -(fx[ax(ix + 1, iy)] - fx[ax(ix, iy)] + fy[ay(ix, iy + 1)] - fy[ay(ix, iy)]);
        }
    const Eigen::VectorXd x = impl_->solver.solve(rhs);
    auto phi = [&](int ix, int iy) { return iy * nx + ix == 0 ? 0.0 : x(iy * nx + ix - 1); };
    for (int iy = 0; iy < ny; ++iy)
        for (int i = 1; i < nx; ++i)
            fx_out[ax(i, iy)] -= phi(i, iy) - phi(i - 1, iy);
    for (int j = 1; j < ny; ++j)
        for (int ix = 0; ix < nx; ++ix)
            fy_out[ay(ix, j)] -= phi(ix, j) - phi(ix, j - 1);
}

StreamFunction stream_from_faces(const FaceFluxes& f, int merge_blocks, BlockError rule) {
    const Grid& g = f.grid;
    StreamFunction s;
    s.grid = g;
    s.exact = true;
    s.method = "face fluxes";
    s.psi.assign(node_count(g), 0.0);
    integrate(g, f.fx.data(), f.fy.data(), s.psi.data());
    // Closure. Right wall: psi(nx, j) is reached along the bottom and up the right wall, through
    // boundary faces only, so it is all boundary flux.
    for (int j = 0; j <= g.ny; ++j) {
        const double v = std::abs(s.psi[s.at(g.nx, j)]);
        s.residual = std::max(s.residual, v);
        s.boundary_flux = std::max(s.boundary_flux, v);
    }
    // Top: psi(i, ny) was reached up the vertical line i. Up the left wall and along the top it
    // is b(i) = sum fx(0, .) - sum_{i' < i} fy(i', ny), and the two routes differ by the net
    // outflow of the cells between them: sum over the columns i' < i of the storage term
    // (the discrete divergence theorem on the cells left of line i).
    double b = 0;
    for (int iy = 0; iy < g.ny; ++iy)
        b += f.fx[f.at_x(0, iy)];
    double st = 0;
    for (int i = 0; i <= g.nx; ++i) {
        if (i > 0) {
            b -= f.fy[f.at_y(i - 1, g.ny)];
            for (int iy = 0; iy < g.ny; ++iy)
                st += f.storage(i - 1, iy);
        }
        const double p = s.psi[s.at(i, g.ny)];
        s.residual = std::max(s.residual, std::abs(p));
        s.boundary_flux = std::max(s.boundary_flux, std::abs(b));
        s.storage = std::max(s.storage, std::abs(st));
        s.defect = std::max(s.defect, std::abs(p - b - st));
    }
    std::size_t groups = 0;
    s.psi_se = psi_block_se(f, merge_blocks, &groups, rule, &s.psi_fold_se);
    s.se_blocks = groups >= 2 ? groups : 0;
    return s;
}

std::vector<double> psi_block_se(const FaceFluxes& f, int merge, std::size_t* groups,
                                 BlockError rule, std::vector<double>* fold_se) {
    const Grid& g = f.grid;
    const std::size_t nn = node_count(g);
    const auto m = static_cast<std::size_t>(std::max(1, merge));
    const std::size_t ng = f.blocks / m;
    if (groups) *groups = ng;
    std::vector<double> se(nn, nan);
    if (fold_se) fold_se->assign(nn, nan);
    if (ng < 2 || f.block_fx.size() < f.blocks * f.nfx() || f.block_fy.size() < f.blocks * f.nfy())
        return se;
    const bool split = rule == BlockError::storage_telescoped;
    // psi of each group, and (split) of its divergence-free part.
    std::vector<double> psi(ng * nn, 0.0), free(split ? ng * nn : 0, 0.0), one(nn);
    std::vector<double> fx(split ? f.nfx() : 0), fy(split ? f.nfy() : 0);
    const std::unique_ptr<DivergenceFree> df =
        split ? std::make_unique<DivergenceFree>(g) : nullptr;
    for (std::size_t b = 0; b < ng * m; ++b) {
        const double* bx = f.block_fx.data() + b * f.nfx();
        const double* by = f.block_fy.data() + b * f.nfy();
        integrate(g, bx, by, one.data());
        double* dst = psi.data() + (b / m) * nn;
        for (std::size_t n = 0; n < nn; ++n)
            dst[n] += one[n] / static_cast<double>(m);
        if (!split) continue;
        df->apply(bx, by, fx.data(), fy.data());
        integrate(g, fx.data(), fy.data(), one.data());
        double* dst_free = free.data() + (b / m) * nn;
        for (std::size_t n = 0; n < nn; ++n)
            dst_free[n] += one[n] / static_cast<double>(m);
    }
    const double k = static_cast<double>(ng);
    // sd over the groups of v(n) - minus(n) (minus optional), or of the fold 0.5 (v(n) - v(r)) of
    // node n with its mirror r.
    auto sd = [&](const std::vector<double>& v, std::size_t n, const std::vector<double>* minus,
                  std::size_t r) {
        auto val = [&](std::size_t q, std::size_t c) {
            return v[q * nn + c] - (minus ? (*minus)[q * nn + c] : 0.0);
        };
        auto x = [&](std::size_t q) { return r == n ? val(q, n) : 0.5 * (val(q, n) - val(q, r)); };
        double mean = 0;
        for (std::size_t q = 0; q < ng; ++q)
            mean += x(q) / k;
        double ss = 0;
        for (std::size_t q = 0; q < ng; ++q)
            ss += (x(q) - mean) * (x(q) - mean);
        return std::sqrt(ss / (k - 1));
    };
    auto se_at = [&](std::size_t n, std::size_t r) {
        return split ? sd(free, n, nullptr, r) / std::sqrt(k) + sd(psi, n, &free, r) / k
                     : sd(psi, n, nullptr, r) / std::sqrt(k);
    };
    const auto nx1 = static_cast<std::size_t>(g.nx) + 1;
    for (std::size_t n = 0; n < nn; ++n) {
        se[n] = se_at(n, n);
        if (fold_se) {
            const std::size_t i = n % nx1, j = n / nx1;
            (*fold_se)[n] = i == nx1 - 1 - i ? 0.0 : se_at(n, j * nx1 + (nx1 - 1 - i));
        }
    }
    return se;
}

double block_se(const std::vector<double>& blocks, int merge) {
    const std::vector<double> v = merged(blocks, merge);
    if (v.size() < 2) return nan;
    const double k = static_cast<double>(v.size());
    double mean = 0;
    for (const double x : v)
        mean += x / k;
    double ss = 0;
    for (const double x : v)
        ss += (x - mean) * (x - mean);
    return std::sqrt(ss / (k - 1) / k);
}

std::vector<std::pair<int, double>> blocking_curve(const std::vector<double>& blocks,
                                                   int min_groups) {
    std::vector<std::pair<int, double>> c;
    const auto mg = static_cast<std::size_t>(std::max(2, min_groups));
    for (int m = 1; blocks.size() / static_cast<std::size_t>(m) >= mg; m *= 2)
        c.emplace_back(m, block_se(blocks, m));
    return c;
}

StreamFunction stream_projection(const Field& f) {
    const Grid& g = f.grid;
    StreamFunction s;
    s.grid = g;
    s.method = "projection of the binned flux (approximate)";
    s.psi.assign(node_count(g), 0.0);
    s.psi_se.assign(node_count(g), nan);
    const int nx = g.nx, ny = g.ny;
    if (nx < 2 || ny < 2) return s;
    auto j_of = [&](const std::vector<double>& v, int ix, int iy) {
        const double x = v[g.at(ix, iy)];
        return std::isfinite(x) ? x : 0.0;
    };
    // Unknowns: the interior nodes (1..nx-1) x (1..ny-1).
    const int ni = nx - 1;
    auto unknown = [&](int i, int j) -> int {
        return i > 0 && i < nx && j > 0 && j < ny ? (j - 1) * ni + (i - 1) : -1;
    };
    const int nu = ni * (ny - 1);
    std::vector<Eigen::Triplet<double>> trip;
    std::vector<double> target;
    int row = 0;
    // One row per face with an interior node: (psi(a) - psi(b)) - F.
    auto face = [&](int ia, int ja, int ib, int jb, double flux) {
        const int a = unknown(ia, ja), b = unknown(ib, jb);
        if (a < 0 && b < 0) return;
        if (a >= 0) trip.emplace_back(row, a, 1.0);
        if (b >= 0) trip.emplace_back(row, b, -1.0);
        target.push_back(flux);
        ++row;
    };
    for (int iy = 0; iy < ny; ++iy)
        for (int i = 1; i < nx; ++i) // vertical faces: F = psi(i, iy + 1) - psi(i, iy)
            face(i, iy + 1, i, iy, 0.5 * g.cell * (j_of(f.jx, i - 1, iy) + j_of(f.jx, i, iy)));
    for (int j = 1; j < ny; ++j)
        for (int ix = 0; ix < nx; ++ix) // horizontal faces: F = psi(ix, j) - psi(ix + 1, j)
            face(ix, j, ix + 1, j, 0.5 * g.cell * (j_of(f.jy, ix, j - 1) + j_of(f.jy, ix, j)));
    Eigen::SparseMatrix<double> D(row, nu);
    D.setFromTriplets(trip.begin(), trip.end());
    const Eigen::Map<const Eigen::VectorXd> t(target.data(), row);
    const Eigen::SparseMatrix<double> A = D.transpose() * D;
    const Eigen::VectorXd rhs = D.transpose() * t;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) return s; // cannot happen: A is the Dirichlet Laplacian
    const Eigen::VectorXd x = solver.solve(rhs);
    for (int j = 1; j < ny; ++j)
        for (int i = 1; i < nx; ++i)
            s.psi[s.at(i, j)] = x(unknown(i, j));
    return s;
}

StreamFunction stream_of(const Field& f) {
    return f.faces ? stream_from_faces(*f.faces) : stream_projection(f);
}

SeedPsi pool_seed_psi(const std::vector<const StreamFunction*>& runs) {
    if (runs.empty()) throw std::invalid_argument("pool_seed_psi: no runs");
    const Grid g = runs.front()->grid;
    for (const StreamFunction* r : runs)
        if (r->grid.nx != g.nx || r->grid.ny != g.ny || r->psi.size() != node_count(g))
            throw std::invalid_argument("pool_seed_psi: runs on different grids");
    SeedPsi p;
    p.grid = g;
    p.seeds = static_cast<int>(runs.size());
    const std::size_t nn = node_count(g);
    p.mean.assign(nn, 0.0);
    p.se.assign(nn, nan);
    const double k = static_cast<double>(runs.size());
    for (std::size_t n = 0; n < nn; ++n) {
        double m = 0;
        for (const StreamFunction* r : runs)
            m += r->psi[n] / k;
        p.mean[n] = m;
        if (runs.size() < 2) continue;
        double ss = 0;
        for (const StreamFunction* r : runs)
            ss += (r->psi[n] - m) * (r->psi[n] - m);
        p.se[n] = std::sqrt(ss / (k - 1) / k);
    }
    return p;
}

std::vector<double> cell_centred(const Grid& g, const std::vector<double>& v) {
    std::vector<double> c(g.size(), nan);
    if (v.size() != node_count(g)) return c;
    const auto w = static_cast<std::size_t>(g.nx + 1);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix) {
            const std::size_t n = static_cast<std::size_t>(iy) * w + static_cast<std::size_t>(ix);
            c[g.at(ix, iy)] = 0.25 * (v[n] + v[n + 1] + v[n + w] + v[n + w + 1]);
        }
    return c;
}

std::vector<int> wall_gap_cells(const Field& f, double ratio, int ref_offset, double min_phi) {
    const Grid& g = f.grid;
    std::vector<int> gap(g.size(), 0);
    if (g.nx < 2 * ref_offset + 2) return gap;
    for (int iy = 0; iy < g.ny; ++iy)
        for (const auto& [ix, ref] :
             {std::pair{0, ref_offset}, std::pair{g.nx - 1, g.nx - 1 - ref_offset}}) {
            const double pr = f.phi[g.at(ref, iy)], pc = f.phi[g.at(ix, iy)];
            if (std::isfinite(pr) && pr >= min_phi && !(pc >= ratio * pr)) gap[g.at(ix, iy)] = 1;
        }
    return gap;
}

std::vector<double> face_ux(const FaceFluxes& f) {
    const Grid& g = f.grid;
    std::vector<double> u(g.size(), nan);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix) {
            const double m = f.mass_mean[g.at(ix, iy)];
            if (!(m > 0)) continue;
            // j_x = mean face flux / face length; mass per area = m / cell^2; u = j_x / that.
            u[g.at(ix, iy)] = 0.5 * (f.fx[f.at_x(ix, iy)] + f.fx[f.at_x(ix + 1, iy)]) * g.cell / m;
        }
    return u;
}

std::vector<double> stream_function(const Field& f) {
    const Grid& g = f.grid;
    std::vector<double> psi(g.size(), 0.0);
    for (int ix = 0; ix < g.nx; ++ix) {
        double acc = 0;
        for (int iy = 0; iy < g.ny; ++iy) {
            const double j = f.jx[g.at(ix, iy)];
            const double jd = std::isfinite(j) ? j * g.cell : 0.0;
            psi[g.at(ix, iy)] = acc + 0.5 * jd;
            acc += jd;
        }
    }
    return psi;
}

Pattern stream_pattern(const Field& f, double surface, const PatternSpec& spec) {
    const Grid& g = f.grid;
    Pattern p;
    p.psi = stream_function(f);
    p.half = Grid{g.nx / 2, g.ny, g.cell};
    const Grid& h = p.half;
    // Variance of psi from the flux errors (rows independent), per column.
    std::vector<double> var(g.size(), 0.0);
    for (int ix = 0; ix < g.nx; ++ix) {
        double acc = 0;
        for (int iy = 0; iy < g.ny; ++iy) {
            const double e = f.jx_se[g.at(ix, iy)];
            const double ed = std::isfinite(e) ? e * g.cell : 0.0;
            var[g.at(ix, iy)] = acc + 0.25 * ed * ed;
            acc += ed * ed;
        }
    }
    std::vector<double> raw(h.size()), se(h.size());
    for (int iy = 0; iy < h.ny; ++iy)
        for (int ix = 0; ix < h.nx; ++ix) {
            const std::size_t l = g.at(ix, iy), r = g.at(g.nx - 1 - ix, iy);
            raw[h.at(ix, iy)] = 0.5 * (p.psi[l] - p.psi[r]);
            se[h.at(ix, iy)] = 0.5 * std::sqrt(var[l] + var[r]);
        }
    p.psi_fold_se = se;
    if (spec.smooth && h.nx >= 1) {
        p.psi_fold.assign(h.size(), 0.0);
        const double wk[3] = {1, 2, 1};
        for (int iy = 0; iy < h.ny; ++iy)
            for (int ix = 0; ix < h.nx; ++ix) {
                double s = 0, w = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int jx = std::clamp(ix + dx, 0, h.nx - 1);
                        const int jy = std::clamp(iy + dy, 0, h.ny - 1);
                        const double a = wk[dx + 1] * wk[dy + 1];
                        s += a * raw[h.at(jx, jy)];
                        w += a;
                    }
                p.psi_fold[h.at(ix, iy)] = s / w;
            }
    } else {
        p.psi_fold = raw;
    }

    // Cells inside the bed.
    auto inside = [&](int ix, int iy) {
        return ix >= 0 && ix < h.nx && iy >= 0 && iy < h.ny && h.y(iy) > spec.bottom &&
               h.y(iy) < surface;
    };
    double mx = 0;
    for (int iy = 0; iy < h.ny; ++iy)
        for (int ix = 0; ix < h.nx; ++ix)
            if (inside(ix, iy)) {
                const double v = p.psi_fold[h.at(ix, iy)];
                p.ccw_max = std::max(p.ccw_max, v);
                p.cw_max = std::max(p.cw_max, -v);
                mx = std::max(mx, std::abs(v));
            }
    p.threshold = spec.rel_threshold * mx;

    // Connected regions (4-neighbour) of significant cells of one sign.
    std::vector<int> label(h.size(), 0);
    for (int iy = 0; iy < h.ny; ++iy)
        for (int ix = 0; ix < h.nx; ++ix) {
            if (!inside(ix, iy) || label[h.at(ix, iy)] != 0) continue;
            auto sig = [&](int jx, int jy) {
                const double v = p.psi_fold[h.at(jx, jy)];
                const double t = std::max(spec.significance * se[h.at(jx, jy)], p.threshold);
                return std::abs(v) > t && std::abs(v) > 0 ? (v > 0 ? 1 : -1) : 0;
            };
            const int s0 = sig(ix, iy);
            if (s0 == 0) continue;
            Roll roll;
            roll.sign = s0;
            std::vector<std::pair<int, int>> stack{{ix, iy}};
            label[h.at(ix, iy)] = 1;
            while (!stack.empty()) {
                const auto [cx, cy] = stack.back();
                stack.pop_back();
                ++roll.cells;
                const double v = p.psi_fold[h.at(cx, cy)];
                if (std::abs(v) > std::abs(roll.psi)) {
                    roll.psi = v;
                    roll.x = h.x(cx);
                    roll.y = h.y(cy);
                }
                const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
                for (const auto& d : nb) {
                    const int nx = cx + d[0], ny = cy + d[1];
                    if (!inside(nx, ny) || label[h.at(nx, ny)] != 0) continue;
                    if (sig(nx, ny) != s0) continue;
                    label[h.at(nx, ny)] = 1;
                    stack.emplace_back(nx, ny);
                }
            }
            if (roll.cells >= spec.min_cells) p.rolls.push_back(roll);
        }
    std::sort(p.rolls.begin(), p.rolls.end(),
              [](const Roll& a, const Roll& b) { return std::abs(a.psi) > std::abs(b.psi); });

    const Roll* top_ccw = nullptr;
    const Roll* top_cw = nullptr;
    for (const Roll& r : p.rolls) {
        if (r.sign > 0 && !top_ccw) top_ccw = &r;
        if (r.sign < 0 && !top_cw) top_cw = &r;
    }
    p.ccw = top_ccw != nullptr;
    p.cw = top_cw != nullptr;
    if (p.ccw && p.cw)
        p.regime = top_cw->y > top_ccw->y ? "coexisting" : "unclear";
    else if (p.ccw)
        p.regime = "bulk rolls only";
    else if (p.cw)
        p.regime = "surface rolls only";
    else
        p.regime = "none";
    return p;
}

} // namespace gs::analysis
