// Cell grid with overflow and Verlet pair lists (see pair_list.hpp). The grid covers the box up
// to a fixed height; the few grains launched above it are paired by brute force among
// themselves and against the grid's top row, so the grid never grows with the highest grain.
#include "engine/neighbor/pair_list.hpp"

#include <algorithm>
#include <cmath>

namespace gs::engine {

void NeighborList::set_history(const contact::HistoryLayout& layout) {
    const bool on = layout.on;
    const bool changed = layout.part != hist_.layout.part;
    if (on && (!hist_.enabled || changed)) builds_ = 0; // the next check rebuilds and sizes it
    if (!on || changed) {
        hist_.clear();
        hist_.stale_coeffs = true;
    }
    hist_.enabled = on;
    hist_.layout = layout;
    for (HistoryColumn* h : {&hist_.gg, &hist_.gw, &hist_.left, &hist_.right, &hist_.floor}) {
        h->state_width = layout.state_width;
        h->coeff_width = layout.coeff_width;
    }
}

double FlatWalls::distance(int side, double xc, double y) const {
    if (side == 2) return y - y_floor;
    const double ex = xc - (side == 0 ? x_left : x_right);
    const double ey = y - (side == 0 ? y_start_left : y_start_right);
    return ey >= 0 ? std::abs(ex) : std::sqrt(ex * ex + ey * ey);
}

namespace {

/// Cell index of a scaled coordinate u in [0, n): clamped, NaN -> 0, no undefined conversion.
int cell_coord(double u, int n) {
    if (!(u >= 0)) return 0;
    if (!(u < n)) return n - 1;
    return static_cast<int>(u);
}

} // namespace

void NeighborList::setup(const Geometry& g, double skin, const CoeffRecipe& recipe,
                         const FlatWalls& flat) {
    g_ = g;
    skin_ = skin;
    recipe_ = recipe;
    flat_ = flat;
    nx_ = std::max(1, static_cast<int>(std::floor((g.x_hi - g.x_lo) / g.cell)));
    ny_ = std::max(1, static_cast<int>(std::floor((g.y_hi - g.y_lo) / g.cell)));
    // Cells are at least `cell` wide: stretch them to tile the extent exactly.
    g_.cell = std::min((g.x_hi - g.x_lo) / nx_, (g.y_hi - g.y_lo) / ny_);
    if (g_.cell < g.cell) { // cannot happen with floor(), kept as a guard on the invariant
        g_.cell = g.cell;
    }
    grains_.start.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    walls_.start.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    builds_ = 0;
    hist_.stale_coeffs = true; // the recipe may have changed
    verdict_ = -1;
}

bool NeighborList::needs_rebuild(const Particles& p, double x_box) const {
    if (builds_ == 0) return true;
    const double lim = 0.25 * skin_ * skin_; // (skin/2)^2
    const double* __restrict x = p.x.data();
    const double* __restrict y = p.y.data();
    const double* __restrict x0 = x0_.data();
    const double* __restrict y0 = y0_.data();
    double far = 0; // count of far grains: a double sum, so that the loop vectorises
    for (Index i = 0; i < p.ng; ++i) {
        const double dx = x[i] - x_box - x0[i];
        const double dy = y[i] - y0[i];
        // Negated test so that NaN positions also trigger a rebuild (and its checks).
        far += !(dx * dx + dy * dy <= lim) ? 1.0 : 0.0;
    }
    return far != 0;
}

// Inlined into build()'s overflow loops, its only caller (the call's overhead was a quarter of
// its cost when many grains fly above the grid, and a call made its speed depend on where the
// linker put it).
[[gnu::always_inline]] inline void NeighborList::consider(const Particles& p, Index a, Index b) {
    const bool wa = a >= p.ng, wb = b >= p.ng;
    if (wa && wb) return; // wall-wall pairs are never evaluated
    if (wa) std::swap(a, b);
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    const double dx = p.x[ua] - p.x[ub];
    const double dy = p.y[ua] - p.y[ub];
    const double rs = p.radius[ua] + p.radius[ub];
    const double cut = rs + skin_;
    if (dx * dx + dy * dy >= cut * cut) return;
    PairList& L = wa || wb ? gw_ : gg_;
    if (!(wa || wb) && a > b) std::swap(a, b);
    L.i.push_back(a);
    L.j.push_back(b);
    L.rsum.push_back(rs);
}

void NeighborList::bin(const Particles& p, double x_box, Index k0, Index k1, CellBins& b) {
    std::fill(b.start.begin(), b.start.end(), 0);
    b.cell.resize(static_cast<std::size_t>(k1 - k0));
    b.slot.resize(static_cast<std::size_t>(k1 - k0));
    const double inv = 1.0 / g_.cell;
    for (Index k = k0; k < k1; ++k) {
        const auto u = static_cast<std::size_t>(k);
        const double xc = p.x[u] - x_box;
        if (k < p.ng) {
            x0_[u] = xc;
            y0_[u] = p.y[u];
        }
        int& c = b.cell[static_cast<std::size_t>(k - k0)];
        if (p.y[u] >= g_.y_hi) {
            c = -1;
            over_.push_back(k);
            continue;
        }
        // Out-of-range (and NaN) coordinates go to the edge cells before the integer conversion,
        // which would be undefined for them; the guard reports escapes and NaN.
        const int cx = cell_coord((xc - g_.x_lo) * inv, nx_);
        const int cy = cell_coord((p.y[u] - g_.y_lo) * inv, ny_);
        c = cy * nx_ + cx;
        ++b.start[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 1; c < b.start.size(); ++c)
        b.start[c] += b.start[c - 1];
    next_.assign(b.start.begin(), b.start.end() - 1); // counting-sort write positions
    for (Index k = k0; k < k1; ++k) {
        const int c = b.cell[static_cast<std::size_t>(k - k0)];
        if (c < 0) continue;
        b.slot[static_cast<std::size_t>(next_[static_cast<std::size_t>(c)]++)] = k;
    }
}

void NeighborList::build(const Particles& p, double x_box) {
    ++builds_;
    verdict_ = -1;
    over_.clear();
    x0_.resize(static_cast<std::size_t>(p.ng));
    y0_.resize(static_cast<std::size_t>(p.ng));
    // Grains and wall particles are binned apart, so that the cell loops below never meet a
    // wall-wall pair. Each cell holds its grains, then its wall particles, in index order.
    bin(p, x_box, 0, p.ng, grains_);
    bin(p, x_box, p.ng, p.n, walls_);

    const double* __restrict x = p.x.data();
    const double* __restrict y = p.y.data();
    const double* __restrict R = p.radius.data();
    const int* __restrict gs = grains_.start.data();
    const Index* __restrict gk = grains_.slot.data();
    const int* __restrict ws = walls_.start.data();
    const Index* __restrict wk = walls_.slot.data();
    const double skin = skin_;
    // Half stencil: same cell (later entries) and the E, NW, N, NE neighbours. The lists come
    // out in the order of a walk over the cells and their merged grain-then-wall entries, which
    // fixes the order in which the kernel sums the forces. Every candidate is written and kept
    // (n += near) without a branch, since about one in six is near.
    static constexpr int kOff[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    std::size_t ngg = 0, ngw = 0;
    for (int cy = 0; cy < ny_; ++cy) {
        for (int cx = 0; cx < nx_; ++cx) {
            const int c = cy * nx_ + cx;
            int nb[4], ne = 0;
            std::size_t gn = 0, wn = 0; // grains and wall particles in the neighbour cells
            for (const auto& o : kOff) {
                const int ex = cx + o[0], ey = cy + o[1];
                if (ex < 0 || ex >= nx_ || ey >= ny_) continue;
                const int e = ey * nx_ + ex;
                nb[ne++] = e;
                gn += static_cast<std::size_t>(gs[e + 1] - gs[e]);
                wn += static_cast<std::size_t>(ws[e + 1] - ws[e]);
            }
            const auto gc = static_cast<std::size_t>(gs[c + 1] - gs[c]);
            const auto wc = static_cast<std::size_t>(ws[c + 1] - ws[c]);
            if (gc == 0 && (wc == 0 || gn == 0)) continue;
            cand_gg_.fit(ngg + gc * (gc + 2 * gn) / 2 + gc);
            cand_gw_.fit(ngw + gc * (wc + wn) + wc * gn);
            Index* __restrict gi = cand_gg_.i.data();
            Index* __restrict gj = cand_gg_.j.data();
            double* __restrict grs = cand_gg_.rsum.data();
            Index* __restrict wi = cand_gw_.i.data();
            Index* __restrict wj = cand_gw_.j.data();
            double* __restrict wrs = cand_gw_.rsum.data();
            for (int s = gs[c]; s < gs[c + 1]; ++s) {
                const Index a = gk[s];
                const double xa = x[a], ya = y[a], ra = R[a];
                // Pair (a, b) if closer than R_a + R_b + skin (lab frame, as the kernel
                // measures; negated so that NaN positions are listed, as in consider()).
                auto grain = [&](Index b) {
                    const double dx = xa - x[b], dy = ya - y[b];
                    const double rs = ra + R[b], cut = rs + skin;
                    const Index sw = (b - a) & ((b - a) >> 31); // b - a if b < a, else 0
                    gi[ngg] = a + sw;                           // min(a, b) without a branch
                    gj[ngg] = b - sw;
                    grs[ngg] = rs;
                    ngg += !(dx * dx + dy * dy >= cut * cut);
                };
                auto wall = [&](Index b) {
                    const double dx = xa - x[b], dy = ya - y[b];
                    const double rs = ra + R[b], cut = rs + skin;
                    wi[ngw] = a;
                    wj[ngw] = b;
                    wrs[ngw] = rs;
                    ngw += !(dx * dx + dy * dy >= cut * cut);
                };
                // Grain-grain: later grains of this cell, then the neighbour cells' grains.
                for (int t = s + 1; t < gs[c + 1]; ++t)
                    grain(gk[t]);
                for (int q = 0; q < ne; ++q)
                    for (int t = gs[nb[q]]; t < gs[nb[q] + 1]; ++t)
                        grain(gk[t]);
                // Grain-wall: this cell's wall particles, then the neighbour cells'.
                for (int t = ws[c]; t < ws[c + 1]; ++t)
                    wall(wk[t]);
                for (int q = 0; q < ne; ++q)
                    for (int t = ws[nb[q]]; t < ws[nb[q] + 1]; ++t)
                        wall(wk[t]);
            }
            // This cell's wall particles against the neighbour cells' grains (grain first).
            for (int s = ws[c]; s < ws[c + 1]; ++s) {
                const Index b = wk[s];
                const double xb = x[b], yb = y[b], rb = R[b];
                for (int q = 0; q < ne; ++q) {
                    for (int t = gs[nb[q]]; t < gs[nb[q] + 1]; ++t) {
                        const Index a = gk[t];
                        const double dx = x[a] - xb, dy = y[a] - yb;
                        const double rs = R[a] + rb, cut = rs + skin;
                        wi[ngw] = a;
                        wj[ngw] = b;
                        wrs[ngw] = rs;
                        ngw += !(dx * dx + dy * dy >= cut * cut);
                    }
                }
            }
        }
    }
    cand_gg_.copy_to(gg_, ngg);
    cand_gw_.copy_to(gw_, ngw);
    // Overflow particles (index order, grains first): among themselves and against the top row,
    // each cell's grains then its wall particles (cells are >= the cutoff).
    if (!over_.empty()) {
        const int r0 = (ny_ - 1) * nx_, r1 = ny_ * nx_;
        for (std::size_t s = 0; s < over_.size(); ++s) {
            for (std::size_t t = s + 1; t < over_.size(); ++t)
                consider(p, over_[s], over_[t]);
            for (int c = r0; c < r1; ++c) {
                for (int t = gs[c]; t < gs[c + 1]; ++t)
                    consider(p, over_[s], gk[t]);
                for (int t = ws[c]; t < ws[c + 1]; ++t)
                    consider(p, over_[s], wk[t]);
            }
        }
    }

    // Per-pair constants in one pass over each list, away from the branchy scan above.
    fill_coeffs(p, gg_, false);
    fill_coeffs(p, gw_, true);

    left_.clear();
    right_.clear();
    if (flat_.enabled) {
        for (Index i = 0; i < p.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            const double xc = p.x[u] - x_box;
            const double reach = p.radius[u] + skin_;
            if (flat_.distance(0, xc, p.y[u]) < reach) {
                left_.i.push_back(i);
            }
            if (flat_.distance(1, xc, p.y[u]) < reach) {
                right_.i.push_back(i);
            }
        }
    }
    floor_.clear();
    if (flat_.floor) {
        for (Index i = 0; i < p.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            if (p.y[u] - flat_.y_floor < p.radius[u] + skin_) {
                floor_.i.push_back(i);
            }
        }
    }
    fill_coeffs(p, left_);
    fill_coeffs(p, right_);
    fill_coeffs(p, floor_);
    if (hist_.enabled) remap(hist_, p, *this);
}

std::vector<std::pair<Index, Index>> brute_force_pairs(const Particles& p, double skin) {
    std::vector<std::pair<Index, Index>> out;
    for (Index a = 0; a < p.n; ++a) {
        for (Index b = a + 1; b < p.n; ++b) {
            if (a >= p.ng && b >= p.ng) continue;
            const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
            const double dx = p.x[ua] - p.x[ub], dy = p.y[ua] - p.y[ub];
            const double cut = p.radius[ua] + p.radius[ub] + skin;
            if (dx * dx + dy * dy < cut * cut) out.emplace_back(a, b);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace gs::engine
