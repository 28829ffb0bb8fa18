// The flat floor (container.bottom: flat, engine/run/forces.hpp flat_pass with the Floor geometry):
// the same contact as a flat side wall turned by 90 degrees, and, under gravity, a sphere sliding
// on it ends rolling at 5/7 of its speed with the Coulomb deceleration mu g while it slides.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "tests/physics/bodies.hpp"

using namespace gs;
using engine::contact::TangentialLaw;
using test::Body;
using test::World;

TEST_CASE("floor: an oblique spinning impact on the floor is the left wall's, turned by 90 deg",
          "[physics][floor][walls]") {
    // The rotation (x, y) -> (y, -x) takes the floor's normal (0, 1) to the left wall's (1, 0)
    // and keeps the sense of rotation, so a grain hitting the floor with (v_x, v_y, omega) must
    // leave it exactly as a grain hitting the left wall with (v_y, -v_x, omega) leaves the wall:
    // v'_x = v_y, v'_y = -v_x, omega' = omega. Both passes evaluate the same law on the same
    // numbers (normal speed, slip, spin), with the other component of n exactly 0, so the
    // results agree to rounding (1e-12 of the speeds); the impact is violent enough (v = 300 cm/s,
    // spin 800 /s) to reach the Coulomb cap and the viscous part of each law.
    const double v_n = 200, v_t = 150, w0 = 800;
    for (const bool gear : {true, false}) {
        for (const TangentialLaw f : {TangentialLaw::haff_werner, TangentialLaw::cundall_strack,
                                      TangentialLaw::haff_werner_paper_slip, TangentialLaw::none}) {
            INFO((gear ? "gear6 " : "verlet ") << int(f));
            World w;
            w.gear6 = gear;
            w.tangential = f;
            w.gamma_t = 200;
            World wf = w, ww = w;
            wf.flat.floor = true;
            wf.flat.y_floor = 0;
            ww.flat.enabled = true;
            ww.flat.x_left = 0;
            ww.flat.x_right = 1e3;
            ww.flat.y_start_left = ww.flat.y_start_right = -1e4;
            const double gap0 = 1.0 + 2 * v_n * w.dt;
            auto ef = test::make_engine({Body{0, gap0, v_t, -v_n, w0, 1}}, wf);
            auto ew = test::make_engine({Body{gap0, 0, -v_n, -v_t, w0, 1}}, ww);
            ef.advance(1500);
            ew.advance(1500);
            const auto& a = ef.sys.p;
            const auto& b = ew.sys.p;
            REQUIRE(a.vy[0] > 0.3 * v_n); // it bounced
            const double tol = 1e-12 * (v_n + v_t);
            CHECK(std::abs(b.vx[0] - a.vy[0]) < tol);
            CHECK(std::abs(b.vy[0] + a.vx[0]) < tol);
            CHECK(std::abs(b.omega[0] - a.omega[0]) < 1e-12 * w0);
            CHECK(std::abs(b.x[0] - a.y[0]) < 1e-12 * gap0 * 10);
        }
    }
}

TEST_CASE("floor: a sphere sliding on the floor decelerates at mu g and rolls at 5/7 v0",
          "[physics][floor][tangential]") {
    // A sphere (R = 1, I = 0.4 m R^2) rests on the floor at its Hertz equilibrium overlap
    // (k xi^{3/2} sqrt(R) = m g, k = 2/3 y_eff), so F_N = m g from the first step, and is given
    // v0 = 20 cm/s without spin. While it slides, gamma_s m |g_t| >> mu m g, so the friction is
    // the Coulomb cap mu F_N: dv/dt = -mu g exactly, and both integrators are exact for a
    // constant force (rounding). Friction and the normal force act at the contact point, gravity
    // along the line through it, so the angular momentum about it, m v R + I omega, is kept by
    // any friction law: once the slip has decayed the sphere rolls at v0 m R^2 / (m R^2 + I)
    // = 5/7 v0. The end state is reached after the sliding time 2/7 v0 / (mu g) = 11.6 ms plus
    // the viscous decay of the slip at the rate gamma_s (1 + m R^2 / I) = 3500 /s (e^-70 after
    // another 20 ms); the overlap's small changes move the lever arm by xi/R ~ 1e-5, below the
    // bound 1e-4 of the roll speed.
    const double g = 981, mu = 0.5, v0 = 20, R = 1;
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        World w;
        w.gear6 = gear;
        w.gravity = g;
        w.mu = mu;
        w.gamma_n = 0; // no damping: the equilibrium start leaves no normal oscillation to damp
        w.flat.floor = true;
        w.flat.y_floor = 0;
        const double m = test::sphere_mass(w.density, R), k = 2.0 / 3.0 * w.y_eff;
        const double xi = std::pow(m * g / (k * std::sqrt(R)), 2.0 / 3.0);
        auto e = test::make_engine({Body{0, R - xi, v0, 0, 0, R}}, w);
        const double t1 = 5e-3; // sliding until 11.6 ms
        e.advance(std::lround(t1 / w.dt));
        CHECK(std::abs(e.sys.p.vx[0] - (v0 - mu * g * t1)) < 1e-9 * v0);
        e.advance(std::lround(40e-3 / w.dt));
        const auto& p = e.sys.p;
        CHECK(std::abs(p.vx[0] - 5.0 / 7.0 * v0) < 1e-4 * v0);
        CHECK(std::abs(p.vx[0] + p.omega[0] * R) < 1e-4 * v0); // rolling: no slip left
        CHECK(std::abs(p.y[0] - (R - xi)) < 1e-3 * xi);        // still resting on the floor
    }
}
