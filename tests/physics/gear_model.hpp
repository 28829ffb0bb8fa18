// Test helper: Gear-6 on a linear oscillator x'' = -w^2 x - lambda x', written as the one-step
// matrix of the scheme docs/model.md §4.1 documents (not the engine's code), for the tests of the
// integrator itself (tests/physics/test_integrators.cpp) and of the stability constants derived
// from it (tests/unit/analysis/test_stability.cpp).
//
// In scaled variables r_k = dt^k/k! x^(k), k = 0..5, one step is r <- (I + c g^T) P r: P the
// Pascal-triangle predictor (P_kj = C(j, k), j >= k), g^T r^p = Delta = (dt^2/2) a(r^p) - r_2^p
// with a = -w^2 r_0^p - lambda r_1^p/dt, i.e. g = (-(w dt)^2/2, -(lambda dt)/2, -1, 0, 0, 0), and
// c the corrector coefficients (3/20, 251/360, 1, 11/18, 1/6, 1/60). Being linear, the scheme's
// every property on this problem follows from this matrix: the trajectory (M^n r(0)) and the
// amplitude factor per step (its spectral radius).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace gs::test {

using GearMatrix = Eigen::Matrix<double, 6, 6>;
using GearState = Eigen::Matrix<double, 6, 1>;

/// The documented corrector coefficients (docs/model.md §4.1).
inline const double kGearC[6] = {3.0 / 20.0,  251.0 / 360.0, 1.0,
                                 11.0 / 18.0, 1.0 / 6.0,     1.0 / 60.0};

/// One Gear-6 step for x'' = -w^2 x - lambda x' at w dt = wdt, lambda dt = ldt.
inline GearMatrix gear_step_matrix(double wdt, double ldt) {
    GearMatrix P = GearMatrix::Zero();
    for (int k = 0; k < 6; ++k)
        for (int j = k; j < 6; ++j)
            P(k, j) = std::tgamma(j + 1.0) / (std::tgamma(k + 1.0) * std::tgamma(j - k + 1.0));
    Eigen::Matrix<double, 1, 6> g = Eigen::Matrix<double, 1, 6>::Zero();
    g(0) = -0.5 * wdt * wdt;
    g(1) = -0.5 * ldt;
    g(2) = -1.0;
    GearState c;
    for (int k = 0; k < 6; ++k)
        c(k) = kGearC[k];
    return (GearMatrix::Identity() + c * g) * P;
}

/// The documented start-up (r_1 = dt v, r_2 = dt^2 a(0)/2, r_3..r_5 = 0) in units dt = 1.
inline GearState gear_start(double x0, double v0, double wdt, double ldt) {
    GearState r = GearState::Zero();
    r(0) = x0;
    r(1) = v0;
    r(2) = 0.5 * (-wdt * wdt * x0 - ldt * v0);
    return r;
}

/// Largest |eigenvalue| of the step: the factor by which the dominant mode's amplitude changes
/// per step (> 1: it grows).
inline double gear_spectral_radius(double wdt, double ldt) {
    const Eigen::EigenSolver<GearMatrix> es(gear_step_matrix(wdt, ldt), false);
    double rho = 0;
    for (int k = 0; k < 6; ++k)
        rho = std::max(rho, std::abs(es.eigenvalues()(k)));
    return rho;
}

} // namespace gs::test
