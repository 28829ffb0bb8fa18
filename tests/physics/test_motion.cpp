// Motion under gravity and in free collisions (docs/model.md §1.4-1.5): free fall, a resting
// column, momentum conservation, the Coulomb limit in a sliding contact, and the spin
// conventions (gear-like rolling feels no friction, co-rotating spheres slip and lose energy).
#include <catch2/catch.hpp>
#include <cmath>

#include "bodies.hpp"
#include "engine/core/rng.hpp"

using namespace gs;
using test::Body;
using test::World;

TEST_CASE("motion: free fall is exact for both integrators", "[physics][motion]") {
    // Constant acceleration: both schemes integrate a quadratic trajectory exactly, so the only
    // error is rounding (~1e-16 relative per operation over 1e4 steps: bound 1e-10 cm).
    for (const bool gear : {true, false}) {
        World w;
        w.gravity = 981;
        w.gear6 = gear;
        w.dt = 1e-4;
        auto e = test::make_engine({{0, 100, 30, 50, 0, 1}}, w);
        const long n = 5000;
        e.advance(n);
        const double t = n * w.dt;
        CHECK(std::abs(e.sys.p.y[0] - (100 + 50 * t - 0.5 * 981 * t * t)) < 1e-9);
        CHECK(std::abs(e.sys.p.x[0] - (30 * t)) < 1e-9);
        CHECK(std::abs(e.sys.p.vy[0] - (50 - 981 * t)) < 1e-9);
    }
}

TEST_CASE("motion: a resting column has the Hertz equilibrium overlaps", "[physics][motion]") {
    // Three equal spheres stacked on a wall particle. At rest the contact below grain k
    // carries the weight of the grains above it: k_r xi^{3/2} = n m g, so
    // xi_n = (n m g / k_r)^{2/3} with k_r = (2/3) Y/(1-nu^2) sqrt(R/2). A discrete scheme at
    // rest has a = 0 exactly, so the only deviation is the residual of the damped oscillation
    // (gamma_n = 1e5: damping ratio ~0.4, decayed to < 1e-12 after 0.2 s) and rounding.
    for (const bool gear : {true, false}) {
        World w;
        w.gravity = 981;
        w.gamma_n = 1e5;
        w.gear6 = gear;
        w.dt = 1e-5;
        const double r = 1.0, m = test::sphere_mass(2, r);
        const double kr = 2.0 / 3.0 * 1e8 * std::sqrt(r / 2);
        auto xi = [&](int n) { return std::pow(n * m * 981 / kr, 2.0 / 3.0); };
        // Start each grain at its equilibrium height plus 1 % of an overlap.
        const double y1 = 2 * r - xi(3) * 0.99, y2 = y1 + 2 * r - xi(2) * 0.99,
                     y3 = y2 + 2 * r - xi(1) * 0.99;
        auto e = test::make_engine({{0, y1, 0, 0, 0, r},
                                    {0, y2, 0, 0, 0, r},
                                    {0, y3, 0, 0, 0, r},
                                    {0, 0, 0, 0, 0, r, true}},
                                   w);
        e.advance(100000);
        const auto& p = e.sys.p;
        CHECK(std::abs((2 * r - (p.y[0] - p.y[3])) / xi(3) - 1) < 1e-9);
        CHECK(std::abs((2 * r - (p.y[1] - p.y[0])) / xi(2) - 1) < 1e-9);
        CHECK(std::abs((2 * r - (p.y[2] - p.y[1])) / xi(1) - 1) < 1e-9);
        for (int i = 0; i < 3; ++i)
            CHECK(std::abs(p.vy[static_cast<std::size_t>(i)]) < 1e-9);
    }
}

TEST_CASE("motion: linear momentum is conserved in free collisions", "[physics][motion]") {
    // Newton's third law holds pair by pair in the kernel, and both correctors are linear in
    // the accelerations, so sum m v stays constant to rounding (relative 1e-12 of sum m |v|).
    for (const bool gear : {true, false}) {
        World w;
        w.gear6 = gear;
        w.dt = 1e-5;
        w.gamma_n = 2000;
        std::vector<Body> b;
        gs::engine::Rng rng(7);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                b.push_back({i * 2.9 + rng.uniform(-0.2, 0.2), j * 2.9 + rng.uniform(-0.2, 0.2),
                             rng.uniform(-300, 300), rng.uniform(-300, 300), rng.uniform(-100, 100),
                             rng.uniform(0.6, 1.4)});
        auto e = test::make_engine(b, w);
        auto momentum = [&](double& px, double& py, double& scale) {
            px = py = scale = 0;
            const auto& p = e.sys.p;
            for (std::size_t i = 0; i < b.size(); ++i) {
                px += p.mass[i] * p.vx[i];
                py += p.mass[i] * p.vy[i];
                scale += p.mass[i] * std::hypot(p.vx[i], p.vy[i]);
            }
        };
        double px0, py0, s0, px1, py1, s1;
        momentum(px0, py0, s0);
        const double e0 = test::total_energy(e);
        e.advance(3000); // 30 ms: many collisions
        momentum(px1, py1, s1);
        CHECK(std::abs(px1 - px0) < 1e-12 * s0);
        CHECK(std::abs(py1 - py0) < 1e-12 * s0);
        CHECK(test::total_energy(e) < e0); // collisions happened and dissipated
    }
}

TEST_CASE("motion: angular momentum is conserved in a frictionless free cloud (Verlet)",
          "[physics][motion]") {
    // Without friction every contact force is central (along the line of centres), so
    // sum m x_i x a_i = 0 at every step; velocity Verlet then keeps L = sum m (x v_y - y v_x) + I w
    // exactly: the half kicks add dt/2 sum m x x a = 0, the drift adds dt sum m v x v = 0. What is
    // left is rounding: ~1e-16 per term and step over 3000 steps, far below 1e-11 of
    // sum m |x x v| (the scale of the terms that cancel). The spins do not change at all.
    // (With friction L is not a constant of the law: the torques act with lever arms R_i, R_j
    // while the centres are R_i + R_j - xi apart, so each sliding contact changes L at the rate
    // -xi F_t; docs/model.md §1.4.)
    World w;
    w.gear6 = false;
    w.dt = 1e-5;
    w.gamma_n = 2000;
    w.friction = false;
    std::vector<Body> b;
    gs::engine::Rng rng(11);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            b.push_back({i * 2.9 + rng.uniform(-0.2, 0.2), j * 2.9 + rng.uniform(-0.2, 0.2),
                         rng.uniform(-300, 300), rng.uniform(-300, 300), rng.uniform(-100, 100),
                         rng.uniform(0.6, 1.4)});
    auto e = test::make_engine(b, w);
    auto angular = [&](double& l, double& scale) {
        l = scale = 0;
        const auto& p = e.sys.p;
        for (std::size_t i = 0; i < b.size(); ++i) {
            const double orb = p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]);
            l += orb + p.omega[i] / p.inv_inertia[i];
            scale += std::abs(orb) + std::abs(p.omega[i] / p.inv_inertia[i]);
        }
    };
    double l0, s0, l1, s1;
    angular(l0, s0);
    const double e0 = test::total_energy(e);
    e.advance(3000);
    angular(l1, s1);
    INFO("L " << l0 << " -> " << l1 << ", scale " << s0);
    CHECK(std::abs(l1 - l0) < 1e-11 * s0);
    CHECK(test::total_energy(e) < 0.99 * e0); // collisions happened
    for (std::size_t i = 0; i < b.size(); ++i)
        CHECK(e.sys.p.omega[i] == b[i].omega);
}

TEST_CASE("motion: a sliding contact transfers tangential impulse mu times the normal",
          "[physics][motion][coulomb]") {
    // Oblique collision with a large slip (g_t = 600 cm/s) and mu = 0.1: the viscous branch
    // gamma_s m_eff |g_t| exceeds mu F_N at every step, so the friction is capped throughout
    // and the step-by-step impulses satisfy sum |F_t| dt = mu sum F_N dt exactly (rounding).
    for (const bool gear : {true, false}) {
        World w;
        w.gear6 = gear;
        w.mu = 0.1;
        w.gamma_s = 1e4;
        auto e = test::make_engine({{0, 0, 125, 300, 0, 1}, {2.01, 0, -125, -300, 0, 1}}, w);
        double in = 0, it = 0;
        bool capped = true;
        const auto& p = e.sys.p;
        for (int k = 0; k < 2000; ++k) {
            e.advance(1);
            const double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1], d = std::hypot(dx, dy);
            if (d >= 2.0) continue;
            const double nx = dx / d, ny = dy / d;
            const double fn = p.fx[0] * nx + p.fy[0] * ny, ft = -p.fx[0] * ny + p.fy[0] * nx;
            const double gt =
                -(p.vx[0] - p.vx[1]) * ny + (p.vy[0] - p.vy[1]) * nx - (p.omega[0] + p.omega[1]);
            capped &= std::abs(gt) > 100; // still sliding (far from arrest)
            in += fn;
            it += std::abs(ft);
        }
        REQUIRE(in > 0);
        CHECK(capped);
        // fx, fy of the last evaluation are at the predicted state (Gear) or with the
        // half-step velocity estimate (Verlet), while n here is from the corrected positions:
        // the direction mismatch is O(v dt / d) ~ 1e-3 per step, second order in the ratio.
        CHECK(std::abs(it / in - 0.1) < 1e-6 * 0.1 + 1e-6);
    }
}

TEST_CASE("motion: spheres rolling like gears feel no friction, co-rotating ones slip",
          "[physics][motion][spin]") {
    // Equal spheres in a head-on collision. omega_1 R = -omega_2 R: g_t = 0 throughout, so the
    // spins are untouched and the energy loss is the normal one alone. omega_1 = omega_2:
    // g_t = -2 omega R, friction reduces |g_t| and dissipates extra energy (docs/model.md §1.4).
    for (const bool gear : {true, false}) {
        World w;
        w.gear6 = gear;
        auto run = [&](double o1, double o2, double& loss, double& w1, double& w2) {
            auto e = test::make_engine({{0, 0, 100, 0, o1, 1}, {2.01, 0, -100, 0, o2, 1}}, w);
            const double e0 = test::total_energy(e);
            e.advance(1000);
            loss = e0 - test::total_energy(e);
            w1 = e.sys.p.omega[0];
            w2 = e.sys.p.omega[1];
        };
        double l0, l_gear, l_co, a, c;
        run(0, 0, l0, a, c);
        run(50, -50, l_gear, a, c);
        CHECK(a == Approx(50.0).epsilon(1e-12));
        CHECK(c == Approx(-50.0).epsilon(1e-12));
        CHECK(std::abs(l_gear - l0) < 1e-9 * l0);
        run(50, 50, l_co, a, c);
        CHECK(std::abs(a - c) < 1e-9 * 50); // equal and same-signed torques: spins stay equal
        CHECK(a < 50);                      // slip reduced
        CHECK(l_co > l0 * 1.01);            // friction dissipated on top of the normal loss
    }
}
