// Head-on collisions in the engine (`study collide`) against the exact two-body ODE
// (docs/model.md §2.5(c), §3): restitution, contact time and maximum overlap, for both integrators
// at the production time step, free pairs and grains against a kinematic wall particle.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/run/probes.hpp"
#include "theory/restitution.hpp"

using namespace gs;
using engine::IntegratorKind;

namespace {

constexpr double kYeff = 1.0e8, kRho = 2.0, kV0 = 2.0 * M_PI * 10.0 * 4.0; // drive peak speed
// Production time steps: Gear-6 as in studies/scenes/paper.yaml (docs/model.md §3's 1e-5),
// Verlet at 2e-5. Gear-6 at 2e-5 misses the 1e-3 bound for the hardest contact (R = 0.6 pair,
// gamma_n = 1e4: error 1.008e-3), because the sqrt(xi) damping makes the contact onset
// non-smooth and limits every scheme to order ~1.5 there (see the convergence test).
double production_dt(IntegratorKind k) {
    return k == IntegratorKind::gear6 ? 1.0e-5 : 2.0e-5;
}

engine::CollideResult run(double r1, double r2, double gn, bool wall, IntegratorKind k, double dt,
                          double v = kV0, bool clamp = true) {
    engine::CollideSpec c;
    c.r1 = r1;
    c.r2 = r2;
    c.gamma_n = gn;
    c.v = v;
    c.y_eff = kYeff;
    c.density = kRho;
    c.wall = wall;
    c.integrator = k;
    c.dt = dt;
    c.clamp = clamp;
    return engine::collide(c);
}

/// Per-contact error budget of eps at step dt (the contact's own, where smaller than the docs'
/// acceptance 1e-3). A polynomial step cannot resolve a force that switches on inside it: at
/// first touch (xi = v tau) the dashpot gamma_n sqrt(R_eff) sqrt(xi) xi_dot = gamma_n
/// sqrt(R_eff) v^{3/2} tau^{1/2} and the spring k_r xi^{3/2} = k_r v^{3/2} tau^{3/2} are
/// misplaced by at most their impulse over the one step that straddles the touch,
/// (2/3) gamma_n sqrt(R_eff) v^{3/2} dt^{3/2} and (2/5) k_r v^{3/2} dt^{5/2}; the same at
/// separation (at speed eps v <= v). Relative to m_eff v, both ends together:
///   B = (4/3) gamma_n sqrt(R_eff v) dt^{3/2} / m_eff + (4/5) k_r sqrt(v) dt^{5/2} / m_eff,
/// k_r = (2/3) y_eff sqrt(R_eff) (the interior of the contact is resolved by ~100 steps and its
/// O(dt^2) error is far below these terms). For the stiffest, most damped contacts B exceeds
/// 1e-3 (R = 0.6 pair at gamma_n = 1e4: 4e-3 for Gear-6 at 1e-5 s, 1.1e-2 for Verlet at
/// 2e-5 s); there the bound is the docs' measured acceptance 1e-3 (docs/validation.md).
double eps_budget(const theory::Contact& c, double dt, double v = kV0) {
    const double k_r = 2.0 / 3.0 * c.y_eff * std::sqrt(c.reff);
    const double b = 4.0 / 3.0 * c.gamma_n * std::sqrt(c.reff * v) * std::pow(dt, 1.5) / c.meff +
                     0.8 * k_r * std::sqrt(v) * std::pow(dt, 2.5) / c.meff;
    return std::min(1e-3, b);
}

} // namespace

TEST_CASE("restitution: engine vs exact ODE at the production dt", "[physics][restitution]") {
    // |eps_engine - eps_exact| below the contact's own budget (eps_budget: the onset terms,
    // at most the docs' acceptance 1e-3) at the production dt.
    for (const IntegratorKind k : {IntegratorKind::gear6, IntegratorKind::verlet}) {
        for (const double gn : {50.0, 200.0, 1000.0, 2000.0, 10000.0}) {
            for (const double r : {0.6, 1.0, 1.4}) {
                for (const bool wall : {false, true}) {
                    const auto pair = theory::sphere_pair(kYeff, gn, kRho, r, r, wall);
                    const auto exact = theory::exact_collision(pair, kV0);
                    const double kDt = production_dt(k);
                    const auto e = run(r, r, gn, wall, k, kDt);
                    INFO("integrator " << (k == IntegratorKind::gear6 ? "gear6" : "verlet")
                                       << " gamma_n " << gn << " R " << r << " wall " << wall
                                       << ": engine " << e.eps << " exact " << exact.eps
                                       << ", budget " << eps_budget(pair, kDt));
                    CHECK(std::abs(e.eps - exact.eps) < eps_budget(pair, kDt));
                    // Contact time: an eps error delta moves the end of the contact by about
                    // delta * t_c (the separation speed is eps v0 over the last part of the
                    // overlap), and the linear interpolation of the end event adds < dt/50
                    // (curvature term dt^2 pi/(8 t_c) with t_c > 40 dt): so 1e-3 t_c + dt/50.
                    CHECK(std::abs(e.contact_time - exact.contact_time) <
                          1e-3 * exact.contact_time + kDt / 50);
                    // Overlap sampled at steps: below the true peak by at most a dt^2/8 with
                    // a = F_max/m_eff ~ v0^2/xi_max, i.e. xi_max (v0 dt/xi_max)^2/8, plus the
                    // trajectory error (1e-3 relative, as for eps).
                    const double sample = exact.xi_max * std::pow(kV0 * kDt / exact.xi_max, 2) / 8;
                    CHECK(std::abs(e.xi_max - exact.xi_max) < 1e-3 * exact.xi_max + sample);
                }
            }
        }
    }
}

TEST_CASE("restitution: unequal radii and the unclamped law", "[physics][restitution]") {
    for (const IntegratorKind k : {IntegratorKind::gear6, IntegratorKind::verlet}) {
        for (const bool clamp : {true, false}) {
            for (const double gn : {200.0, 2000.0, 10000.0}) {
                const auto pair = theory::sphere_pair(kYeff, gn, kRho, 0.6, 1.4, false, clamp);
                const auto exact = theory::exact_collision(pair, kV0);
                const auto e = run(0.6, 1.4, gn, false, k, production_dt(k), kV0, clamp);
                INFO("gamma_n " << gn << " clamp " << clamp << ": " << e.eps << " vs " << exact.eps
                                << ", budget " << eps_budget(pair, production_dt(k)));
                // The unclamped law's dashpot is the same at the onset (the clamp acts only
                // near separation, where it removes attraction): the same budget.
                CHECK(std::abs(e.eps - exact.eps) < eps_budget(pair, production_dt(k)));
            }
        }
    }
}

TEST_CASE("restitution: elastic Hertz contact time and overlap (docs/model.md §3)",
          "[physics][hertz]") {
    // B = 0: eps = 1 up to the integrator's energy error, t_c and xi_max from the closed forms.
    for (const IntegratorKind k : {IntegratorKind::gear6, IntegratorKind::verlet}) {
        for (const double r : {0.6, 1.0, 1.4}) {
            for (const bool wall : {false, true}) {
                const auto c = theory::sphere_pair(kYeff, 0.0, kRho, r, r, wall);
                const double tc = theory::hertz_contact_time(kYeff, c.reff, c.meff, kV0);
                const double xm = theory::hertz_max_overlap(kYeff, c.reff, c.meff, kV0);
                const double kDt = production_dt(k);
                const auto e = run(r, r, 0.0, wall, k, kDt);
                CHECK(std::abs(e.eps - 1.0) < eps_budget(c, kDt)); // the spring's term alone
                CHECK(std::abs(e.contact_time - tc) < 1e-3 * tc + kDt / 50);
                const double sample = xm * std::pow(kV0 * kDt / xm, 2) / 8;
                CHECK(std::abs(e.xi_max - xm) < 1e-3 * xm + sample);
            }
        }
    }
}

TEST_CASE("restitution: observed convergence order of the collision", "[physics][restitution]") {
    // Near the onset the damping force gamma_n sqrt(R xi) xi_dot grows like t^{1/2}: a
    // polynomial-based step over it has a local error O(dt^{3/2}) per contact (eps_budget), so no
    // scheme exceeds order 1.5 in eps (docs/model.md §4.3), while the interior of the contact
    // is second order for both schemes (test_integrators.cpp). On this hard contact (R = 0.6
    // pair, gamma_n = 2000, where the onset term dominates) the least-squares order over 9 steps
    // from 4e-5 to 2.5e-6 s (factors sqrt 2) must therefore be near 1.5 for Gear-6: a second-
    // order term contributes at most 0.5 times its share of the error, so |order - 1.5| < 0.2
    // allows it up to 40 % of the error at the coarsest step. Verlet stays below the onset
    // bound and above first order (a consistent scheme), 0.9 < order < 1.7: its half-step velocity
    // estimate in the dashpot (docs/model.md §4.2) gives it ~1.2 in this range (docs/model.md
    // §4.3). The error must also shrink from each factor 4 in dt to the next.
    const double gn = 2000.0, r = 0.6;
    const auto exact =
        theory::exact_collision(theory::sphere_pair(kYeff, gn, kRho, r, r, false), kV0);
    for (const IntegratorKind k : {IntegratorKind::gear6, IntegratorKind::verlet}) {
        const bool gear = k == IntegratorKind::gear6;
        double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
        std::vector<double> errors;
        for (int j = 0; j < 9; ++j) {
            const double dt = 4e-5 * std::pow(2.0, -0.5 * j);
            const double err = std::abs(run(r, r, gn, false, k, dt).eps - exact.eps);
            errors.push_back(err);
            n += 1;
            sx += std::log(dt);
            sy += std::log(err);
            sxx += std::log(dt) * std::log(dt);
            sxy += std::log(dt) * std::log(err);
        }
        const double order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        INFO((gear ? "gear6" : "verlet") << ": errors at 4e-5, 1e-5, 2.5e-6 s " << errors[0] << ", "
                                         << errors[4] << ", " << errors[8] << "; order " << order);
        CHECK(errors[4] < errors[0]);
        CHECK(errors[8] < errors[4]);
        if (gear)
            CHECK(std::abs(order - 1.5) < 0.2);
        else
            CHECK((order > 0.9 && order < 1.7));
    }
}

// The guard's diagnosis of a deep overlap (engine.cpp, diagnose): it estimates the impact speed
// from the contact's elastic energy and normal speed and says whether the contact was resolved
// in time (>= 50 steps of the Hertz contact time at that speed). A head-on R = 1 pair at
// 3000 cm/s has t_c = 0.99 ms (theory::hertz_contact_time), so a guard limit of 0.2 R trips
// early in the contact, at an impact speed within a few per cent of 3000 cm/s: at dt = 1e-6
// (990 steps) the overlap is physical and no smaller dt is suggested; at dt = 4e-5 (25 steps) it
// is under-resolved and the suggestion is t_c / 50.
TEST_CASE("guard: a deep overlap is diagnosed as physical when its contact is resolved",
          "[collision][guard]") {
    engine::CollideSpec c;
    c.r1 = c.r2 = 1.0;
    c.v = 3000;
    c.gamma_n = 1e3;
    c.y_eff = kYeff;
    c.density = kRho;
    c.integrator = IntegratorKind::verlet;
    c.overlap_fraction = 0.2;
    const double m = kRho * 4.0 / 3.0 * M_PI;
    const double tc = theory::hertz_contact_time(kYeff, 0.5, 0.5 * m, c.v);
    REQUIRE(tc == Approx(0.99e-3).epsilon(0.01));

    c.dt = 1e-6;
    try {
        engine::collide(c);
        FAIL("the guard did not stop the collision");
    } catch (const RunError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK_THAT(what, Catch::Matchers::Contains("the contact is resolved"));
        CHECK_THAT(what, !Catch::Matchers::Contains("suggested dt"));
        const auto at = what.find("impact speed ~");
        REQUIRE(at != std::string::npos);
        CHECK(std::stod(what.substr(at + 14)) == Approx(3000).epsilon(0.03));
    }

    c.dt = 4e-5;
    try {
        engine::collide(c);
        FAIL("the guard did not stop the collision");
    } catch (const RunError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK_THAT(what, Catch::Matchers::Contains("under-resolved"));
        CHECK_THAT(what, Catch::Matchers::Contains("suggested dt"));
    }
}
