// The constant_torque rolling part against theory (docs/contact-laws.md): a sphere rolling on a
// flat support decelerates at (5/7) mu_r g (R_r / R), with the steady slip the viscous
// Haff-Werner friction needs, and the energy ledger closes with the rolling dissipation.
#include <catch2/catch.hpp>
#include <cmath>

#include "bodies.hpp"

using namespace gs;
using test::kg;
using test::kHertz;
using test::World;

namespace {

// A grain (R = 1, I = 0.4 m R^2) on a wall particle of radius R_w = 1e6 at its Hertz
// equilibrium overlap, rolling at v0 = 40 cm/s without slip (omega R = -v0); mu_r = 0.1,
// omega_roll = 10 rad/s (the grain stays above it: |omega| >= 17.5 rad/s over the 0.32 s run).
constexpr double r = 1.0, rw = 1e6, v0 = 40.0, mu_r = 0.1;

World rolling_world(bool gear) {
    World w;
    w.gravity = kg;
    w.gear6 = gear;
    w.gamma_n = 1e5; // damps the normal ringing (as in the sliding test of test_tangential.cpp)
    w.rolling.mu_roll = mu_r;
    w.rolling.omega_roll = 10.0;
    return w;
}

engine::Engine rolling_grain(const World& w) {
    const double m = test::sphere_mass(w.density, r);
    const double xi_eq = std::pow(m * kg / (kHertz * std::sqrt(r * rw / (r + rw))), 2.0 / 3.0);
    return test::make_engine({{0, rw + r - xi_eq, v0, 0, -v0 / r, r}, {0, 0, 0, 0, 0, rw, true}},
                             w);
}

} // namespace

TEST_CASE("rolling: a sphere rolling on a flat support decelerates at (5/7) mu_r g",
          "[physics][rolling]") {
    // Rolling torque M = -mu_r R_r F_n (F_n = m g, R_r = R R_w/(R + R_w)) and friction F on the
    // grain: m a = F, I a / R = -F R - mu_r R_r m g, so a = -mu_r g (R_r/R) / (1 + I/(m R^2))
    // = -(5/7) mu_r g (R_r/R) = -70.07 cm/s^2. The friction F = m a is carried by the viscous
    // Haff-Werner branch (|F| < mu m g) at the steady slip g_t = |a| / gamma_s = 0.0701 cm/s,
    // reached at the rate gamma_s (1 + m R^2 / I) = 3500 /s: from t1 = 20 ms on (e^-70) v and
    // omega R fall at the same rate a. Deviations: the tilt of the support, x/R_w <= 1e-5 over
    // the 10 cm rolled, gives g x/R_w <= 0.01 cm/s^2 = 1.4e-4 of a; F_n differs from m g by the
    // centripetal m v^2/R_w (2e-6) and the damped ringing; the integrators are exact for
    // constant forces. Tolerance 5e-4 on a, and 2e-3 on the slip (the tilt's share of F, its
    // 1.4e-4 of a, over 7/5 of a, plus the ringing of F_n).
    const double reff = r * rw / (r + rw);
    const double a = -5.0 / 7.0 * mu_r * kg * reff / r;
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        const World w = rolling_world(gear);
        auto e = rolling_grain(w);
        const long n1 = 2000, n2 = 32000; // t1 = 20 ms, t2 = 320 ms
        e.advance(n1);
        const double v1 = e.sys.p.vx[0], w1 = e.sys.p.omega[0] * r;
        e.advance(n2 - n1);
        const double v2 = e.sys.p.vx[0], w2 = e.sys.p.omega[0] * r;
        const double dt = static_cast<double>(n2 - n1) * w.dt;
        CHECK((v2 - v1) / dt == Approx(a).epsilon(5e-4));
        CHECK(-(w2 - w1) / dt == Approx(a).epsilon(5e-4));
        // Slip g_t = -(v + omega R) (n = +y): the friction's viscous branch, F = -gamma_s m g_t.
        CHECK(-(v2 + w2) == Approx(a / w.gamma_s).epsilon(2e-3));
        CHECK(e.sys.p.omega[0] * r < -15.0); // still outside the linear zone (omega_roll = 10)
    }
}

TEST_CASE("rolling: the energy ledger closes with the rolling dissipation", "[physics][rolling]") {
    // Over 0.32 s the grain loses (1/2) m (1 + 2/5)(v0^2 - v^2) ~ 7e3 erg, almost all of it to
    // the rolling torque (its power mu_r R_r F_n |omega| vs the slip's F g_t: about 600 to 1). The
    // ledger's trapezoidal sums of the rates are second order in dt on these smooth rates; the
    // residual is the integrators' energy error of the rolling grain and its damped normal
    // ringing: well below 1e-6 of the dissipation (4e-11 measured); 1e-5 keeps a margin. Without
    // the rolling term in the dissipation, the residual would be the full 7e3 erg.
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        World w = rolling_world(gear);
        w.ledger = true;
        auto e = rolling_grain(w);
        e.reset_ledger();
        const double e0 = e.mechanical_energy();
        e.advance(32000);
        const double lost = e0 - e.mechanical_energy();
        REQUIRE(lost > 6e3);
        CHECK(e.sys.ledger.diss_tangential == Approx(lost).epsilon(1e-5));
        CHECK(std::abs(e.ledger_residual()) < 1e-5 * lost);
    }
}
