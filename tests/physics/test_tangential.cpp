// Tangential laws against theory (docs/model.md §1.4, §1.4b): the Cundall-Strack spring holds a
// loaded contact (Haff-Werner creeps), is cut to mu F_N while sliding, oscillates when stuck with
// the period of k_t and the contact's translational and rotational inertia, and keeps its
// history across list rebuilds; the paper's printed torque signs let a contact gain energy;
// wall contacts use the wall's own mu.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <tuple>
#include <vector>

#include "bodies.hpp"

using namespace gs;
using engine::contact::SpringCoeffs;
using engine::contact::TangentialLaw;
using test::Body;
using test::kg;
using test::kHertz;
using test::World;

namespace {

/// A grain of radius 1 squeezed between two vertical flat walls (overlap xi0 with each) under
/// gravity: the walls' normal forces k_r xi0^{3/2} (k_r = (2/3) Y sqrt(R), R_eff = R) are
/// horizontal and cancel exactly (mirror-symmetric geometry, exactly representable numbers),
/// the two friction forces point up, and their torques cancel exactly, so omega stays 0.
World squeeze(double xi0, bool gear, TangentialLaw f) {
    World w;
    w.gravity = kg;
    w.gear6 = gear;
    w.tangential = f;
    w.gamma_t = 1e3;
    w.flat.enabled = true;
    w.flat.x_left = 0.0;
    w.flat.x_right = 2.0 * (1.0 - xi0);
    w.flat.y_start_left = w.flat.y_start_right = -1e4; // straight walls everywhere near the grain
    return w;
}

double normal_force_squeeze(double xi0) {
    return kHertz * xi0 * std::sqrt(xi0); // sqrt(R) = 1
}

} // namespace

TEST_CASE("tangential: Cundall-Strack holds a loaded contact still, Haff-Werner creeps",
          "[physics][tangential][cundall_strack]") {
    // xi0 = 1/64: F_N = 1.30e5 dyn per wall, so the Coulomb limit 2 mu F_N = 1.3e5 dyn is 16x the
    // weight m g = 8.2e3 dyn. Cundall-Strack: m y'' = -m g - 2 k_t zeta - 2 gamma_t m y' with
    // Omega^2 = 2 k_t / m = 7.5e5 /s^2 and gamma_t = 1e3 /s (overdamped; slow root 497 /s): after
    // 50 ms the transient is e^-25 = 1.5e-11 of the initial one, and the springs hold
    // 2 k_t zeta = -m g (the discrete scheme's fixed point: a = 0 and g_t = 0, so rounding only,
    // 1e-9). The grain then stays put: over another 0.5 s its height changes by < 1e-9 cm
    // (rounding of the force balance). Haff-Werner has no spring: 2 gamma_s m v = -m g gives a
    // steady creep v = -g / (2 gamma_s) = -0.49 cm/s (reached after 0.5 ms; the discrete
    // schemes have the same fixed point, so 1e-9 relative), 0.245 cm in 0.5 s.
    const double xi0 = 1.0 / 64.0, m = test::sphere_mass(2, 1);
    REQUIRE(m * kg < 2 * 0.5 * normal_force_squeeze(xi0));
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        {
            auto e = test::make_engine({{1 - xi0, 0, 0, 0, 0, 1}},
                                       squeeze(xi0, gear, TangentialLaw::cundall_strack));
            e.advance(5000);
            const auto& h = e.sys.nl.history();
            REQUIRE(h.left.size() == 1);
            REQUIRE(h.right.size() == 1);
            const double k_t = h.left.coeffs_as<SpringCoeffs>(0).k_t, zeta_eq = -m * kg / (2 * k_t);
            CHECK(h.left.state[0] == Approx(zeta_eq).epsilon(1e-9));
            CHECK(h.right.state[0] == Approx(-zeta_eq).epsilon(1e-9));
            // The height follows the spring up to the first-order history update during the
            // transient (zeta sums the slip at the force evaluations, y the integrator's
            // velocities): a fraction of dt * |v|max ~ 1e-5 * 0.5 cm/s of zeta_eq ~ 1.3e-3 cm.
            CHECK(std::abs(e.sys.p.y[0] - zeta_eq) < 1e-2 * std::abs(zeta_eq));
            const double y1 = e.sys.p.y[0];
            e.advance(50000);
            CHECK(std::abs(e.sys.p.y[0] - y1) < 1e-9);
            CHECK(std::abs(e.sys.p.vy[0]) < 1e-9);
            CHECK(e.sys.p.omega[0] == 0.0);
        }
        {
            World w = squeeze(xi0, gear, TangentialLaw::haff_werner);
            auto e = test::make_engine({{1 - xi0, 0, 0, 0, 0, 1}}, w);
            e.advance(5000);
            const double v = -kg / (2 * w.gamma_s), y1 = e.sys.p.y[0];
            CHECK(e.sys.p.vy[0] == Approx(v).epsilon(1e-9));
            e.advance(50000);
            CHECK(e.sys.p.y[0] - y1 == Approx(0.5 * v).epsilon(1e-9));
        }
    }
}

TEST_CASE("tangential: a sliding Cundall-Strack contact carries exactly mu F_N",
          "[physics][tangential][cundall_strack][coulomb]") {
    // xi0 = 1/1024: 2 mu F_N = 2035 dyn < m g = 8219 dyn, so after the springs load (well within
    // the first 20 ms) both contacts slide: each carries mu F_N exactly (the Luding cut), the
    // friction is constant, and the grain falls with a = -g + 2 mu F_N / m. Both schemes
    // integrate a constant acceleration exactly once Gear's higher derivatives of the stick-slip
    // onset have decayed (geometrically, within a few steps): 1e-9 relative over 20 ms. The force
    // ratio is checked at every step of that window from the stored force (rounding: 1e-12).
    const double xi0 = 1.0 / 1024.0, m = test::sphere_mass(2, 1);
    const double fn = normal_force_squeeze(xi0), mu = 0.5;
    REQUIRE(2 * mu * fn < m * kg);
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        auto e = test::make_engine({{1 - xi0, 0, 0, 0, 0, 1}},
                                   squeeze(xi0, gear, TangentialLaw::cundall_strack));
        e.advance(2000);
        const double v1 = e.sys.p.vy[0], t1 = e.sys.time();
        double worst = 0;
        for (int k = 0; k < 2000; ++k) {
            e.advance(1);
            worst = std::max(worst, std::abs(e.sys.p.fy[0] / (2 * fn) - mu));
            CHECK(e.sys.p.fx[0] == 0.0);
        }
        CHECK(worst < 1e-12);
        const double a = -kg + 2 * mu * fn / m;
        CHECK(e.sys.p.vy[0] - v1 == Approx(a * (e.sys.time() - t1)).epsilon(1e-9));
        CHECK(e.sys.p.omega[0] == 0.0);
    }
}

TEST_CASE("tangential: a stuck Cundall-Strack contact oscillates with the period of k_t and "
          "the contact's translational and rotational inertia",
          "[physics][tangential][cundall_strack]") {
    // A grain (R = 1) resting on a wall particle of radius 1e4 (locally flat) at its Hertz
    // equilibrium overlap, pushed sideways at v0 = 0.2 cm/s, gamma_t = 0. With zeta the spring
    // elongation, m x'' = k_t zeta and I phi'' = k_t zeta R give
    // zeta'' = -k_t (1/m + R^2/I) zeta: Omega^2 = k_t (1 + 1/kappa) / m (kappa = 0.4; 3.5x the
    // value without rotation), while m R x' - I phi' is conserved (free rolling at v0/(1+kappa)).
    // Stuck throughout: peak |F_t| = k_t v0 / Omega = 550 dyn < mu m g = 4100 dyn. Geometry: the
    // rolling drift (0.14 cm/s, 0.01 cm over the run) tilts the normal by 1e-6 rad: a tangential
    // gravity component of 1e-5 of the spring force, far below the bound. Numerics: the history
    // update zeta += g_t dt with the slip at the force evaluation is first order in time, which
    // shifts the force by ~dt/2 (a small numerical damping, rate ~Omega^2 dt/4) and the
    // frequency only at second order, ~(Omega dt)^2/12 = 1.1e-5 (Omega dt = 0.011; measured
    // 0.9e-5 Gear-6, 1.8e-5 Verlet); the zero crossings are located by linear interpolation
    // (error (Omega dt)^2/8 of a step). Bound: 1e-4 relative, 5x the largest expected error
    // and 1/4000 of the difference made by the rotational inertia (sqrt(3.5) = 1.87).
    const double r = 1.0, rw = 1e4, m = test::sphere_mass(2, r);
    const double reff = r * rw / (r + rw);
    const double xi_eq = std::pow(m * kg / (kHertz * std::sqrt(reff)), 2.0 / 3.0);
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        World w;
        w.gravity = kg;
        w.gear6 = gear;
        w.gamma_n = 1e5; // damps any normal ringing
        w.tangential = TangentialLaw::cundall_strack;
        w.gamma_t = 0;
        auto e =
            test::make_engine({{0, rw + r - xi_eq, 0.2, 0, 0, r}, {0, 0, 0, 0, 0, rw, true}}, w);
        const auto& h = e.sys.nl.history().gw;
        REQUIRE(h.size() == 1);
        const double k_t = h.coeffs_as<SpringCoeffs>(0).k_t;
        const double omega = std::sqrt(k_t * (1.0 / m + r * r / (0.4 * m * r * r)));
        const double period = 2 * std::numbers::pi / omega;
        std::vector<double> crossings;
        double z_prev = 0, t_prev = e.sys.time(), zmax = 0;
        const long steps = std::lround(10.25 * period / w.dt);
        for (long k = 0; k < steps; ++k) {
            e.advance(1);
            const double z = h.state[0], t = e.sys.time();
            zmax = std::max(zmax, std::abs(z));
            if (k > 0 && (z > 0) != (z_prev > 0))
                crossings.push_back(t_prev + (t - t_prev) * z_prev / (z_prev - z));
            z_prev = z;
            t_prev = t;
        }
        REQUIRE(crossings.size() >= 20);
        const double measured =
            2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
        INFO("period: measured " << measured << " s, theory " << period << " s, k_t " << k_t);
        CHECK(std::abs(measured / period - 1) < 1e-4);
        CHECK(k_t * zmax < 0.5 * m * kg); // stuck (mu = 0.5): never at the Coulomb cap
        // Amplitude: v0 / Omega without the history's numerical damping (rate Omega^2 dt/4,
        // above); the largest |zeta| is the first peak, a quarter period in, lowered by
        // exp(-Omega^2 dt/4 * pi/(2 Omega)) = 1 - pi Omega dt/8 (4.5e-3). Left over: the peak's
        // sampling at steps ((Omega dt)^2/8 = 1.6e-5), the decay's second-order term (1e-5), the
        // rate estimate's own O(Omega dt) relative error (5e-5) and the tilt (1e-5): 1e-4.
        const double peak = 0.2 / omega * (1 - std::numbers::pi * omega * w.dt / 8);
        CHECK(std::abs(zmax / peak - 1) < 1e-4);
    }
}

TEST_CASE("tangential: the spring history survives list rebuilds bit for bit",
          "[physics][tangential][cundall_strack][neighbor]") {
    // Two grains stacked on a wall particle of radius 1e4, both contacts loaded and oscillating
    // (stuck springs). A forced rebuild every 13 steps must not change anything: every list has
    // at most two pairs in the same order, so the forces are the same operations in the same
    // order, and the remapped history must equal the carried one exactly.
    const double r = 1.0, rw = 1e4, m = test::sphere_mass(2, r);
    const double k_gg = kHertz * std::sqrt(0.5), k_gw = kHertz * std::sqrt(r * rw / (r + rw));
    const double xi_gg = std::pow(m * kg / k_gg, 2.0 / 3.0);
    const double xi_gw = std::pow(2 * m * kg / k_gw, 2.0 / 3.0);
    const double yb = rw + r - xi_gw, ya = yb + 2 * r - xi_gg;
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        World w;
        w.gravity = kg;
        w.gear6 = gear;
        w.tangential = TangentialLaw::cundall_strack;
        w.gamma_t = 100;
        const std::vector<Body> b = {
            {0, yb, -0.2, 0, 0, r}, {0, ya, 0.3, 0, 0.1, r}, {0, 0, 0, 0, 0, rw, true}};
        auto e1 = test::make_engine(b, w);
        auto e2 = test::make_engine(b, w);
        const long builds0 = e2.rebuilds();
        for (int k = 0; k < 3000; ++k) {
            e1.advance(1);
            e2.advance(1);
            if (k % 13 == 5) e2.sys.nl.build(e2.sys.p, 0.0);
        }
        CHECK(e2.rebuilds() - builds0 > 200);
        const auto& p1 = e1.sys.p;
        const auto& p2 = e2.sys.p;
        for (const auto col : {&engine::Particles::x, &engine::Particles::y, &engine::Particles::vx,
                               &engine::Particles::vy, &engine::Particles::omega}) {
            CHECK(std::memcmp((p1.*col).data(), (p2.*col).data(), 2 * sizeof(double)) == 0);
        }
        const auto &h1 = e1.sys.nl.history(), &h2 = e2.sys.nl.history();
        REQUIRE(h1.gg.size() == 1);
        REQUIRE(h2.gg.size() == 1);
        CHECK(h1.gg.state[0] != 0.0); // loaded springs: the comparison is not vacuous
        CHECK(h1.gw.find(engine::pair_key(p1, 0, 2)) != 0.0);
        CHECK(h1.gg.state[0] == h2.gg.state[0]);
        CHECK(h1.gw.find(engine::pair_key(p1, 0, 2)) == h2.gw.find(engine::pair_key(p2, 0, 2)));
    }
}

TEST_CASE("tangential: the paper's printed torque signs let a contact gain energy",
          "[physics][tangential][haff_werner_paper]") {
    // A grain (R = 1, I = 0.4 m R^2) hits the left flat wall head-on at v0 = 100 cm/s with spin
    // omega0 = 1000 /s, elastic normal force (gamma_n = 0), mu = 0.5. The slip g_t = v_y - omega R
    // starts at -1000 cm/s and stays below -650 cm/s, where gamma_s m |g_t| >= 5.4e6 dyn exceeds
    // mu F_N <= 7e5 dyn: capped throughout, so at every force evaluation F_t = mu F_N along +y.
    // Both integrators are linear in the forces, so exactly (rounding, 1e-12):
    //   dv_y = mu dv_x  and  d omega = -/+ (m R / I) dv_y  (consistent / paper torque on i).
    // The wall returns dv_x = 2 v0 (elastic; engine restitution error < 1e-3). By hand:
    //   consistent: omega -> 1000 - 2.5 * 100 = 750 /s, dE = m/2 (100^2 + 0.4 (750^2 - 1000^2))
    //     = -6.9e5 erg (friction dissipates);
    //   paper: omega -> 1250 /s, dE = m/2 (100^2 + 0.4 (1250^2 - 1000^2)) = +9.8e5 erg: friction
    //     spins the grain up and the contact gains 57 % of the initial energy.
    // Grain-grain pair with the paper's signs: two equal co-rotating spheres in a head-on
    // collision get opposite torques (+F_t R on i, -F_t R on j), so omega_i + omega_j is
    // conserved exactly (rounding) while i spins up and j down, instead of both spinning down
    // equally (test_motion.cpp).
    const double m = test::sphere_mass(2, 1), v0 = 100, w0 = 1000, mu = 0.5;
    for (const bool gear : {true, false}) {
        for (const TangentialLaw f :
             {TangentialLaw::haff_werner, TangentialLaw::haff_werner_paper}) {
            const bool paper = f == TangentialLaw::haff_werner_paper;
            INFO((gear ? "gear6 " : "verlet ") << (paper ? "paper" : "consistent"));
            World w;
            w.gear6 = gear;
            w.gamma_n = 0;
            w.tangential = f;
            w.flat.enabled = true;
            w.flat.x_left = 0;
            w.flat.x_right = 1e3;
            w.flat.y_start_left = w.flat.y_start_right = -1e4;
            auto e = test::make_engine({{1.0 + 3 * v0 * w.dt, 0, -v0, 0, w0, 1}}, w);
            const double e0 = test::total_energy(e);
            e.advance(1000); // 10 ms: contact ~2.2 ms, then 0.8 cm away
            const auto& p = e.sys.p;
            const double dvx = p.vx[0] + v0, dvy = p.vy[0], dw = p.omega[0] - w0;
            CHECK(dvx == Approx(2 * v0).epsilon(1e-3));
            CHECK(std::abs(dvy - mu * dvx) < 1e-12 * dvx);
            CHECK(std::abs(dw - (paper ? 2.5 : -2.5) * dvy) < 1e-12 * std::abs(dw));
            const double w_end = w0 + (paper ? 2.5 : -2.5) * mu * 2 * v0;
            const double de_hand =
                0.5 * m * (std::pow(mu * 2 * v0, 2) + 0.4 * (w_end * w_end - w0 * w0));
            const double de = test::total_energy(e) - e0;
            INFO("dE engine " << de << " erg, by hand " << de_hand << " erg");
            CHECK(std::abs(de - de_hand) < 1e-2 * std::abs(de_hand));
            CHECK((paper ? de > 0 : de < 0));
        }
        // Co-rotating pair, paper signs.
        World w;
        w.gear6 = gear;
        w.tangential = TangentialLaw::haff_werner_paper;
        auto e = test::make_engine({{0, 0, 100, 0, 50, 1}, {2.01, 0, -100, 0, 50, 1}}, w);
        // The tangential and normal impulses on i, J_t = int F.t dt and J_n = int F.n dt (n from
        // j to i, t = z x n), from the loads of each force evaluation at the positions they were
        // evaluated at. Velocity Verlet evaluates them at the step's final positions and
        // integrates the spin by the trapezoid rule, so with the printed torque tau_i = +F_t R_i,
        // omega_i - omega_0 = (R/I) J_t (trapezoid sums) exactly, and omega_j - omega_0 =
        // -(R/I) J_t (rounding over ~200 contact steps: 1e-9 relative). (Gear-6 evaluates at
        // predicted positions, which the step does not keep: only the sums are checked there.)
        const auto& p = e.sys.p;
        const double inertia = 0.4 * test::sphere_mass(2, 1);
        double jt = 0, jn = 0, ft_prev = 0, fn_prev = 0;
        for (int k = 0; k < 1000; ++k) {
            e.advance(1);
            const double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1], d = std::hypot(dx, dy);
            const double nx = dx / d, ny = dy / d;
            const double ft = -p.fx[0] * ny + p.fy[0] * nx, fn = p.fx[0] * nx + p.fy[0] * ny;
            jt += 0.5 * (ft_prev + ft) * w.dt;
            jn += 0.5 * (fn_prev + fn) * w.dt;
            ft_prev = ft;
            fn_prev = fn;
        }
        INFO((gear ? "gear6" : "verlet") << " co-rotating pair, paper signs: omega " << p.omega[0]
                                         << ", " << p.omega[1] << "; J_t " << jt << ", J_n " << jn);
        const double dw0 = p.omega[0] - 50, dw1 = p.omega[1] - 50;
        if (!gear) {
            CHECK(std::abs(dw0 - jt / inertia) < 1e-9 * std::abs(dw0));
            CHECK(std::abs(dw1 + jt / inertia) < 1e-9 * std::abs(dw1));
            // Coulomb: |F_t| <= mu F_N at every evaluation, so |J_t| <= mu J_n.
            CHECK(std::abs(jt) <= 0.5 * jn * (1 + 1e-12));
        }
        CHECK(std::abs(p.omega[0] + p.omega[1] - 100) < 1e-12 * 100);
        CHECK(dw0 > 0); // i spins up, j down
        // A large effect: with the viscous law alone (gamma_s = 1e3 /s) the slip -100 cm/s would
        // relax as exp(-gamma_s t) over the ~1.7 ms contact, J_t/m_eff = 100 (1 - e^{-1.7}) =
        // 82 cm/s and d omega = J_t R / I = 2.5 * 41 = 100 /s; the cap and the tilt of the normal
        // (the grains' y velocities part them sideways) lower it: measured 94 /s.
        CHECK(dw0 > 10);
    }
}

TEST_CASE("tangential: a grain sliding on a wall decelerates with the wall's mu",
          "[physics][tangential][walls]") {
    // A grain (R = 1) on a wall particle of radius 1e6 (flat over the 1 cm it slides: tilt 1e-6,
    // a tangential gravity component of 5e-6 of the friction) at its Hertz equilibrium overlap,
    // sliding at v0 = 50 cm/s without spin; grain-grain mu = 0.5, wall mu = 0.2 (and wall
    // gamma_s = 2e3). Capped while the slip g_t exceeds mu g / gamma_s,wall = 0.1 cm/s: the
    // slip falls at 3.5 mu g, so until t_r = v0/(3.5 mu g) = 73 ms the grain decelerates at
    // mu_wall g = 196 cm/s^2 and spins up at mu_wall g / (kappa R). At 30 ms: v = v0 - mu g t
    // and omega R = -mu g t / kappa, exact for a constant force up to the geometry (5e-6) and
    // the normal force's deviation from m g (< 1e-6 with gamma_n = 1e5 damping its ringing):
    // 1e-5 relative. For both tangential laws (the Cundall-Strack spring is cut at the cap too).
    const double r = 1.0, rw = 1e6, m = test::sphere_mass(2, r);
    const double xi_eq = std::pow(m * kg / (kHertz * std::sqrt(r * rw / (r + rw))), 2.0 / 3.0);
    for (const bool gear : {true, false}) {
        for (const TangentialLaw f : {TangentialLaw::haff_werner, TangentialLaw::cundall_strack}) {
            INFO((gear ? "gear6 " : "verlet ") << (f == TangentialLaw::haff_werner ? "HW" : "CS"));
            World w;
            w.gravity = kg;
            w.gear6 = gear;
            w.gamma_n = 1e5;
            w.tangential = f;
            w.gamma_t = 1e3;
            w.mu_wall = 0.2;
            w.gamma_s_wall = 2e3;
            auto e =
                test::make_engine({{0, rw + r - xi_eq, 50, 0, 0, r}, {0, 0, 0, 0, 0, rw, true}}, w);
            e.advance(3000);
            const double t = 3000 * w.dt;
            CHECK(e.sys.p.vx[0] == Approx(50 - 0.2 * kg * t).epsilon(1e-5));
            CHECK(e.sys.p.omega[0] * r == Approx(-0.2 * kg * t / 0.4).epsilon(1e-5));
        }
    }
}

TEST_CASE("tangential: the printed torques with the dissipative slip (docs/model.md §1.4c)",
          "[physics][tangential][haff_werner_paper_slip]") {
    const double v0 = 100, w0 = 1000;
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        // 1. At a wall contact (omega_wall = 0) the law is the default with omega -> -omega:
        // slip v_t + omega R against the default's v_t - (-omega) R, the same bits; torque
        // +F_t R against -F_t R, and both integrators are linear in the torque, so the spin
        // is the default's negated bit for bit (negation is exact under rounding to nearest),
        // and the translation is identical.
        auto wall_run = [&](TangentialLaw f, double spin) {
            World w;
            w.gear6 = gear;
            w.gamma_n = 0;
            w.tangential = f;
            w.flat.enabled = true;
            w.flat.x_left = 0;
            w.flat.x_right = 1e3;
            w.flat.y_start_left = w.flat.y_start_right = -1e4;
            auto e = test::make_engine({{1.0 + 3 * v0 * w.dt, 0, -v0, 0, spin, 1}}, w);
            const double e0 = test::total_energy(e);
            e.advance(1000); // 10 ms: the contact lasts ~2.2 ms
            return std::make_tuple(e.sys.p.vx[0], e.sys.p.vy[0], e.sys.p.omega[0],
                                   test::total_energy(e) - e0);
        };
        const auto [vx1, vy1, om1, de1] = wall_run(TangentialLaw::haff_werner_paper_slip, w0);
        const auto [vx0, vy0, om0, de0] = wall_run(TangentialLaw::haff_werner, -w0);
        CHECK(vx1 == vx0);
        CHECK(vy1 == vy0);
        CHECK(om1 == -om0);
        CHECK(vy1 != 0.0); // friction acted
        CHECK(de1 < 0);    // and dissipated (the first reading gains energy here)

        // 2. A grain pair, head-on, elastic normal force. Co-rotating equal grains
        // (omega_i R = omega_j R): the slip (1.4c) is 0 from the spins and the velocities give
        // none, so no friction at all: the transverse velocities stay exactly 0 and the spins
        // at 50 /s up to rounding (Gear-6 keeps omega dt, not omega: 1e-15 relative; a friction
        // force from the spins would change them by O(1), as in the gears below).
        World w;
        w.gear6 = gear;
        w.gamma_n = 0;
        w.ledger = true;
        w.tangential = TangentialLaw::haff_werner_paper_slip;
        {
            auto e = test::make_engine({{0, 0, v0, 0, 50, 1}, {2.01, 0, -v0, 0, 50, 1}}, w);
            e.advance(1000);
            const auto& p = e.sys.p;
            CHECK(std::abs(p.omega[0] - 50) < 1e-13 * 50);
            CHECK(std::abs(p.omega[1] - 50) < 1e-13 * 50);
            CHECK(p.vy[0] == 0);
            CHECK(p.vy[1] == 0);
            CHECK(p.vx[0] < 0); // they did collide
        }
        // Counter-rotating ("gears", omega_i R = -omega_j R): slip 2 omega R = 100 cm/s, the
        // most. Friction must then dissipate: d g_t/dt = F_t (2/m + 2 R^2/I) opposes g_t, so
        // the kinetic energy falls; forces are pairwise opposite, so the linear momentum
        // (0, 0) is kept to rounding (|p| ~ 1e-12 of m v0); and the energy ledger, whose
        // tangential term is F_t g_t with this slip, closes: its trapezoidal sums are second
        // order in dt, (dt / t_c)^2 = (1e-5 / 2.2e-3)^2 = 2e-5 of the dissipated energy per
        // smooth stretch; 1e-3 leaves a factor 50 for the kinks where the Coulomb cap switches
        // on and off. A power term of the wrong slip (the first reading's) would leave a
        // residual of the order of the dissipation itself.
        {
            auto e = test::make_engine({{0, 0, v0, 0, 50, 1}, {2.01, 0, -v0, 0, -50, 1}}, w);
            e.reset_ledger();
            const double e0 = e.mechanical_energy();
            e.advance(1000);
            const auto& p = e.sys.p;
            const double m = test::sphere_mass(2, 1);
            const double lost = e0 - e.mechanical_energy();
            INFO("dissipated " << lost << " erg, ledger residual " << e.ledger_residual());
            CHECK(lost > 0.01 * e0);
            CHECK(std::abs(m * (p.vx[0] + p.vx[1])) < 1e-12 * m * v0);
            CHECK(std::abs(m * (p.vy[0] + p.vy[1])) < 1e-12 * m * v0);
            CHECK(e.sys.ledger.diss_tangential == Approx(lost).epsilon(1e-3));
            CHECK(std::abs(e.ledger_residual()) < 1e-3 * lost);
            // The spins slow down (both towards omega_i R = omega_j R).
            CHECK(std::abs(p.omega[0]) < 50);
            CHECK(std::abs(p.omega[1]) < 50);
        }
    }
}
