// The force kernel: one pass over grain-grain pairs, grain-wall-particle pairs and grains at the
// flat backing walls, for a contact law fixed at compile time (physics.md §1.3-1.5). With
// Ledger = false no energy bookkeeping is compiled in; with a law without friction there are no
// spin loads and no torques.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/run/system.hpp"

namespace gs::engine {

namespace detail {

/// Accumulators of one kernel pass.
struct KernelSums {
    double wall_power = 0, diss_n = 0, diss_t = 0, elastic = 0;
    bool bad = false;
};

/// Pairs (i, j); Wall = true: j is a kinematic wall particle (no write-back, no spin).
template <class Law, bool Ledger, bool Wall>
inline void pair_pass(const PairList& L, Particles& p, double mu, KernelSums& s) {
    const Index* __restrict I = L.i.data();
    const Index* __restrict J = L.j.data();
    const double* __restrict RS = L.rsum.data();
    const contact::PairCoeffs* __restrict C = L.c.data();
    const double* __restrict x = p.x.data();
    const double* __restrict y = p.y.data();
    const double* __restrict vx = p.vx.data();
    const double* __restrict vy = p.vy.data();
    const double* __restrict om = p.omega.data();
    const double* __restrict R = p.radius.data();
    double* __restrict fx = p.fx.data();
    double* __restrict fy = p.fy.data();
    double* __restrict tau = p.tau.data();
    const std::size_t n = L.size();
    bool bad = false;
    for (std::size_t k = 0; k < n; ++k) {
        const Index i = I[k], j = J[k];
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double d2 = dx * dx + dy * dy;
        const double rs = RS[k];
        if (d2 >= rs * rs) continue;
        const contact::PairCoeffs& c = C[k];
        const double d = std::sqrt(d2);
        const double inv_d = 1.0 / d;
        const double nx = dx * inv_d, ny = dy * inv_d; // from j to i
        const double xi = rs - d;
        const double sxi = std::sqrt(xi);
        const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
        const double xi_dot = -(dvx * nx + dvy * ny); // > 0 while approaching
        const double fn = Law::normal(c, xi, sxi, xi_dot);
        bad |= xi > c.xi_lim;
        double fxk = fn * nx, fyk = fn * ny;
        if constexpr (Law::tangential::enabled) {
            // Slip of i relative to j along t = z x n = (-ny, nx) (§1.4).
            const double spin = Wall ? om[i] * R[i] : om[i] * R[i] + om[j] * R[j];
            const double g_t = -dvx * ny + dvy * nx - spin;
            const double ft = Law::tangential::force(c.gs_m, mu, fn, g_t);
            fxk -= ft * ny;
            fyk += ft * nx;
            tau[i] -= ft * R[i]; // tau_i = tau_j / R_j * R_i = -R ft (same sign, §1.4)
            if constexpr (!Wall) tau[j] -= ft * R[j];
            if constexpr (Ledger) s.diss_t -= ft * g_t;
        }
        fx[i] += fxk;
        fy[i] += fyk;
        if constexpr (!Wall) {
            fx[j] -= fxk;
            fy[j] -= fyk;
        }
        if constexpr (Ledger) {
            const double fel = contact::HertzElastic::force(c.k_r, xi, sxi);
            s.diss_n += (fn - fel) * xi_dot;
            s.elastic += contact::HertzElastic::energy(c.k_r, xi, sxi);
            if constexpr (Wall) s.wall_power += fxk * vx[j] + fyk * vy[j];
        }
    }
    s.bad |= bad;
}

/// Grains against a flat wall: the half-line {x = x_plane, y >= y_start} (container frame)
/// with inward side = +1 (left wall) or -1 (right wall). Below y_start the contact is with the
/// half-line's end point, so the force is continuous where the flat wall meets the wall
/// particles. The wall moves with (v_box, 0) and does not spin; R_eff = R_i, m_eff = m_i.
template <class Law, bool Ledger>
inline void plane_pass(const PlaneList& L, Particles& p, double mu, double x_plane, double side,
                       double y_start, double x_box, double v_box, KernelSums& s) {
    for (std::size_t k = 0; k < L.i.size(); ++k) {
        const auto i = static_cast<std::size_t>(L.i[k]);
        const double ex = p.x[i] - x_box - x_plane; // from the nearest wall point to the grain
        const double ey = p.y[i] - y_start;
        double nx = side, ny = 0, gap = side * ex;
        if (ey < 0) {
            gap = std::sqrt(ex * ex + ey * ey);
            nx = ex / gap;
            ny = ey / gap;
        }
        const double xi = p.radius[i] - gap;
        if (xi <= 0) continue;
        const contact::PairCoeffs& c = L.c[k];
        const double sxi = std::sqrt(xi);
        const double dvx = p.vx[i] - v_box, dvy = p.vy[i];
        const double xi_dot = -(dvx * nx + dvy * ny);
        const double fn = Law::normal(c, xi, sxi, xi_dot);
        s.bad |= xi > c.xi_lim;
        double fxk = fn * nx, fyk = fn * ny;
        if constexpr (Law::tangential::enabled) {
            const double g_t = -dvx * ny + dvy * nx - p.omega[i] * p.radius[i];
            const double ft = Law::tangential::force(c.gs_m, mu, fn, g_t);
            fxk -= ft * ny;
            fyk += ft * nx;
            p.tau[i] -= ft * p.radius[i];
            if constexpr (Ledger) s.diss_t -= ft * g_t;
        }
        p.fx[i] += fxk;
        p.fy[i] += fyk;
        if constexpr (Ledger) {
            const double fel = contact::HertzElastic::force(c.k_r, xi, sxi);
            s.diss_n += (fn - fel) * xi_dot;
            s.elastic += contact::HertzElastic::energy(c.k_r, xi, sxi);
            s.wall_power += fxk * v_box;
        }
    }
}

} // namespace detail

/// Zero the grain forces and evaluate every contact at time t (walls already placed).
template <class Law, bool Ledger>
inline void compute_forces(System& s, double t) {
    Particles& p = s.p;
    const std::size_t ng = static_cast<std::size_t>(p.ng);
    std::fill_n(p.fx.begin(), ng, 0.0);
    std::fill_n(p.fy.begin(), ng, 0.0);
    if constexpr (Law::needs_rotation) std::fill_n(p.tau.begin(), ng, 0.0);
    detail::KernelSums sums;
    detail::pair_pass<Law, Ledger, false>(s.nl.grain_pairs(), p, s.mu, sums);
    detail::pair_pass<Law, Ledger, true>(s.nl.wall_pairs(), p, s.mu, sums);
    const FlatWalls& fw = s.nl.flat();
    if (fw.enabled) {
        const double xb = s.drive.x(t), vb = s.drive.v(t);
        detail::plane_pass<Law, Ledger>(s.nl.left_plane(), p, s.mu, fw.x_left, 1.0, fw.y_start_left,
                                        xb, vb, sums);
        detail::plane_pass<Law, Ledger>(s.nl.right_plane(), p, s.mu, fw.x_right, -1.0,
                                        fw.y_start_right, xb, vb, sums);
    }
    s.overlap_flag |= sums.bad;
    if constexpr (Ledger) {
        s.rates.wall_power = sums.wall_power;
        s.rates.diss_normal = sums.diss_n;
        s.rates.diss_tangential = sums.diss_t;
        s.rates.elastic = sums.elastic;
    }
}

} // namespace gs::engine
