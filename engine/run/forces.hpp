// The force kernel: one pass over grain-grain pairs, grain-wall-particle pairs and grains at the
// flat backing walls, for a contact law fixed at compile time (physics.md §1.3-1.5). With
// Ledger = false no energy bookkeeping is compiled in; with a law without friction there are no
// spin loads and no torques; only a law with history (Cundall-Strack) reads and writes the
// per-contact spring elongation, and only when Commit (a time step, not a probe) advances it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/core/simd.hpp"
#include "engine/run/system.hpp"

namespace gs::engine {

namespace detail {

/// Accumulators of one kernel pass.
struct KernelSums {
    double wall_power = 0, diss_n = 0, diss_t = 0, elastic = 0, spring = 0;
    bool bad = false;
};

/// Columns of the touching pairs of one block of a pair list (pair_pass_blocked).
template <std::size_t N>
struct ContactBlock {
    // gathered: separation, relative velocity, pair constants, radii, spin term, wall velocity
    double d2[N], dx[N], dy[N], dvx[N], dvy[N], rs[N], k_r[N], g_r[N], gs_m[N], xi_lim[N];
    double ri[N], rj[N], spin[N], vxj[N], vyj[N];
    // computed: normal, normal force, force on i, torque terms, ledger terms, overlap flag
    double nx[N], ny[N], fn[N], fx[N], fy[N], ti[N], tj[N], dt[N], dn[N], el[N], wp[N], bad[N];
};

/// pair_pass for laws without contact history and with the consistent torque signs.
///
/// In steps per block of the list, so that the arithmetic of the contacts vectorises (2, 4 or
/// 8 contacts per instruction in the SSE2, AVX2 and AVX-512 clones): find the touching pairs
/// without a branch (about one listed pair in four touches, in no predictable order); gather
/// their data into columns; compute each contact's force, torques and ledger terms in loops
/// without branches; then add them to the particles and the ledger sums in list order. Each
/// contact's arithmetic and the order of every sum are those of a plain scalar loop over the
/// list, so the results are the same bits.
template <class Law, bool Ledger, bool Wall>
GS_SIMD_CLONES inline void pair_pass_blocked(const PairList& L, Particles& p, double mu,
                                             KernelSums& s) {
    constexpr bool kFriction = Law::tangential::enabled;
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
    constexpr std::size_t kBlock = 128; // listed pairs per block
    std::uint32_t touch[kBlock];
    ContactBlock<kBlock> b;
    double wall_power = s.wall_power, diss_n = s.diss_n, diss_t = s.diss_t, elastic = s.elastic;
    double bad = 0;
    for (std::size_t k0 = 0; k0 < n; k0 += kBlock) {
        const std::size_t kn = std::min(n - k0, kBlock);
        std::size_t m = 0;
        for (std::size_t q = 0; q < kn; ++q) {
            const std::size_t k = k0 + q;
            const double dx = x[I[k]] - x[J[k]], dy = y[I[k]] - y[J[k]];
            const double d2 = dx * dx + dy * dy;
            touch[m] = static_cast<std::uint32_t>(k);
            b.d2[m] = d2;
            m += !(d2 >= RS[k] * RS[k]); // negated: NaN positions count as touching
        }
        for (std::size_t q = 0; q < m; ++q) {
            const std::size_t k = touch[q];
            const Index i = I[k], j = J[k];
            b.dx[q] = x[i] - x[j];
            b.dy[q] = y[i] - y[j];
            b.dvx[q] = vx[i] - vx[j];
            b.dvy[q] = vy[i] - vy[j];
            b.rs[q] = RS[k];
            b.k_r[q] = C[k].k_r;
            b.g_r[q] = C[k].g_r;
            b.gs_m[q] = C[k].gs_m;
            b.xi_lim[q] = C[k].xi_lim;
            if constexpr (kFriction) {
                b.ri[q] = R[i];
                if constexpr (!Wall) b.rj[q] = R[j];
                b.spin[q] = Wall ? om[i] * R[i] : om[i] * R[i] + om[j] * R[j];
            }
            if constexpr (Ledger && Wall) {
                b.vxj[q] = vx[j];
                b.vyj[q] = vy[j];
            }
        }
        // Normal force (and its ledger terms), then, in a loop of its own (so that GCC does not
        // merge the two clamps into branches), the tangential force.
        for (std::size_t q = 0; q < m; ++q) {
            const contact::PairCoeffs c{b.k_r[q], b.g_r[q], b.gs_m[q], b.xi_lim[q]};
            const double d = std::sqrt(b.d2[q]);
            const double inv_d = 1.0 / d;
            const double nx = b.dx[q] * inv_d, ny = b.dy[q] * inv_d; // from j to i
            const double xi = b.rs[q] - d;
            const double sxi = std::sqrt(xi);
            const double xi_dot = -(b.dvx[q] * nx + b.dvy[q] * ny); // > 0 while approaching
            const double fn = Law::normal(c, xi, sxi, xi_dot);
            b.bad[q] = xi > c.xi_lim ? 1.0 : 0.0;
            b.nx[q] = nx;
            b.ny[q] = ny;
            b.fn[q] = fn;
            if constexpr (Ledger) {
                const double fel = contact::HertzElastic::force(c.k_r, xi, sxi);
                b.dn[q] = (fn - fel) * xi_dot;
                b.el[q] = contact::HertzElastic::energy(c.k_r, xi, sxi);
            }
        }
        for (std::size_t q = 0; q < m; ++q) {
            const double nx = b.nx[q], ny = b.ny[q], fn = b.fn[q];
            double fxk = fn * nx, fyk = fn * ny;
            if constexpr (kFriction) {
                // Slip of i relative to j along t = z x n = (-ny, nx) (§1.4).
                const double g_t = -b.dvx[q] * ny + b.dvy[q] * nx - b.spin[q];
                const double ft = Law::tangential::force(b.gs_m[q], mu, fn, g_t);
                fxk -= ft * ny;
                fyk += ft * nx;
                b.ti[q] = ft * b.ri[q]; // tau_i = tau_j / R_j * R_i = -R ft (same sign, §1.4)
                if constexpr (!Wall) b.tj[q] = ft * b.rj[q];
                if constexpr (Ledger) b.dt[q] = ft * g_t;
            }
            b.fx[q] = fxk;
            b.fy[q] = fyk;
            if constexpr (Ledger && Wall) b.wp[q] = fxk * b.vxj[q] + fyk * b.vyj[q];
        }
        for (std::size_t q = 0; q < m; ++q) {
            const std::size_t k = touch[q];
            const Index i = I[k], j = J[k];
            if constexpr (kFriction) {
                tau[i] -= b.ti[q];
                if constexpr (!Wall) tau[j] -= b.tj[q];
                if constexpr (Ledger) diss_t -= b.dt[q];
            }
            fx[i] += b.fx[q];
            fy[i] += b.fy[q];
            if constexpr (!Wall) {
                fx[j] -= b.fx[q];
                fy[j] -= b.fy[q];
            }
            if constexpr (Ledger) {
                diss_n += b.dn[q];
                elastic += b.el[q];
                if constexpr (Wall) wall_power += b.wp[q];
            }
            bad += b.bad[q];
        }
    }
    s.wall_power = wall_power;
    s.diss_n = diss_n;
    s.diss_t = diss_t;
    s.elastic = elastic;
    s.bad |= bad != 0;
}

/// pair_pass for laws with contact history or the paper's torque signs: one plain loop over
/// the list.
template <class Law, bool Ledger, bool Wall, bool Commit>
inline void pair_pass_scalar(const PairList& L, HistoryColumn& H, Particles& p, double mu, double h,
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

/// Pairs (i, j); Wall = true: j is a kinematic wall particle (no write-back, no spin). H is the
/// list's history (read only by laws with history); h the time the spring advances (dt or 0).
/// Chosen at compile time: the blocked, vectorised pass for laws without history and with the
/// consistent torques (the production laws), the plain loop otherwise.
template <class Law, bool Ledger, bool Wall, bool Commit>
inline void pair_pass(const PairList& L, HistoryColumn& H, Particles& p, double mu, double h,
                      KernelSums& s) {
    using Tan = typename Law::tangential;
    if constexpr (Tan::history || Tan::paper_torques)
        pair_pass_scalar<Law, Ledger, Wall, Commit>(L, H, p, mu, h, s);
    else
        pair_pass_blocked<Law, Ledger, Wall>(L, p, mu, s);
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
