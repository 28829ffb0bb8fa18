// Contact laws composed at compile time from stateless parts (physics.md §1.3-1.4b):
// normal elastic (Hertz) -> normal damping (none | viscoelastic) -> clamp policy -> tangential
// (none | Haff-Werner | Haff-Werner with the paper's torque signs | Cundall-Strack). Each part
// exposes `enabled` / `needs_rotation` / `history` / `paper_torques` flags so the kernel drops
// loads, branches and the per-contact history for physics the scene does not have.
#pragma once

#include <algorithm>
#include <cmath>

namespace gs::engine::contact {

/// Per-pair constants, cached when the pair list is built (style.md: cache R_eff, m_eff).
struct PairCoeffs {
    double k_r;    // (2/3) Y/(1-nu^2) sqrt(R_eff)         [dyn/cm^{3/2}]
    double g_r;    // gamma_n sqrt(R_eff)                   [g/(cm^{1/2} s)]
    double gs_m;   // gamma_s m_eff                         [g/s]
    double xi_lim; // guard: largest allowed overlap        [cm]
};

/// Linearised Hertz stiffness dF_el/dxi = (3/2) k_r sqrt(xi_ref) at the maximum overlap of an
/// elastic head-on impact at speed v, xi_ref = (5 m_eff v^2 / (4 k_r))^{2/5} (physics.md §3);
/// k_r = (2/3) Y/(1-nu^2) sqrt(R_eff) [dyn/cm^{3/2}], m_eff [g], v [cm/s] -> [dyn/cm]. The
/// reference of the Cundall-Strack spring stiffness k_t = k_t_ratio * this.
inline double linear_normal_stiffness(double k_r, double m_eff, double v) {
    const double xi_ref = std::pow(1.25 * m_eff * v * v / k_r, 0.4);
    return 1.5 * k_r * std::sqrt(xi_ref);
}

/// Hertz elastic force k sqrt(R_eff) xi^{3/2}, written xi sqrt(xi) (one sqrt per pair).
struct HertzElastic {
    static double force(double k_r, double xi, double sqrt_xi) { return k_r * xi * sqrt_xi; }
    /// Stored elastic energy (2/5) k sqrt(R_eff) xi^{5/2} (for the energy ledger).
    static double energy(double k_r, double xi, double sqrt_xi) {
        return 0.4 * k_r * xi * xi * sqrt_xi;
    }
};

struct NoDamping {
    static constexpr bool enabled = false;
    static double force(double, double, double) { return 0.0; }
};

/// Viscoelastic damping gamma_n sqrt(R_eff) sqrt(xi) xi_dot [BSHP], xi_dot > 0 on approach.
struct Viscoelastic {
    static constexpr bool enabled = true;
    static double force(double g_r, double sqrt_xi, double xi_dot) {
        return g_r * sqrt_xi * xi_dot;
    }
};

/// Attractive-force policy (§1.3): the surfaces separate when the force vanishes.
struct ClampZero {
    static double apply(double fn) { return std::max(fn, 0.0); }
};
struct NoClamp {
    static double apply(double fn) { return fn; }
};

struct NoTangential {
    static constexpr bool enabled = false;
    static constexpr bool needs_rotation = false;
    static constexpr bool history = false;
    static constexpr bool paper_torques = false;
    static double force(double, double, double, double) { return 0.0; }
};

/// Haff-Werner viscous friction with Coulomb cap (§1.4). Returns the signed tangential force on
/// i along t = z x n: -sign(g_t) min(gamma_s m_eff |g_t|, mu F_N) = -clamp(gamma_s m_eff g_t,
/// -mu F_N, mu F_N). F_N is the clamped normal force, >= 0 under ClampZero; with NoClamp a
/// negative F_N gives no friction.
struct HaffWerner {
    static constexpr bool enabled = true;
    static constexpr bool needs_rotation = true;
    static constexpr bool history = false;
    static constexpr bool paper_torques = false;
    static double force(double gs_m, double mu, double fn, double g_t) {
        const double cap = mu * std::max(fn, 0.0);
        return -std::clamp(gs_m * g_t, -cap, cap);
    }
};

/// Haff-Werner with the torque signs printed in the paper (physics.md §1.4, §7.1), for
/// sensitivity studies only. Reading: n_S = -t, so the paper's v_rel = -g_t and its
/// F_S = sign(v_rel) min(gamma_s m_eff |v_rel|, mu F_N) is the force on i along t, the same
/// force as HaffWerner; the torques are taken as printed, M_i = +F_S R_i, M_j = -F_S R_j. So j
/// (the wall particle at wall contacts, the higher index in a grain pair) gets the consistent
/// torque and i the opposite one: friction then spins i up instead of down, |g_t| of a grain on a
/// wall grows and the contact can gain energy.
struct HaffWernerPaper : HaffWerner {
    static constexpr bool paper_torques = true;
};

/// Cundall-Strack tangential spring with Coulomb limit (physics.md §1.4b, Luding's truncation).
/// zeta (cm) is the contact's accumulated tangential displacement before this evaluation and
/// comes back as the value after it; h is the time it advances (the step dt in the time loop,
/// 0 when forces are only probed). Trial force F* = -k_t (zeta + g_t h) - gamma_t m_eff g_t;
/// beyond mu F_N it is cut to mu F_N sign(F*) (the trial's direction; physics.md's
/// "-mu F_N sign(F*)" has a sign slip: the cut force must keep the trial's direction) and the
/// spring shortened to zeta = -(F_t + gamma_t m_eff g_t)/k_t, so a sliding contact does not keep
/// storing energy. Returns the signed force on i along t.
struct CundallStrack {
    static constexpr bool enabled = true;
    static constexpr bool needs_rotation = true;
    static constexpr bool history = true;
    static constexpr bool paper_torques = false;
    static double force(double k_t, double gt_m, double mu, double fn, double g_t, double h,
                        double& zeta) {
        double z = zeta + g_t * h;
        const double damp = gt_m * g_t;
        double f = -k_t * z - damp;
        const double cap = mu * std::max(fn, 0.0);
        if (std::abs(f) > cap) {
            f = std::copysign(cap, f);
            z = -(f + damp) / k_t;
        }
        zeta = z;
        return f;
    }
    /// Energy stored in the spring, (1/2) k_t zeta^2 (for the energy ledger).
    static double energy(double k_t, double zeta) { return 0.5 * k_t * zeta * zeta; }
};

/// A complete law. Params are the scene-wide constants; PairCoeffs the per-pair ones.
template <class Damping, class Clamp, class Tangential>
struct ContactLaw {
    using damping = Damping;
    using clamp = Clamp;
    using tangential = Tangential;
    static constexpr bool needs_rotation = Tangential::needs_rotation;

    /// Normal force magnitude along n (on i), after the clamp policy.
    static double normal(const PairCoeffs& c, double xi, double sqrt_xi, double xi_dot) {
        double fn = HertzElastic::force(c.k_r, xi, sqrt_xi);
        if constexpr (Damping::enabled) fn += Damping::force(c.g_r, sqrt_xi, xi_dot);
        return Clamp::apply(fn);
    }
};

} // namespace gs::engine::contact
