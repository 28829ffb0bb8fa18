// The force kernel: one pass over grain-grain pairs, grain-wall-particle pairs and grains at the
// flat backing walls, for a contact law fixed at compile time (physics.md §1.3-1.5). With
// Ledger = false no energy bookkeeping is compiled in; with a law without friction there are no
// spin loads and no torques; only a law with history (Cundall-Strack) reads and writes the
// per-contact spring elongation, and only when Commit (a time step, not a probe) advances it.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/run/system.hpp"

namespace gs::engine {

namespace detail {

/// Accumulators of one kernel pass.
struct KernelSums {
    double wall_power = 0, diss_n = 0, diss_t = 0, elastic = 0, spring = 0;
    bool bad = false;
};

/// Pairs (i, j); Wall = true: j is a kinematic wall particle (no write-back, no spin). H is the
/// list's history (read only by laws with history); h the time the spring advances (dt or 0).
template <class Law, bool Ledger, bool Wall, bool Commit>
inline void pair_pass(const PairList& L, HistoryColumn& H, Particles& p, double mu, double h,
                      KernelSums& s) {
    using Tan = typename Law::tangential;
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
    double* __restrict Z = nullptr;
    const SpringCoeffs* __restrict SC = nullptr;
    if constexpr (Tan::history) {
        Z = H.zeta.data();
        SC = H.c.data();
    }
    const std::size_t n = L.size();
    bool bad = false;
    for (std::size_t k = 0; k < n; ++k) {
        const Index i = I[k], j = J[k];
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double d2 = dx * dx + dy * dy;
        const double rs = RS[k];
        if (d2 >= rs * rs) {
            if constexpr (Tan::history && Commit) Z[k] = 0.0; // the contact ended (or never was)
            continue;
        }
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
        if constexpr (Tan::enabled) {
            // Slip of i relative to j along t = z x n = (-ny, nx) (§1.4).
            const double spin = Wall ? om[i] * R[i] : om[i] * R[i] + om[j] * R[j];
            const double g_t = -dvx * ny + dvy * nx - spin;
            double ft;
            if constexpr (Tan::history) {
                double z = Z[k];
                ft = Tan::force(SC[k].k_t, SC[k].gt_m, mu, fn, g_t, h, z);
                if constexpr (Commit) Z[k] = z;
                if constexpr (Ledger) s.spring += Tan::energy(SC[k].k_t, z);
            } else {
                ft = Tan::force(c.gs_m, mu, fn, g_t);
            }
            fxk -= ft * ny;
            fyk += ft * nx;
            // tau_i = tau_j / R_j * R_i = -R ft (same sign, §1.4); the paper's printed signs
            // give i the opposite torque (HaffWernerPaper).
            if constexpr (Tan::paper_torques)
                tau[i] += ft * R[i];
            else
                tau[i] -= ft * R[i];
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
template <class Law, bool Ledger, bool Commit>
inline void plane_pass(const PlaneList& L, HistoryColumn& H, Particles& p, double mu,
                       double x_plane, double side, double y_start, double x_box, double v_box,
                       double h, KernelSums& s) {
    using Tan = typename Law::tangential;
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
        if (xi <= 0) {
            if constexpr (Tan::history && Commit) H.zeta[k] = 0.0;
            continue;
        }
        const contact::PairCoeffs& c = L.c[k];
        const double sxi = std::sqrt(xi);
        const double dvx = p.vx[i] - v_box, dvy = p.vy[i];
        const double xi_dot = -(dvx * nx + dvy * ny);
        const double fn = Law::normal(c, xi, sxi, xi_dot);
        s.bad |= xi > c.xi_lim;
        double fxk = fn * nx, fyk = fn * ny;
        if constexpr (Tan::enabled) {
            const double g_t = -dvx * ny + dvy * nx - p.omega[i] * p.radius[i];
            double ft;
            if constexpr (Tan::history) {
                double z = H.zeta[k];
                ft = Tan::force(H.c[k].k_t, H.c[k].gt_m, mu, fn, g_t, h, z);
                if constexpr (Commit) H.zeta[k] = z;
                if constexpr (Ledger) s.spring += Tan::energy(H.c[k].k_t, z);
            } else {
                ft = Tan::force(c.gs_m, mu, fn, g_t);
            }
            fxk -= ft * ny;
            fyk += ft * nx;
            if constexpr (Tan::paper_torques)
                p.tau[i] += ft * p.radius[i];
            else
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

/// Zero the grain forces and evaluate every contact at time t (walls already placed). Commit =
/// true advances the contact springs by one time step dt (the one force evaluation of each step
/// of the time loop); false (integrator start-up, ledger probes) evaluates them without moving
/// the history.
template <class Law, bool Ledger, bool Commit = true>
inline void compute_forces(System& s, double t) {
    Particles& p = s.p;
    const std::size_t ng = static_cast<std::size_t>(p.ng);
    std::fill_n(p.fx.begin(), ng, 0.0);
    std::fill_n(p.fy.begin(), ng, 0.0);
    if constexpr (Law::needs_rotation) std::fill_n(p.tau.begin(), ng, 0.0);
    const double h = Commit ? s.dt : 0.0;
    const double mu_w = s.mu_wall.value_or(s.mu);
    ContactHistory& hist = s.nl.history();
    detail::KernelSums sums;
    detail::pair_pass<Law, Ledger, false, Commit>(s.nl.grain_pairs(), hist.gg, p, s.mu, h, sums);
    detail::pair_pass<Law, Ledger, true, Commit>(s.nl.wall_pairs(), hist.gw, p, mu_w, h, sums);
    const FlatWalls& fw = s.nl.flat();
    if (fw.enabled) {
        const double xb = s.drive.x(t), vb = s.drive.v(t);
        detail::plane_pass<Law, Ledger, Commit>(s.nl.left_plane(), hist.left, p, mu_w, fw.x_left,
                                                1.0, fw.y_start_left, xb, vb, h, sums);
        detail::plane_pass<Law, Ledger, Commit>(s.nl.right_plane(), hist.right, p, mu_w, fw.x_right,
                                                -1.0, fw.y_start_right, xb, vb, h, sums);
    }
    s.overlap_flag |= sums.bad;
    if constexpr (Ledger) {
        s.rates.wall_power = sums.wall_power;
        s.rates.diss_normal = sums.diss_n;
        s.rates.diss_tangential = sums.diss_t;
        s.rates.elastic = sums.elastic;
        s.rates.spring = sums.spring;
    }
}

} // namespace gs::engine
