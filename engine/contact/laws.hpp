// Contact laws composed at compile time from stateless parts (physics.md §1.3-1.4):
// normal elastic (Hertz) -> normal damping (none | viscoelastic) -> clamp policy -> tangential
// (none | Haff-Werner). Each part exposes `enabled` / `needs_rotation` flags so the kernel drops
// loads and branches for physics the scene does not have.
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
    static double force(double, double, double, double) { return 0.0; }
};

/// Haff-Werner viscous friction with Coulomb cap (§1.4). Returns the signed tangential force on
/// i along t = z x n: -sign(g_t) min(gamma_s m_eff |g_t|, mu F_N) = -clamp(gamma_s m_eff g_t,
/// -mu F_N, mu F_N). F_N is the clamped normal force, >= 0 under ClampZero; with NoClamp a
/// negative F_N gives no friction.
struct HaffWerner {
    static constexpr bool enabled = true;
    static constexpr bool needs_rotation = true;
    static double force(double gs_m, double mu, double fn, double g_t) {
        const double cap = mu * std::max(fn, 0.0);
        return -std::clamp(gs_m * g_t, -cap, cap);
    }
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
