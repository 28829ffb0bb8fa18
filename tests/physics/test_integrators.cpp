// Integrator convergence order on a smooth test problem (docs/model.md §4): a damped harmonic
// oscillator x'' = -w^2 x - 2 z w x', integrated by Gear-6 and velocity Verlet through their
// common interface (init/step with a force callable), against the closed-form solution.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/integrate/gear6.hpp"
#include "engine/integrate/verlet.hpp"
#include "engine/run/setup.hpp"
#include "gear_model.hpp"

using namespace gs::engine;

namespace {

constexpr double kW = 2.0 * M_PI, kZ = 0.1, kT = 2.0; // 2 periods

double exact_x(double t) { // x(0) = 1, v(0) = 0, underdamped
    const double wd = kW * std::sqrt(1 - kZ * kZ);
    return std::exp(-kZ * kW * t) * (std::cos(wd * t) + kZ * kW / wd * std::sin(wd * t));
}

/// d^k x/dt^k at t = 0 of the exact solution: from x'' = -w^2 x - 2 z w x' repeatedly.
double exact_derivative(int k) {
    double d[6] = {1.0, 0.0, 0, 0, 0, 0};
    for (int j = 2; j < 6; ++j)
        d[j] = -kW * kW * d[j - 2] - 2 * kZ * kW * d[j - 1];
    return d[k];
}

template <class Integ>
double error_at_end(double dt, bool exact_start = false) {
    System s;
    s.p.resize(1, 1);
    s.p.x = {1.0};
    s.p.mass = {1.0};
    s.p.inv_mass = {1.0};
    s.p.inv_inertia = {0.0};
    s.dt = dt;
    auto forces = [&](double) { s.p.fx[0] = -kW * kW * s.p.x[0] - 2 * kZ * kW * s.p.vx[0]; };
    Integ integ;
    integ.template init<false>(s, forces);
    if constexpr (std::is_same_v<Integ, Gear6>) {
        if (exact_start) {
            for (int k = 2; k <= 5; ++k) // r_k = dt^k/k! x^(k)
                integ.set_scaled(0, k, 0,
                                 std::pow(dt, k) / std::tgamma(k + 1.0) * exact_derivative(k));
        }
    }
    const long n = std::lround(kT / dt);
    for (long k = 0; k < n; ++k)
        integ.template step<false>(s, forces);
    return std::abs(s.p.x[0] - exact_x(kT));
}

template <class Integ>
double observed_order(bool exact_start = false, double dt = 1e-3) {
    const double e1 = error_at_end<Integ>(2 * dt, exact_start),
                 e2 = error_at_end<Integ>(dt, exact_start);
    return std::log2(e1 / e2);
}

} // namespace

TEST_CASE("integrators: velocity Verlet is second order on a smooth problem",
          "[physics][integrator]") {
    // The half-step velocity estimate v + a dt/2 errs by O(dt^2) in the damping force, which
    // keeps the global order at 2 (docs/model.md §4.2). Require 1.9 < order < 2.1 (asymptotic
    // range: the next term is O(dt) smaller, ~1 % at w dt = 0.006).
    const double order = observed_order<Verlet>();
    INFO("order " << order);
    CHECK(order > 1.9);
    CHECK(order < 2.1);
}

TEST_CASE("integrators: Gear-6 with the customary start-up converges at second order",
          "[physics][integrator]") {
    // With r_3..r_5 = 0 at start-up (docs/model.md §4.1) the first steps carry an O(dt^3) error in
    // r_3 that the corrector damps only partly: the global error is second order (docs/model.md
    // [NUM]), and far smaller than Verlet's at equal dt. Require order in (1.8, 2.2) and a
    // Gear error at least 10x below Verlet's.
    const double order = observed_order<Gear6>();
    INFO("order " << order);
    CHECK(order > 1.8);
    CHECK(order < 2.2);
    CHECK(error_at_end<Gear6>(1e-3) < 0.1 * error_at_end<Verlet>(1e-3));
}

TEST_CASE("integrators: Gear-6 started on the exact derivatives is fifth order",
          "[physics][integrator]") {
    // With r_2..r_5 from the exact solution the start-up error vanishes and the scheme shows
    // its nominal order q - 1 = 5 ([AT]; docs/model.md §4.1 [NUM]: ~5th order on a damped
    // oscillator). Measured at w dt = 0.025-0.05, where the error (~1e-9) is far above
    // rounding; require order in (4.5, 5.5).
    const double order = observed_order<Gear6>(true, 4e-3);
    INFO("order " << order);
    CHECK(order > 4.5);
    CHECK(order < 5.5);
}

namespace {

template <class Integ>
double damped_speed_after(double lambda_dt, long steps) {
    System s;
    s.p.resize(1, 1);
    s.p.vx = {1.0};
    s.p.mass = {1.0};
    s.p.inv_mass = {1.0};
    s.p.inv_inertia = {0.0};
    s.dt = 1.0;
    auto forces = [&](double) { s.p.fx[0] = -lambda_dt * s.p.vx[0]; };
    Integ integ;
    integ.template init<false>(s, forces);
    for (long k = 0; k < steps; ++k)
        integ.template step<false>(s, forces);
    return std::abs(s.p.vx[0]);
}

} // namespace

TEST_CASE("integrators: stability interval for velocity damping", "[physics][integrator]") {
    // x'' = -lambda x' (a sticking Haff-Werner contact, a normal dashpot). The constants that
    // dt: auto uses (setup.hpp) must be inside each scheme's stable interval, and 1.25x beyond
    // them the scheme must be unstable (so the constants are not needlessly small). 20000
    // steps: a stable run decays below 1, an unstable one grows past 1e10.
    CHECK(damped_speed_after<Gear6>(kGearDampingLimit, 20000) < 1.0);
    CHECK(!(damped_speed_after<Gear6>(1.25 * kGearDampingLimit, 20000) < 1e10)); // or NaN
    CHECK(damped_speed_after<Verlet>(kVerletDampingLimit * 0.999, 20000) < 1.0);
    CHECK(!(damped_speed_after<Verlet>(1.25 * kVerletDampingLimit, 20000) < 1e10));
}

TEST_CASE("integrators: Gear-6 is the documented scheme, step by step on a damped oscillator",
          "[physics][integrator]") {
    // On x'' = -w^2 x - lambda x' the scheme is linear, so the engine's state after n steps must
    // be M^n r(0) with M the one-step matrix built from docs/model.md §4.1 (gear_model.hpp:
    // predictor, force at the predicted position and velocity, corrector with c_0 = 3/20 ...
    // 1/60, the customary start-up). At w dt = 0.5, lambda dt = 0.1 the corrector's Delta is a
    // sizeable part of the state, so any coefficient or start-up off by a few % moves x by
    // ~1e-3. Bound: the two evaluate the same recurrence in a different association; each step
    // rounds at ~1e-16 times the row sums of M (<= 32, Pascal row 1 plus the corrector), and the
    // scheme is stable here (spectral radius < 1), so the difference stays below
    // n * 32 * 1.1e-16 = 7e-12 of the state's scale after n = 2000 steps: 1e-10.
    const double wdt = 0.5, ldt = 0.1;
    REQUIRE(gs::test::gear_spectral_radius(wdt, ldt) < 1.0);
    System s;
    s.p.resize(1, 1);
    s.p.x = {1.0};
    s.p.vx = {0.3};
    s.p.mass = {1.0};
    s.p.inv_mass = {1.0};
    s.p.inv_inertia = {0.0};
    s.dt = 1.0;
    auto forces = [&](double) { s.p.fx[0] = -wdt * wdt * s.p.x[0] - ldt * s.p.vx[0]; };
    Gear6 integ;
    integ.init<false>(s, forces);
    const gs::test::GearMatrix m = gs::test::gear_step_matrix(wdt, ldt);
    gs::test::GearState r = gs::test::gear_start(1.0, 0.3, wdt, ldt);
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
        integ.step<false>(s, forces);
        r = m * r;
        const double scale = std::max(std::abs(r(0)), std::abs(r(1))) + 1e-300;
        worst = std::max(
            {worst, std::abs(s.p.x[0] - r(0)) / scale, std::abs(s.p.vx[0] - r(1)) / scale});
        if (k < 50) {
            INFO("step " << k + 1 << ": engine x " << s.p.x[0] << ", model " << r(0));
            REQUIRE(std::abs(s.p.x[0] - r(0)) < 1e-10 * scale);
        }
    }
    INFO("largest relative difference over 2000 steps " << worst);
    CHECK(worst < 1e-10);
}

TEST_CASE("integrators: the damping limits are the schemes' own stability bounds",
          "[physics][integrator]") {
    // x'' = -lambda x' (w = 0). Gear-6: the position is neutral (eigenvalue 1 of M, x does not
    // feed back), the velocity's modes are those of M's lower 5x5 block; its spectral radius
    // crosses 1 at the scheme's limit, found here by bisection. kGearDampingLimit (dt: auto)
    // must be at or below it and within 5 % of it (docs/model.md §4.1: 0.163).
    // Verlet (docs/model.md §4.2), units dt = 1, L = lambda dt: a' = -L (v + a),
    // v' = v + (a + a')/2, the matrix [[1 - L/2, (1 - L)/2], [-L, -L]] with trace 1 - 3L/2 and
    // determinant -L/2; both roots lie in the unit disc iff |det| <= 1 and |trace| <= 1 + det,
    // i.e. L <= 1: kVerletDampingLimit = 1 is exact.
    auto radius = [](double ldt) {
        const gs::test::GearMatrix m = gs::test::gear_step_matrix(0.0, ldt);
        const Eigen::Matrix<double, 5, 5> b = m.bottomRightCorner<5, 5>();
        const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(b, false);
        double rho = 0;
        for (int k = 0; k < 5; ++k)
            rho = std::max(rho, std::abs(es.eigenvalues()(k)));
        return rho;
    };
    double lo = 0.01, hi = 1.0;
    REQUIRE(radius(lo) < 1.0);
    REQUIRE(radius(hi) > 1.0);
    for (int k = 0; k < 60; ++k)
        (radius(0.5 * (lo + hi)) < 1.0 ? lo : hi) = 0.5 * (lo + hi);
    INFO("Gear-6 damping limit (spectral radius 1) at lambda dt = " << lo);
    CHECK(kGearDampingLimit <= lo);
    CHECK(kGearDampingLimit > 0.95 * lo);
    CHECK(kVerletDampingLimit == 1.0);
    // The engine's scheme has this limit: 5 % inside it decays, 5 % beyond it grows.
    CHECK(damped_speed_after<Gear6>(0.95 * lo, 20000) < 1.0);
    CHECK(!(damped_speed_after<Gear6>(1.05 * lo, 20000) < 1.0));
}
