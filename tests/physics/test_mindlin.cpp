// The Hertz-Mindlin tangential part (engine/contact/parts/mindlin.hpp, docs/contact-laws.md)
// against theory: the force update by hand (stuck increment, unloading rescale, Coulomb cut); a
// stuck contact oscillates with the period of k_t(xi) = kappa (3/2) k_r sqrt(xi) and the
// contact's translational and rotational inertia, so the period falls as xi^(-1/4) with the
// load; a sliding contact carries exactly mu F_N.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "bodies.hpp"
#include "engine/contact/parts/mindlin.hpp"

using namespace gs;
using engine::contact::Mindlin;
using engine::contact::TangentialLaw;
using test::Body;
using test::kg;
using test::kHertz;
using test::World;

namespace {

constexpr double kKappa = 14.0 / 17.0; // the part's default k_t / k_n (nu = 0.3)

} // namespace

TEST_CASE("mindlin: the force update by hand", "[physics][tangential][mindlin]") {
    // c_t = 3e6 dyn/cm^1.5, xi = 0.0004 (sqrt 0.02): k_t = 6e4 dyn/cm. Numbers exact in binary
    // or to a few ulps (tolerance 1e-12 relative).
    const Mindlin::Coeffs c{3e6, 50.0};
    const double mu = 0.5, fn = 1000.0, h = 1e-5;
    Mindlin::State s{0.0, 0.0};
    // A new contact: F_e = -k_t g_t h = -6e4 * 2 * 1e-5 = -1.2, F = F_e - gm g_t = -101.2.
    CHECK(Mindlin::force(0, mu, fn, 2.0, 0.0004, h, s, c) == Approx(-101.2).epsilon(1e-12));
    CHECK(s.ft == Approx(-1.2).epsilon(1e-12));
    CHECK(s.sxi == Approx(0.02).epsilon(1e-15));
    // Stored energy F_e^2 / (2 k_t) = 1.44 / 1.2e5.
    CHECK(Mindlin::energy(s, c) == Approx(1.44 / 1.2e5).epsilon(1e-12));
    // Unloading to xi = 0.0001 (sqrt 0.01, a halved contact radius): F_e scales by 1/2 before the
    // increment (k_t = 3e4): -0.6 - 3e4 * 0 = -0.6 at g_t = 0.
    CHECK(Mindlin::force(0, mu, fn, 0.0, 0.0001, h, s, c) == Approx(-0.6).epsilon(1e-12));
    CHECK(s.ft == Approx(-0.6).epsilon(1e-12));
    // Loading back does not scale it up (Mindlin-Deresiewicz: a new annulus carries no force).
    CHECK(Mindlin::force(0, mu, fn, 0.0, 0.0004, h, s, c) == Approx(-0.6).epsilon(1e-12));
    // Beyond mu F_N = 500 dyn the force is cut, keeping the trial's sign, and F_e = F + gm g_t.
    s = {0.0, 0.02};
    CHECK(Mindlin::force(0, mu, fn, 20.0, 0.0004, h, s, c) == -500.0);
    CHECK(s.ft == Approx(-500.0 + 50.0 * 20.0).epsilon(1e-12));
    // A probe (h = 0) does not move the elastic force.
    s = {-3.0, 0.02};
    CHECK(Mindlin::force(0, mu, fn, 1.0, 0.0004, 0.0, s, c) == Approx(-53.0).epsilon(1e-12));
    CHECK(s.ft == -3.0);
}

TEST_CASE("mindlin: a stuck contact oscillates with the period of k_t(xi), falling as xi^(-1/4)",
          "[physics][tangential][mindlin]") {
    // A grain (R = 1) resting on a wall particle of radius 1e4 (locally flat) at its Hertz
    // equilibrium overlap xi_eq = (m g / k_r)^(2/3), pushed sideways at v0 = 0.2 cm/s, no
    // tangential damping. m x'' = F_t and I phi'' = F_t R with dF_t/dt = -k_t g_t give
    // Omega^2 = k_t (1/m + R^2/I) = k_t (1 + 1/0.4) / m, with k_t = kappa (3/2) k_r sqrt(xi_eq)
    // (the overlap stays at xi_eq: gamma_n damps the normal ringing, and a flat contact's
    // tangential motion does not load it). Under 8 g the overlap is 4x, k_t 2x and the period
    // 1/sqrt(2) of that under g (a Cundall-Strack spring's would not change).
    // Numerics as for the Cundall-Strack spring (tests/physics/test_tangential.cpp): the
    // increment -k_t g_t dt uses the slip at the force evaluation, first order in time, which
    // damps slightly and shifts the frequency at second order, (Omega dt)^2/12 <= 3e-5
    // (Omega dt = 0.013 under g, 0.019 under 8 g); the crossings are located by linear
    // interpolation ((Omega dt)^2/8 of a step). Bound: 1e-4 relative, 3x the largest expected
    // error and 1/3000 of the factor sqrt(2) between the two loads.
    const double r = 1.0, rw = 1e4, m = test::sphere_mass(2, r);
    const double reff = r * rw / (r + rw), k_r = kHertz * std::sqrt(reff);
    std::vector<double> periods;
    for (const double load : {1.0, 8.0}) {
        const double xi_eq = std::pow(load * m * kg / k_r, 2.0 / 3.0);
        const double k_t = kKappa * 1.5 * k_r * std::sqrt(xi_eq);
        const double omega = std::sqrt(k_t * (1.0 / m + r * r / (0.4 * m * r * r)));
        const double period = 2 * std::numbers::pi / omega;
        for (const bool gear : {true, false}) {
            INFO((gear ? "gear6" : "verlet") << ", load " << load << " g");
            World w;
            w.gravity = load * kg;
            w.gear6 = gear;
            w.gamma_n = 1e5; // damps any normal ringing
            w.tangential = TangentialLaw::mindlin;
            auto e = test::make_engine(
                {{0, rw + r - xi_eq, 0.2, 0, 0, r}, {0, 0, 0, 0, 0, rw, true}}, w);
            const auto& h = e.sys.nl.history().gw;
            REQUIRE(h.size() == 1);
            CHECK(h.coeffs_as<Mindlin::Coeffs>(0).c_t == Approx(kKappa * 1.5 * k_r).epsilon(1e-14));
            std::vector<double> crossings;
            double f_prev = 0, t_prev = e.sys.time(), fmax = 0;
            const long steps = std::lround(10.25 * period / w.dt);
            for (long k = 0; k < steps; ++k) {
                e.advance(1);
                const double f = h.state_as<Mindlin::State>(0).ft, t = e.sys.time();
                fmax = std::max(fmax, std::abs(f));
                if (k > 0 && (f > 0) != (f_prev > 0))
                    crossings.push_back(t_prev + (t - t_prev) * f_prev / (f_prev - f));
                f_prev = f;
                t_prev = t;
            }
            REQUIRE(crossings.size() >= 20);
            const double measured = 2 * (crossings.back() - crossings.front()) /
                                    static_cast<double>(crossings.size() - 1);
            INFO("period: measured " << measured << " s, theory " << period << " s");
            CHECK(std::abs(measured / period - 1) < 1e-4);
            CHECK(fmax < 0.5 * load * m * kg); // stuck (mu = 0.5): never at the Coulomb cap
            // The overlap stayed at xi_eq (the stiffness the period assumes): 1e-6 relative.
            CHECK(h.state_as<Mindlin::State>(0).sxi == Approx(std::sqrt(xi_eq)).epsilon(1e-6));
            if (gear) periods.push_back(measured);
        }
    }
    REQUIRE(periods.size() == 2);
    CHECK(periods[1] / periods[0] == Approx(1 / std::sqrt(2.0)).epsilon(2e-4));
}

TEST_CASE("mindlin: a sliding contact carries exactly mu F_N", "[physics][tangential][mindlin]") {
    // A grain of radius 1 squeezed between two vertical flat walls (overlap xi0 = 1/1024 with
    // each) under gravity: 2 mu F_N = 2035 dyn < m g = 8219 dyn, so once the springs have loaded
    // (k_t = kappa (3/2) k_r sqrt(xi0) = 2.6e6 dyn/cm: within a fraction of a millisecond) both
    // contacts slide and carry mu F_N each, cut exactly; the grain falls with
    // a = -g + 2 mu F_N / m, integrated exactly by both schemes once the onset has passed
    // (1e-9 relative over 20 ms, as for Cundall-Strack). Force ratio at every step: rounding,
    // 1e-12.
    const double xi0 = 1.0 / 1024.0, m = test::sphere_mass(2, 1);
    const double fn = kHertz * xi0 * std::sqrt(xi0), mu = 0.5;
    REQUIRE(2 * mu * fn < m * kg);
    for (const bool gear : {true, false}) {
        INFO((gear ? "gear6" : "verlet"));
        World w;
        w.gravity = kg;
        w.gear6 = gear;
        w.tangential = TangentialLaw::mindlin;
        w.flat.enabled = true;
        w.flat.x_left = 0.0;
        w.flat.x_right = 2.0 * (1.0 - xi0);
        w.flat.y_start_left = w.flat.y_start_right = -1e4;
        auto e = test::make_engine({{1 - xi0, 0, 0, 0, 0, 1}}, w);
        e.advance(2000);
        const double v1 = e.sys.p.vy[0], t1 = e.sys.time();
        double worst = 0;
        for (int k = 0; k < 2000; ++k) {
            e.advance(1);
            worst = std::max(worst, std::abs(e.sys.p.fy[0] / (2 * fn) - mu));
        }
        CHECK(worst < 1e-12);
        const double a = -kg + 2 * mu * fn / m;
        CHECK(e.sys.p.vy[0] - v1 == Approx(a * (e.sys.time() - t1)).epsilon(1e-9));
        CHECK(e.sys.p.omega[0] == 0.0);
    }
}
