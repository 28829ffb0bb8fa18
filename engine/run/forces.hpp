// The force kernel: passes over grain-grain pairs, grain-wall-particle pairs and grains at the
// flat backing walls, for a contact law fixed at compile time (engine/contact/law.hpp,
// docs/model.md §1.3-1.5). The passes differ in geometry and in how they walk the lists; every
// contact's forces, torques and ledger terms come from the law's one evaluation
// (ContactLaw::normal, ContactLaw::tangential_loads). With Ledger = false no energy bookkeeping
// is compiled in; a law without rotation has no spin loads and no torques; a law whose
// tangential part has an empty State has no history loads or stores (ContactLaw::load, store,
// reset: the part's State and constants as records of the contact history).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/contact/recipe.hpp"
#include "engine/core/simd.hpp"
#include "engine/state/system.hpp"

namespace gs::engine {

namespace detail {

/// Accumulators of one kernel pass.
struct KernelSums {
    double wall_power = 0, diss_n = 0, diss_t = 0, elastic = 0, spring = 0;
    bool bad = false;
};

/// The overlap column of a ContactBlock, kept only for a tangential part that reads the overlap
/// (On); otherwise empty (reads give 0), so that the block of every other law keeps its layout.
template <std::size_t N, bool On>
struct OverlapColumn {
    double v[N];
    double& operator[](std::size_t q) { return v[q]; }
};
template <std::size_t N>
struct OverlapColumn<N, false> {
    double operator[](std::size_t) const { return 0.0; }
};

/// Columns of the touching pairs of one block of a pair list (pair_pass). Its layout is part of
/// the kernel's speed (about 30 kB on the stack, near the size of an L1 data cache): a column
/// that a law does not read is left out (the overlap, `Overlap`; an empty State takes one byte).
template <std::size_t N, class State, bool Overlap>
struct ContactBlock {
    // gathered: separation, relative velocity, pair constants, radii, spin term, relative
    // rotation and rolling radius, wall velocity, the tangential part's state
    double d2[N], dx[N], dy[N], dvx[N], dvy[N], rs[N], k_r[N], g_r[N], gs_m[N], xi_lim[N];
    double ri[N], rj[N], spin[N], wrel[N], rroll[N], vxj[N], vyj[N];
    State st[N];
    // computed: normal, normal force, force on i, torque terms, ledger terms, overlap flag
    double nx[N], ny[N], fn[N], fx[N], fy[N], ti[N], tj[N], pt[N], dn[N], el[N], wp[N], bad[N];
    // gathered when the tangential part reads it: the overlap
    [[no_unique_address]] OverlapColumn<N, Overlap> xi;
};

/// Pairs (i, j) of list L; Wall = true: j is a kinematic wall particle (no write-back, no spin).
/// H is the list's history (read only by laws with history), h the time it advances (dt or 0),
/// and Commit whether the pass writes the advanced state back.
///
/// In steps per block of the list, so that the arithmetic of the contacts vectorises (2, 4 or
/// 8 contacts per instruction in the SSE2, AVX2 and AVX-512 clones): find the touching pairs
/// without a branch (about one listed pair in four touches, in no predictable order); gather
/// their data into columns; compute each contact's force, torques and ledger terms in loops
/// without branches; then add them to the particles and the ledger sums in list order. Each
/// contact's arithmetic and the order of every sum are those of the plain loop of
/// pair_pass_scalar, so the results are the same bits.
template <class Law, bool Ledger, bool Wall, bool Commit>
GS_SIMD_CLONES inline void pair_pass(const PairList& L, HistoryColumn& H, Particles& p,
                                     const typename Law::Consts& kc, double h, KernelSums& s) {
    constexpr bool kRot = Law::needs_rotation;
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
    ContactBlock<kBlock, typename Law::State, Law::reads_overlap> b;
    double wall_power = s.wall_power, diss_n = s.diss_n, diss_t = s.diss_t, elastic = s.elastic;
    double spring = s.spring, bad = 0;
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
            if constexpr (kRot) {
                b.ri[q] = R[i];
                if constexpr (!Wall) b.rj[q] = R[j];
                b.spin[q] = Wall ? Law::torques::spin_wall(om[i] * R[i])
                                 : Law::torques::spin(om[i] * R[i], om[j] * R[j]);
            }
            if constexpr (Law::rolls) {
                b.wrel[q] = Wall ? om[i] : om[i] - om[j];
                b.rroll[q] = R[i] * R[j] / (R[i] + R[j]);
            }
            if constexpr (Ledger && Wall) {
                b.vxj[q] = vx[j];
                b.vyj[q] = vy[j];
            }
            b.st[q] = Law::load(H, k);
        }
        if constexpr (Commit) { // contacts that ended (or never were) lose their state
            for (std::size_t q = 0; q < kn; ++q)
                Law::reset(H, k0 + q);
        }
        // Normal force (and its ledger terms), then, in a loop of its own (so that GCC does not
        // merge the two clamps into branches), the tangential loads.
        for (std::size_t q = 0; q < m; ++q) {
            const contact::PairCoeffs c{b.k_r[q], b.g_r[q], b.gs_m[q], b.xi_lim[q]};
            const double d = std::sqrt(b.d2[q]);
            const double inv_d = 1.0 / d;
            const double nx = b.dx[q] * inv_d, ny = b.dy[q] * inv_d; // from j to i
            const double xi = b.rs[q] - d;
            const double xi_dot = -(b.dvx[q] * nx + b.dvy[q] * ny); // > 0 while approaching
            const contact::NormalForce f = Law::template normal<Ledger>(c, xi, xi_dot);
            b.bad[q] = xi > c.xi_lim ? 1.0 : 0.0;
            if constexpr (Law::reads_overlap) b.xi[q] = xi;
            b.nx[q] = nx;
            b.ny[q] = ny;
            b.fn[q] = f.fn;
            if constexpr (Ledger) {
                b.dn[q] = f.dn;
                b.el[q] = f.el;
            }
        }
        for (std::size_t q = 0; q < m; ++q) {
            const contact::Loads l = Law::template tangential_loads<Ledger>(
                kc, b.gs_m[q], b.nx[q], b.ny[q], b.fn[q], b.dvx[q], b.dvy[q],
                kRot ? b.spin[q] : 0.0, kRot ? b.ri[q] : 0.0, kRot && !Wall ? b.rj[q] : 0.0,
                Law::rolls ? b.wrel[q] : 0.0, Law::rolls ? b.rroll[q] : 0.0,
                Law::reads_overlap ? b.xi[q] : 0.0, h, b.st[q]);
            b.fx[q] = l.fx;
            b.fy[q] = l.fy;
            if constexpr (kRot) {
                b.ti[q] = l.ti;
                if constexpr (!Wall) b.tj[q] = l.tj;
                if constexpr (Ledger) b.pt[q] = l.pt;
            }
            if constexpr (Ledger && Wall) b.wp[q] = l.fx * b.vxj[q] + l.fy * b.vyj[q];
        }
        for (std::size_t q = 0; q < m; ++q) {
            const std::size_t k = touch[q];
            const Index i = I[k], j = J[k];
            if constexpr (kRot) {
                tau[i] -= b.ti[q];
                if constexpr (!Wall) tau[j] -= b.tj[q];
                if constexpr (Ledger) diss_t -= b.pt[q];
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
                if constexpr (Law::stores_energy) spring += Law::spring_energy(b.st[q]);
            }
            if constexpr (Commit) Law::store(H, k, b.st[q]);
            bad += b.bad[q];
        }
    }
    s.wall_power = wall_power;
    s.diss_n = diss_n;
    s.diss_t = diss_t;
    s.elastic = elastic;
    s.spring = spring;
    s.bad |= bad != 0;
}

/// pair_pass as one plain loop over the list: the reference the blocked pass is checked
/// against bit for bit (tests/unit/contact/test_laws.cpp).
template <class Law, bool Ledger, bool Wall, bool Commit>
inline void pair_pass_scalar(const PairList& L, HistoryColumn& H, Particles& p,
                             const typename Law::Consts& kc, double h, KernelSums& s) {
    for (std::size_t k = 0; k < L.size(); ++k) {
        const auto i = static_cast<std::size_t>(L.i[k]), j = static_cast<std::size_t>(L.j[k]);
        const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
        const double d2 = dx * dx + dy * dy;
        const double rs = L.rsum[k];
        if (d2 >= rs * rs) {
            if constexpr (Commit) Law::reset(H, k);
            continue;
        }
        const contact::PairCoeffs& c = L.c[k];
        const double d = std::sqrt(d2);
        const double nx = dx * (1.0 / d), ny = dy * (1.0 / d); // from j to i
        const double xi = rs - d;
        const double dvx = p.vx[i] - p.vx[j], dvy = p.vy[i] - p.vy[j];
        const double xi_dot = -(dvx * nx + dvy * ny); // > 0 while approaching
        const contact::NormalForce f = Law::template normal<Ledger>(c, xi, xi_dot);
        s.bad |= xi > c.xi_lim;
        const double ri = p.radius[i], rj = p.radius[j];
        const double spin = Wall ? Law::torques::spin_wall(p.omega[i] * ri)
                                 : Law::torques::spin(p.omega[i] * ri, p.omega[j] * rj);
        const double w_rel = Wall ? p.omega[i] : p.omega[i] - p.omega[j];
        typename Law::State st = Law::load(H, k);
        const contact::Loads l =
            Law::template tangential_loads<Ledger>(kc, c.gs_m, nx, ny, f.fn, dvx, dvy, spin, ri, rj,
                                                   w_rel, ri * rj / (ri + rj), xi, h, st);
        if constexpr (Commit) Law::store(H, k, st);
        if constexpr (Law::needs_rotation) {
            p.tau[i] -= l.ti;
            if constexpr (!Wall) p.tau[j] -= l.tj;
        }
        p.fx[i] += l.fx;
        p.fy[i] += l.fy;
        if constexpr (!Wall) {
            p.fx[j] -= l.fx;
            p.fy[j] -= l.fy;
        }
        if constexpr (Ledger) {
            if constexpr (Law::needs_rotation) s.diss_t -= l.pt;
            s.diss_n += f.dn;
            s.elastic += f.el;
            if constexpr (Wall) s.wall_power += l.fx * p.vx[j] + l.fy * p.vy[j];
            if constexpr (Law::stores_energy) s.spring += Law::spring_energy(st);
        }
    }
}

/// Where a grain touches a flat wall: overlap xi (> 0 in contact) and the unit normal n from the
/// wall to the grain.
struct FlatContact {
    double xi, nx, ny;
};

/// A flat side wall: the half-line {x = x_plane, y >= y_start} (container frame, the container
/// at x_box) with inward side = +1 (left wall) or -1 (right wall). Below y_start the contact is
/// with the half-line's end point, so the force is continuous where the flat wall meets the wall
/// particles.
struct SideWall {
    double x_plane, side, y_start, x_box;
    FlatContact contact(double x, double y, double r) const {
        const double ex = x - x_box - x_plane; // from the nearest wall point to the grain
        const double ey = y - y_start;
        double nx = side, ny = 0, gap = side * ex;
        if (ey < 0) {
            gap = std::sqrt(ex * ex + ey * ey);
            nx = ex / gap;
            ny = ey / gap;
        }
        return {r - gap, nx, ny};
    }
    /// Closing speed xi_dot of a slip (dvx, dvy) = v_i - v_wall along n.
    static double closing(const FlatContact& c, double dvx, double dvy) {
        return -(dvx * c.nx + dvy * c.ny);
    }
};

/// The flat floor y = y_floor (container.bottom: flat), normal +y.
struct Floor {
    double y_floor;
    FlatContact contact(double, double y, double r) const { return {r - (y - y_floor), 0.0, 1.0}; }
    static double closing(const FlatContact&, double, double dvy) { return -dvy; }
};

/// Grains of list L against one flat wall of geometry G (SideWall or Floor). The wall moves with
/// (v_box, 0) and does not spin; R_eff = R_i, m_eff = m_i.
template <class Law, bool Ledger, bool Commit, class G>
inline void flat_pass(const PlaneList& L, HistoryColumn& H, Particles& p,
                      const typename Law::Consts& kc, const G& wall, double v_box, double h,
                      KernelSums& s) {
    for (std::size_t k = 0; k < L.i.size(); ++k) {
        const auto i = static_cast<std::size_t>(L.i[k]);
        const FlatContact g = wall.contact(p.x[i], p.y[i], p.radius[i]);
        if (g.xi <= 0) {
            if constexpr (Commit) Law::reset(H, k);
            continue;
        }
        const contact::PairCoeffs& c = L.c[k];
        const double dvx = p.vx[i] - v_box, dvy = p.vy[i];
        const double xi_dot = G::closing(g, dvx, dvy);
        const contact::NormalForce f = Law::template normal<Ledger>(c, g.xi, xi_dot);
        s.bad |= g.xi > c.xi_lim;
        const double ri = p.radius[i];
        typename Law::State st = Law::load(H, k);
        const contact::Loads l = Law::template tangential_loads<Ledger>(
            kc, c.gs_m, g.nx, g.ny, f.fn, dvx, dvy, Law::torques::spin_wall(p.omega[i] * ri), ri,
            0.0, p.omega[i], ri, g.xi, h, st);
        if constexpr (Commit) Law::store(H, k, st);
        if constexpr (Law::needs_rotation) p.tau[i] -= l.ti;
        p.fx[i] += l.fx;
        p.fy[i] += l.fy;
        if constexpr (Ledger) {
            if constexpr (Law::needs_rotation) s.diss_t -= l.pt;
            if constexpr (Law::stores_energy) s.spring += Law::spring_energy(st);
            s.diss_n += f.dn;
            s.elastic += f.el;
            s.wall_power += l.fx * v_box;
        }
    }
}

} // namespace detail

/// Zero the grain forces and evaluate every contact at time t (walls already placed). Commit =
/// true advances the contact histories by one time step dt (the one force evaluation of each
/// step of the time loop); false (integrator start-up, ledger probes) evaluates them without
/// moving the history.
template <class Law, bool Ledger, bool Commit = true>
inline void compute_forces(System& s, double t) {
    Particles& p = s.p;
    const std::size_t ng = static_cast<std::size_t>(p.ng);
    std::fill_n(p.fx.begin(), ng, 0.0);
    std::fill_n(p.fy.begin(), ng, 0.0);
    if constexpr (Law::needs_rotation) std::fill_n(p.tau.begin(), ng, 0.0);
    const double h = Commit ? s.dt : 0.0;
    const typename Law::Consts grain = Law::consts(s.mu, s.recipe->parts, false);
    const typename Law::Consts wall = Law::consts(s.mu_wall.value_or(s.mu), s.recipe->parts, true);
    ContactHistory& hist = s.nl.history();
    detail::KernelSums sums;
    detail::pair_pass<Law, Ledger, false, Commit>(s.nl.grain_pairs(), hist.gg, p, grain, h, sums);
    detail::pair_pass<Law, Ledger, true, Commit>(s.nl.wall_pairs(), hist.gw, p, wall, h, sums);
    const FlatWalls& fw = s.nl.flat();
    if (fw.enabled) {
        const double xb = s.drive.x(t), vb = s.drive.v(t);
        detail::flat_pass<Law, Ledger, Commit>(
            s.nl.left_plane(), hist.left, p, wall,
            detail::SideWall{fw.x_left, 1.0, fw.y_start_left, xb}, vb, h, sums);
        detail::flat_pass<Law, Ledger, Commit>(
            s.nl.right_plane(), hist.right, p, wall,
            detail::SideWall{fw.x_right, -1.0, fw.y_start_right, xb}, vb, h, sums);
    }
    if (fw.floor)
        detail::flat_pass<Law, Ledger, Commit>(s.nl.floor_plane(), hist.floor, p, wall,
                                               detail::Floor{fw.y_floor}, s.drive.v(t), h, sums);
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
