// Stability analysis (analysis/stability): the stable-step estimate against hand values and the
// integrators, the non-finite scan of run files (the field's no-data NaNs allowed, nothing else),
// the ledger check, and the study's contract per case.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "analysis/stability/stability.hpp"
#include "capture.hpp"
#include "engine/integrate/gear6.hpp"
#include "engine/integrate/verlet.hpp"
#include "engine/io/h5file.hpp"
#include "engine/run/setup.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "tests/physics/gear_model.hpp"

namespace fs = std::filesystem;
using namespace gs::analysis;
using namespace gs::analysis::test;
using gs::engine::io::RunFileReader;
using gs::engine::io::RunFileWriter;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

gs::engine::Scene stability_scene() {
    return gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/stability.yaml");
}

/// Amplitude growth per period of an undamped oscillator at omega dt = c: the envelope max |x|
/// over periods 950..1000 against 50..100 (windows of many beats of Verlet's near-2 mode).
template <class Integ>
double growth_per_period(double c) {
    gs::engine::System s;
    s.p.resize(1, 1);
    s.p.x = {1.0};
    s.p.mass = {1.0};
    s.p.inv_mass = {1.0};
    s.p.inv_inertia = {0.0};
    s.dt = 1.0;
    auto forces = [&](double) { s.p.fx[0] = -c * c * s.p.x[0]; };
    Integ integ;
    integ.template init<false>(s, forces);
    const double period = 2 * M_PI / c;
    const long n = std::lround(1000 * period);
    double early = 0, late = 0;
    for (long k = 0; k < n; ++k) {
        integ.template step<false>(s, forces);
        const double a = std::isfinite(s.p.x[0]) ? std::abs(s.p.x[0]) : HUGE_VAL; // diverged
        if (k >= 50 * period && k < 100 * period) early = std::max(early, a);
        if (k >= 950 * period) late = std::max(late, a);
    }
    return std::pow(late / early, 1.0 / 900.0) - 1.0;
}

} // namespace

TEST_CASE("stability: the oscillation limits are the integrators' own", "[stability]") {
    // Verlet: |amplification| = 1 exactly for omega dt < 2 (the envelope is sampled, so allow
    // 1e-4 over 900 periods), divergent beyond.
    CHECK(std::abs(growth_per_period<gs::engine::Verlet>(0.99 * kVerletOscillationLimit)) < 1e-4);
    CHECK(!(growth_per_period<gs::engine::Verlet>(1.01 * kVerletOscillationLimit) < 0.1));
    // Gear-6: linear on this problem, so its growth per period is rho^(2 pi / c) - 1 with rho
    // the spectral radius of the documented one-step matrix (tests/physics/gear_model.hpp). The
    // constant is the step where that growth reaches 1 % per period, rounded down to 0.6:
    // c_1% found by bisection must lie in [0.6, 0.66) (not optimistic, not 10 % too small).
    auto predicted = [](double c) {
        return std::pow(gs::test::gear_spectral_radius(c, 0.0), 2 * M_PI / c) - 1.0;
    };
    double lo = 0.3, hi = 1.0;
    REQUIRE(predicted(lo) < 0.01);
    REQUIRE(predicted(hi) > 0.01);
    for (int k = 0; k < 60; ++k)
        (predicted(0.5 * (lo + hi)) < 0.01 ? lo : hi) = 0.5 * (lo + hi);
    INFO("growth 1 % per period at omega dt = " << lo << "; at 0.6: " << predicted(0.6)
                                                << ", at 0.66: " << predicted(0.66));
    CHECK(kGearOscillationLimit <= lo);
    CHECK(kGearOscillationLimit >= lo / 1.1);
    // The engine's growth is the predicted one. The measurement's error: each window's max
    // |x| samples the growing mode at steps (phase advance c per step), so it can sit below the
    // envelope by at most a factor cos(c/2) (1 - 0.045 at c = 0.6), and may fall up to one
    // period before the window's end (a factor 1/(1 + growth)); over the 900 periods between the
    // windows that is |d growth| < (0.045 + 0.02) / 900 = 7.2e-5: bound 1e-4.
    for (const double c : {kGearOscillationLimit, 1.1 * kGearOscillationLimit}) {
        const double g = growth_per_period<gs::engine::Gear6>(c);
        INFO("omega dt " << c << ": engine " << g << ", predicted " << predicted(c));
        CHECK(std::abs(g - predicted(c)) < 1e-4);
    }
}

TEST_CASE("stability: stable step of the study's scene against a hand calculation", "[stability]") {
    gs::engine::Scene s = stability_scene();
    // Stiffest contact: the R = 0.6 pair (m = rho 4/3 pi R^3, m_eff = m/2, R_eff = R/2) at the
    // elastic Hertz overlap xi = (5 m_eff v^2 / (4 rho_H))^{2/5}, rho_H = (2/3) y sqrt(R_eff),
    // v = 2 pi f A; k_lin = (3/2) rho_H sqrt(xi), omega = sqrt(k_lin / m_eff).
    const double m = 2.0 * 4.0 / 3.0 * M_PI * 0.6 * 0.6 * 0.6, meff = 0.5 * m, reff = 0.3;
    const double v = 2 * M_PI * 10 * 2.18, rho = 2.0 / 3.0 * 1e8 * std::sqrt(reff);
    const double xi = std::pow(5 * meff * v * v / (4 * rho), 0.4);
    const double omega = std::sqrt(1.5 * rho * std::sqrt(xi) / meff);
    for (const auto kind :
         {gs::engine::IntegratorKind::verlet, gs::engine::IntegratorKind::gear6}) {
        s.integrator.kind = kind;
        const bool gear = kind == gs::engine::IntegratorKind::gear6;
        const StepLimits L = step_limits(s);
        CHECK(L.contact == "grain pair");
        CHECK(L.omega == Approx(omega).epsilon(1e-12));
        CHECK(L.dt_oscillation ==
              Approx((gear ? kGearOscillationLimit : kVerletOscillationLimit) / omega)
                  .epsilon(1e-12));
        CHECK(L.lambda == gs::engine::damping_rate(s));
        CHECK(L.dt_damping ==
              (gear ? gs::engine::kGearDampingLimit : gs::engine::kVerletDampingLimit) / L.lambda);
        // The damping limit is the smaller on this scene (docs/validation.md, "Numerical
        // stability").
        CHECK(L.dt_stable == L.dt_damping);
        // dt: auto never exceeds it.
        s.integrator.dt_auto = true;
        CHECK(gs::engine::resolved_dt(s) <= L.dt_stable);
        s.integrator.dt_auto = false;
    }
}

TEST_CASE("stability: the non-finite scan allows only the field's no-data NaNs", "[stability]") {
    ScratchDir dir("gs_stab");
    const std::string path = (dir.path() / "run.h5").string();
    {
        RunFileWriter w(path);
        w.create_group("/fields/displacement");
        w.attr("/fields/displacement", "snapshots", std::int64_t{4});
        w.attr("/fields/displacement", "intervals", std::int64_t{3});
        const std::vector<double> samples = {0, 2, 5}, blocks = {0, 1, 3};
        w.write("/fields/displacement/samples", samples, {3});
        w.write("/fields/displacement/blocks", blocks, {3});
        w.write("/fields/displacement/ux", std::vector<double>{kNaN, 0.1, 0.2}, {3});     // allowed
        w.write("/fields/displacement/uy", std::vector<double>{kNaN, kNaN, 0.2}, {3});    // 1 bad
        w.write("/fields/displacement/ux_se", std::vector<double>{kNaN, kNaN, 0.1}, {3}); // allowed
        w.write("/fields/displacement/jx", std::vector<double>{0, kNaN, 0}, {3});         // 1 bad
        w.write("/particles/grains/final/position",
                std::vector<double>{1, 2, std::numeric_limits<double>::infinity(), 4}, {2, 2});
        w.create_group("/parameters");
        w.write_string("/parameters/scene", "name: x\n");
        w.commit();
    }
    const FiniteCheck c = check_finite(RunFileReader(path));
    CHECK(c.datasets == 7);
    CHECK(c.bad_values == 3);
    CHECK(c.first_bad == "/fields/displacement/jx [1] = nan");
}

TEST_CASE("stability: the ledger check recomputes the residual and its largest ratio",
          "[stability]") {
    ScratchDir dir("gs_stab");
    const std::string path = (dir.path() / "run.h5").string();
    {
        RunFileWriter w(path);
        w.create_group("/observables/energy");
        w.attr("/observables/energy", "e0", 100.0);
        const std::vector<double> zero = {0, 0, 0};
        w.write("/observables/energy/time", std::vector<double>{0, 0.1, 0.2}, {3});
        w.write("/observables/energy/kinetic_translation", std::vector<double>{100, 150, 130}, {3});
        for (const char* n : {"kinetic_rotation", "potential", "elastic", "dissipated_tangential"})
            w.write(std::string("/observables/energy/") + n, zero, {3});
        w.write("/observables/energy/wall_work", std::vector<double>{0, 60, 80}, {3});
        w.write("/observables/energy/dissipated_normal", std::vector<double>{0, 9, 44}, {3});
        // residual = E - (e0 + W - D): 0, -1, -6 (the last row 6/80 = 0.075 of the wall work).
        w.write("/observables/energy/residual", std::vector<double>{0, -1, -6}, {3});
        w.commit();
    }
    const LedgerCheck l = check_ledger(RunFileReader(path));
    CHECK(l.present);
    CHECK(l.rows == 3);
    CHECK(l.rows_with_work == 2);
    CHECK(l.finite);
    CHECK(l.max_relative == Approx(0.075));
    CHECK(l.at_time == 0.2);
    CHECK(l.max_consistency == 0);
}

TEST_CASE("stability: the contract flags non-finite output, runaway energy and dt: auto stops",
          "[stability]") {
    StabilityCase ok;
    ok.file = "run.h5";
    ok.outcome = "completed";
    ok.ledger.present = true;
    ok.ledger.max_relative = 1e-4;
    ok.ledger_bound = 0.05;
    ok.ledger_closed = true;
    ok.dt_auto = true;
    ok.dt = 1e-5;
    ok.limits.dt_stable = 1e-5;
    CHECK(contract_problems(ok).empty());

    StabilityCase stopped = ok; // a fixed-step run the guard stopped: fine
    stopped.dt_auto = false;
    stopped.outcome = "stopped by guard";
    stopped.ledger_closed = false;
    CHECK(contract_problems(stopped).empty());

    StabilityCase auto_stop = ok;
    auto_stop.outcome = "stopped by guard";
    REQUIRE(contract_problems(auto_stop).size() == 1);
    CHECK(contract_problems(auto_stop)[0] == "dt: auto run did not complete (stopped by guard)");

    StabilityCase too_big = ok;
    too_big.dt = 1.01e-5;
    REQUIRE(contract_problems(too_big).size() == 1);
    CHECK(contract_problems(too_big)[0].find("above the stable limit") != std::string::npos);

    StabilityCase nonfinite = stopped;
    nonfinite.finite.bad_values = 2;
    nonfinite.finite.first_bad = "/particles/grains/final/position [0] = nan";
    REQUIRE(contract_problems(nonfinite).size() == 1);
    CHECK(contract_problems(nonfinite)[0].find("non-finite value") != std::string::npos);

    StabilityCase runaway = stopped;
    runaway.ledger.max_relative = 8.5;
    REQUIRE(contract_problems(runaway).size() == 1);
    CHECK(contract_problems(runaway)[0].find("runaway energy") != std::string::npos);

    StabilityCase nan_ledger = stopped;
    nan_ledger.ledger.max_relative = kNaN;
    CHECK(!contract_problems(nan_ledger).empty());

    StabilityCase unchecked = ok;
    unchecked.dt_auto = false;
    unchecked.ledger = LedgerCheck{};
    unchecked.ledger_closed = false;
    REQUIRE(contract_problems(unchecked).size() == 1);
    CHECK(contract_problems(unchecked)[0].find("without an energy ledger") != std::string::npos);
}
