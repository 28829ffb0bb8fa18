// Cell grid with overflow and Verlet pair lists (see pair_list.hpp). The grid covers the box up
// to a fixed height; the few grains launched above it are paired by brute force among
// themselves and against the grid's top row, so the grid never grows with the highest grain.
#include "engine/neighbor/pair_list.hpp"

#include <algorithm>
#include <cmath>

namespace gs::engine {

contact::PairCoeffs CoeffRecipe::pair(double ri, double rj, double mi, double mj, bool wall) const {
    const double reff = ri * rj / (ri + rj);
    const double meff = (wall && wall_meff_grain) ? mi : mi * mj / (mi + mj);
    const double sr = std::sqrt(reff);
    const double gn = wall ? gamma_n_wall.value_or(gamma_n) : gamma_n;
    const double gs = wall ? gamma_s_wall.value_or(gamma_s) : gamma_s;
    return {k * sr, gn * sr, gs * meff, overlap_fraction * std::min(ri, rj)};
}

contact::PairCoeffs CoeffRecipe::plane(double ri, double mi) const {
    const double sr = std::sqrt(ri);
    return {k * sr, gamma_n_wall.value_or(gamma_n) * sr, gamma_s_wall.value_or(gamma_s) * mi,
            overlap_fraction * ri};
}

SpringCoeffs CoeffRecipe::spring(double ri, double rj, double mi, double mj, bool wall) const {
    const double k_r = k * std::sqrt(ri * rj / (ri + rj));
    const double m_pair = mi * mj / (mi + mj);
    const double m_dyn = wall ? mi : m_pair; // a wall particle does not move
    const double meff = (wall && wall_meff_grain) ? mi : m_pair;
    const double gt = wall ? gamma_t_wall.value_or(gamma_t) : gamma_t;
    return {k_t_ratio * contact::linear_normal_stiffness(k_r, m_dyn, v_ref), gt * meff};
}

SpringCoeffs CoeffRecipe::spring_plane(double ri, double mi) const {
    const double k_r = k * std::sqrt(ri);
    return {k_t_ratio * contact::linear_normal_stiffness(k_r, mi, v_ref),
            gamma_t_wall.value_or(gamma_t) * mi};
}

void NeighborList::set_history(bool on) {
    if (on && !hist_.enabled) builds_ = 0; // the next check rebuilds, which sizes the history
    hist_.enabled = on;
    if (!on) {
        hist_.clear();
        hist_.stale_coeffs = true;
    }
}

double FlatWalls::distance(int side, double xc, double y) const {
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
    cell_start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
    builds_ = 0;
    hist_.stale_coeffs = true; // the recipe may have changed
}

bool NeighborList::needs_rebuild(const Particles& p, double x_box) const {
    if (builds_ == 0) return true;
    const double lim = 0.25 * skin_ * skin_; // (skin/2)^2
    const double* __restrict x = p.x.data();
    const double* __restrict y = p.y.data();
    const double* __restrict x0 = x0_.data();
    const double* __restrict y0 = y0_.data();
    bool need = false;
    for (Index i = 0; i < p.ng; ++i) {
        const double dx = x[i] - x_box - x0[i];
        const double dy = y[i] - y0[i];
        // Negated test so that NaN positions also trigger a rebuild (and its checks).
        need |= !(dx * dx + dy * dy <= lim);
    }
    return need;
}

void NeighborList::consider(const Particles& p, Index a, Index b) {
    const bool wa = a >= p.ng, wb = b >= p.ng;
    if (wa && wb) return; // wall-wall pairs are never evaluated
    if (wa) std::swap(a, b);
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    const double dx = p.x[ua] - p.x[ub];
    const double dy = p.y[ua] - p.y[ub];
    const double rs = p.radius[ua] + p.radius[ub];
    const double cut = rs + skin_;
    if (dx * dx + dy * dy >= cut * cut) return;
    if (wb || wa) {
        gw_.push(a, b, rs, recipe_.pair(p.radius[ua], p.radius[ub], p.mass[ua], p.mass[ub], true));
    } else {
        if (a > b) std::swap(a, b);
        const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
        gg_.push(a, b, rs, recipe_.pair(p.radius[i], p.radius[j], p.mass[i], p.mass[j], false));
    }
}

void NeighborList::build(const Particles& p, double x_box) {
    ++builds_;
    const auto n = static_cast<std::size_t>(p.n);
    cell_of_.resize(n);
    sorted_.resize(n);
    over_.clear();
    x0_.resize(static_cast<std::size_t>(p.ng));
    y0_.resize(static_cast<std::size_t>(p.ng));
    std::fill(cell_start_.begin(), cell_start_.end(), 0);

    const double inv = 1.0 / g_.cell;
    for (std::size_t k = 0; k < n; ++k) {
        const double xc = p.x[k] - x_box;
        if (k < static_cast<std::size_t>(p.ng)) {
            x0_[k] = xc;
            y0_[k] = p.y[k];
        }
        if (p.y[k] >= g_.y_hi) {
            cell_of_[k] = -1;
            over_.push_back(static_cast<Index>(k));
            continue;
        }
        // Out-of-range (and NaN) coordinates go to the edge cells before the integer conversion,
        // which would be undefined for them; the guard reports escapes and NaN.
        const int cx = cell_coord((xc - g_.x_lo) * inv, nx_);
        const int cy = cell_coord((p.y[k] - g_.y_lo) * inv, ny_);
        const int c = cy * nx_ + cx;
        cell_of_[k] = c;
        ++cell_start_[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c)
        cell_start_[c] += cell_start_[c - 1];
    next_.assign(cell_start_.begin(), cell_start_.end() - 1); // counting-sort write positions
    for (std::size_t k = 0; k < n; ++k) {
        if (cell_of_[k] < 0) continue;
        sorted_[static_cast<std::size_t>(next_[static_cast<std::size_t>(cell_of_[k])]++)] =
            static_cast<Index>(k);
    }

    gg_.clear();
    gw_.clear();
    // Half stencil: same cell (later entries) and the E, NW, N, NE neighbours.
    static constexpr int kOff[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int cy = 0; cy < ny_; ++cy) {
        for (int cx = 0; cx < nx_; ++cx) {
            const int c = cy * nx_ + cx;
            const int b0 = cell_start_[static_cast<std::size_t>(c)];
            const int b1 = cell_start_[static_cast<std::size_t>(c) + 1];
            for (int s = b0; s < b1; ++s) {
                const Index a = sorted_[static_cast<std::size_t>(s)];
                for (int t = s + 1; t < b1; ++t)
                    consider(p, a, sorted_[static_cast<std::size_t>(t)]);
                for (const auto& o : kOff) {
                    const int ex = cx + o[0], ey = cy + o[1];
                    if (ex < 0 || ex >= nx_ || ey >= ny_) continue;
                    const int e = ey * nx_ + ex;
                    const int e0 = cell_start_[static_cast<std::size_t>(e)];
                    const int e1 = cell_start_[static_cast<std::size_t>(e) + 1];
                    for (int t = e0; t < e1; ++t)
                        consider(p, a, sorted_[static_cast<std::size_t>(t)]);
                }
            }
        }
    }
    // Overflow grains: among themselves and against the top row (cells are >= the cutoff).
    if (!over_.empty()) {
        for (std::size_t s = 0; s < over_.size(); ++s) {
            for (std::size_t t = s + 1; t < over_.size(); ++t)
                consider(p, over_[s], over_[t]);
            const int r0 = cell_start_[static_cast<std::size_t>((ny_ - 1) * nx_)];
            const int r1 = cell_start_[static_cast<std::size_t>(ny_ * nx_)];
            for (int t = r0; t < r1; ++t)
                consider(p, over_[s], sorted_[static_cast<std::size_t>(t)]);
        }
    }

    left_.clear();
    right_.clear();
    if (flat_.enabled) {
        for (Index i = 0; i < p.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            const double xc = p.x[u] - x_box;
            const double reach = p.radius[u] + skin_;
            if (flat_.distance(0, xc, p.y[u]) < reach) {
                left_.i.push_back(i);
                left_.c.push_back(recipe_.plane(p.radius[u], p.mass[u]));
            }
            if (flat_.distance(1, xc, p.y[u]) < reach) {
                right_.i.push_back(i);
                right_.c.push_back(recipe_.plane(p.radius[u], p.mass[u]));
            }
        }
    }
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
