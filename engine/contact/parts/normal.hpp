// Normal slot: the elastic normal force (docs/model.md §1.3). One part today, Hertz.
#pragma once

#include <cmath>

#include "engine/contact/part.hpp"

namespace gs::engine::contact {

/// Hertz elastic force k sqrt(R_eff) xi^{3/2}, written xi sqrt(xi) (one sqrt per pair), with
/// the overlap guard's limit xi_lim = overlap_fraction * min(R_i, R_j).
struct Hertz {
    static constexpr const char* name = "hertz";
    struct Params {
        double k = 0;                  // (2/3) Y/(1-nu^2), dyn/cm^2
        double overlap_fraction = 0.5; // guard: xi_lim / min(R_i, R_j)
    };
    /// Recipe: k_r = k sqrt(R_eff) and xi_lim.
    static void coeffs(const Params& p, const PairShape& s, PairCoeffs& c) {
        c.k_r = p.k * std::sqrt(s.reff);
        c.xi_lim = p.overlap_fraction * s.rmin;
    }
    static double force(double k_r, double xi, double sqrt_xi) { return k_r * xi * sqrt_xi; }
    /// Stored elastic energy (2/5) k sqrt(R_eff) xi^{5/2} (the ledger's elastic term).
    static double energy(double k_r, double xi, double sqrt_xi) {
        return 0.4 * k_r * xi * xi * sqrt_xi;
    }
};

/// Linearised Hertz stiffness dF_el/dxi = (3/2) k_r sqrt(xi_ref) at the maximum overlap of an
/// elastic head-on impact at speed v, xi_ref = (5 m_eff v^2 / (4 k_r))^{2/5} (docs/model.md §3);
/// k_r = (2/3) Y/(1-nu^2) sqrt(R_eff) [dyn/cm^{3/2}], m_eff [g], v [cm/s] -> [dyn/cm]. The
/// reference of the Cundall-Strack spring stiffness k_t = k_t_ratio * this.
inline double linear_normal_stiffness(double k_r, double m_eff, double v) {
    const double xi_ref = std::pow(1.25 * m_eff * v * v / k_r, 0.4);
    return 1.5 * k_r * std::sqrt(xi_ref);
}

} // namespace gs::engine::contact
