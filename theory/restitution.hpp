// Restitution theory of the head-on viscoelastic Hertz contact: the exact two-body collision
// (docs/model.md §2.1, §2.5), the [MP11] Pade and the series in v* (§2.2), the paper's eta formula
// (§2.3), and the elastic Hertz contact time and maximum overlap (§3).
#pragma once

namespace gs::theory {

/// One head-on two-body contact (docs/model.md §1.3, §2.1). rho_H = (2/3) y_eff sqrt(reff),
/// B = gamma_n / y_eff, F_N = sqrt(reff) [ (2/3) y_eff xi^{3/2} + gamma_n sqrt(xi) xi' ].
struct Contact {
    double y_eff;      // Y/(1-nu^2), dyn/cm^2
    double gamma_n;    // g/(cm s); 0 is the elastic contact
    double reff;       // cm
    double meff;       // g
    bool clamp = true; // clamp the attractive force at 0 (§1.3)
};

/// Outcome of one collision with approach speed v0.
struct CollisionResult {
    double eps;          // coefficient of restitution -xi'(t_end)/v0
    double contact_time; // s; until F_N = 0 (clamped) or xi = 0 (unclamped)
    double xi_max;       // cm, largest overlap
};

/// Exact restitution of m_eff xi'' = -F_N, xi(0) = 0, xi'(0) = v0 (docs/model.md §2.1, §2.5).
/// Integrated with GSL odeiv2 rk8pd (first step t_c/1e4, epsabs = epsrel = 1e-12) in the elastic
/// units xi = X s, t = (X/v0) tau, X = (m_eff v0^2/rho_H)^{2/5}, where the ODE reads
/// s'' = -sqrt(s) (s + c s'), c = 1.5 B v0/X (= v*^2). The end event is xi = 0 (unclamped) or
/// F_N = 0 while separating (clamped; afterwards the relative velocity is constant); it and the
/// maximum overlap are located by bisection on the step to 1e-13 relative in time. Works for
/// gamma_n = 0 (eps = 1) up to heavily overdamped contacts (v* >> 1).
/// Throws std::invalid_argument unless y_eff, reff, meff, v0 > 0 and gamma_n >= 0 (all finite);
/// std::runtime_error if the integrator fails.
CollisionResult exact_collision(const Contact& c, double v0);

/// beta = (3/2) B (rho_H/m_eff)^{2/5}, s^{1/5} cm^{-1/5} (docs/model.md §2.2).
double beta(const Contact& c);

/// v* = beta^{1/2} v0^{1/10}, dimensionless (docs/model.md §2.2); eps depends on v* alone.
double vstar(const Contact& c, double v0);

/// [MP11] Pade approximant of the clamped eps(v*) (docs/model.md §2.2). Requires vstar >= 0.
double pade_restitution(double vstar);

/// The series eps = 1 + sum_{k=2}^{order} h_k v*^k of docs/model.md §2.2, order in [0, 9]; h_2 and
/// h_4 are the exact [R99] values -C1 and (3/5) C1^2 (C1 = 2^{-1/5} 5^{-2/5} sqrt(pi)
/// Gamma(3/5)/Gamma(21/10) = 1.15345), h_5..h_9 the 4-digit clamped values. Requires vstar >= 0.
double series_restitution(double vstar, int order = 9);

/// The paper's relative energy loss eta = 1.78 (tau v0/l)^{1/5}, tau = 1.5 B,
/// l = ((1/3) m_eff/(sqrt(reff) B gamma_n))^2 (docs/model.md §2.3); equals 1.78 4^{1/5} v*^2.
double paper_eta(const Contact& c, double v0);

/// Elastic Hertz contact time t_c = (4/5) B(2/5,1/2) (5/4)^{2/5} (m_eff/rho_H)^{2/5} v^{-1/5}
/// (= 3.2181 ...), s (docs/model.md §3). Throws std::invalid_argument for non-positive inputs.
double hertz_contact_time(double y_eff, double reff, double meff, double v);

/// Elastic Hertz maximum overlap xi_max = (5 m_eff v^2/(4 rho_H))^{2/5}, cm (docs/model.md §3).
/// Throws std::invalid_argument for non-positive inputs.
double hertz_max_overlap(double y_eff, double reff, double meff, double v);

/// Contact of two spheres of the given density (masses density (4/3) pi R^3): a pair of free
/// spheres (m_eff = m1 m2/(m1+m2)) or, if wall, sphere 1 against an immovable wall particle of
/// radius r2 (m_eff = m1). reff = r1 r2/(r1+r2) in both cases (docs/model.md §1.3, §2.4). Throws
/// std::invalid_argument unless y_eff, density, r1, r2 > 0 and gamma_n >= 0.
Contact sphere_pair(double y_eff, double gamma_n, double density, double r1, double r2, bool wall,
                    bool clamp = true);

} // namespace gs::theory
