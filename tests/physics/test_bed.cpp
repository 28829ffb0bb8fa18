// The shaken bed as a whole (small scene): energy-ledger closure and its convergence in dt,
// and bit-for-bit reproducibility of a run file from the same seed.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/run/setup.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

using namespace gs::engine;
namespace fs = std::filesystem;

namespace {

Scene small_scene() {
    return load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
}

/// |residual| / wall work after `cycles` shaking cycles; `half`, if given, gets the same after
/// the first half cycle (the run continues from there: advance() in two calls is bit-identical).
double ledger_closure(IntegratorKind k, double dt, int cycles,
                      TangentialLaw law = TangentialLaw::haff_werner, Engine* out = nullptr,
                      double* half = nullptr) {
    Scene s = small_scene();
    s.integrator.kind = k;
    s.integrator.dt = dt;
    s.material.tangential = law;
    Engine e = build_engine(s);
    settle_and_start_drive(e, s);
    e.reset_ledger();
    const long n = std::lround(cycles / s.drive.frequency / dt);
    const long n_half = std::lround(0.5 / s.drive.frequency / dt);
    e.advance(n_half);
    REQUIRE(e.sys.ledger.wall_work > 0);
    if (half) *half = std::abs(e.ledger_residual()) / e.sys.ledger.wall_work;
    e.advance(n - n_half);
    REQUIRE(e.sys.ledger.wall_work > 0);
    const double r = std::abs(e.ledger_residual()) / e.sys.ledger.wall_work;
    if (out) *out = std::move(e);
    return r;
}

} // namespace

TEST_CASE("bed: the energy ledger closes and converges with dt", "[physics][ledger]") {
    // residual = E_now - (E0 + W_walls - D_n - D_t). The rates are exact at each force
    // evaluation and integrated by the trapezoid rule (O(dt^2)), and the trajectory error of
    // both schemes is second order in smooth stretches; a contact onset (forces ~ tau^{1/2})
    // contributes O(dt^{3/2}) (test_collisions.cpp). So the residual falls by 2^p per halving
    // of dt with 1.5 <= p <= 2 (4x for dt^2); a first-order error (2x) is what a broken ledger
    // term or integration would show. Require more than 2^1.5 = 2.83x: order above 1.5, the
    // lower end of the legitimate range (measured: Verlet 4.7x over 3 cycles, Gear-6 4.6x over
    // the first half cycle). Acceptance at the production time steps: below 1e-3 of the wall
    // work (Verlet, 2e-5) and 1e-5 (Gear-6, 1e-5).
    const double kHalving = std::pow(2.0, 1.5);
    const double v2 = ledger_closure(IntegratorKind::verlet, 2e-5, 3);
    const double v1 = ledger_closure(IntegratorKind::verlet, 1e-5, 3);
    INFO("verlet residual/W: dt 2e-5 " << v2 << ", 1e-5 " << v1);
    CHECK(v2 < 1e-3);
    CHECK(v1 < v2 / kHalving);
    double g1_half = 0, g05_half = 0;
    const double g1 = ledger_closure(IntegratorKind::gear6, 1e-5, 3, TangentialLaw::haff_werner,
                                     nullptr, &g1_half);
    const double g05 = ledger_closure(IntegratorKind::gear6, 5e-6, 3, TangentialLaw::haff_werner,
                                      nullptr, &g05_half);
    INFO("gear6 residual/W: dt 1e-5 " << g1 << " (half cycle " << g1_half << "), 5e-6 " << g05
                                      << " (half cycle " << g05_half << ")");
    // Gear-6 closes 3-4 orders better than Verlet. Over the first half cycle the two runs still
    // follow the same trajectory and the residual converges as above; over 3 cycles, at the 1e-8
    // level, it is set by the particular sequence of contact onsets of each chaotic trajectory
    // (the runs at dt and dt/2 have diverged, and the signed residuals partly cancel) and no
    // longer falls steadily with dt, so only the acceptance bound is asserted there.
    CHECK(g05_half < g1_half / kHalving);
    CHECK(g1 < 1e-5);
    CHECK(g05 < 1e-5);
}

TEST_CASE("bed: the ledger closes with Cundall-Strack springs",
          "[physics][ledger][cundall_strack]") {
    // The springs' stored energy (1/2) k_t zeta^2 is part of E_el, and D_t is the work done
    // against the tangential forces less the change of that stored energy, so the residual
    // measures the same trajectory error as with Haff-Werner: the same acceptance bounds. The
    // springs must hold energy (the bed is loaded) and the tangential dissipation is positive.
    Engine e;
    const double v2 =
        ledger_closure(IntegratorKind::verlet, 2e-5, 3, TangentialLaw::cundall_strack, &e);
    INFO("verlet residual/W: dt 2e-5 " << v2 << ", spring energy " << e.sys.rates.spring
                                       << " erg, D_t " << e.sys.ledger.diss_tangential);
    CHECK(v2 < 1e-3);
    CHECK(e.sys.rates.spring > 0);
    CHECK(e.sys.ledger.diss_tangential > 0);
    const double g1 =
        ledger_closure(IntegratorKind::gear6, 1e-5, 3, TangentialLaw::cundall_strack, &e);
    INFO("gear6 residual/W: dt 1e-5 " << g1);
    CHECK(g1 < 1e-5);
    CHECK(e.sys.rates.spring > 0);
    CHECK(e.sys.ledger.diss_tangential > 0);
    const double v1 =
        ledger_closure(IntegratorKind::verlet, 1e-5, 3, TangentialLaw::cundall_strack);
    INFO("verlet residual/W: dt 1e-5 " << v1);
    CHECK(v1 < v2 / std::pow(2.0, 1.5)); // order > 1.5, as for Haff-Werner
}

TEST_CASE("bed: Gear-6 beyond its damping limit breaks the ledger, dt: auto stays inside",
          "[physics][ledger][stability]") {
    // At dt = 2e-5 sticking Haff-Werner contacts (rate 3.5 gamma_s each) push lambda dt past
    // Gear-6's 0.163: the friction forces oscillate at the Coulomb cap and dissipate spurious
    // energy, visible as a ledger residual of order the wall work itself. dt: auto must pick a
    // step where the ledger closes as at the production dt.
    CHECK(ledger_closure(IntegratorKind::gear6, 2e-5, 3) > 1e-2);
    Scene s = small_scene();
    s.integrator.kind = IntegratorKind::gear6;
    s.integrator.dt_auto = true;
    const double dt = resolved_dt(s);
    INFO("auto dt " << dt);
    CHECK(dt <= kGearDampingLimit / damping_rate(s));
    CHECK(ledger_closure(IntegratorKind::gear6, dt, 3) < 1e-5);
}

TEST_CASE("bed: the same seed gives bit-identical run files", "[physics][regression]") {
    Scene s = small_scene();
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 2;
    s.output.block_cycles = 1;
    s.output.snapshot_every = 1;
    const fs::path dir = fs::path(GS_BINARY_DIR) / "physics-scratch" / "determinism";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string a = (dir / "a.h5").string(), b = (dir / "b.h5").string();
    RunOptions oa, ob;
    oa.out_file = a;
    ob.out_file = b;
    run_scene(s, oa);
    run_scene(s, ob);
    const io::RunFileReader ra(a), rb(b);
    int compared = 0;
    for (const std::string g : {"/fields/displacement", "/observables/energy",
                                "/particles/grains/final", "/particles/grains/position"}) {
        REQUIRE(ra.has(g));
        std::vector<std::string> names = ra.list(g);
        for (std::size_t k = 0; k < names.size(); ++k) {
            const std::string path = g + "/" + names[k];
            if (ra.is_group(path)) { // e.g. /fields/displacement/block_means: its datasets too
                for (const std::string& sub : ra.list(path))
                    names.push_back(names[k] + "/" + sub);
                continue;
            }
            const auto x = ra.read_doubles(path), y = rb.read_doubles(path);
            REQUIRE(x.size() == y.size());
            INFO(path);
            CHECK(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
            ++compared;
        }
    }
    CHECK(compared >= 15);
    // A different seed changes the result.
    s.seed = 2;
    RunOptions oc;
    oc.out_file = (dir / "c.h5").string();
    run_scene(s, oc);
    const io::RunFileReader rc(oc.out_file);
    const auto x = ra.read_doubles("/particles/grains/final/position");
    const auto z = rc.read_doubles("/particles/grains/final/position");
    CHECK(std::memcmp(x.data(), z.data(), x.size() * sizeof(double)) != 0);
    fs::remove_all(dir);
}

// The energy guard (guard.max_ledger_residual, run_scene): Gear-6 at dt = 2e-5 on the small
// scene is past its damping-stability limit (lambda dt = 0.29 > 0.163) and its ledger residual
// exceeds half the wall work within a cycle (see the ledger test above: > 1e-2 after 3 cycles),
// so the run stops after its first cycle with a diagnosis naming the limit, keeping the data in
// run.failed.h5 and leaving no run.h5; Verlet at the same dt (residual ~2e-4) runs to the end.
TEST_CASE("bed: the energy guard stops an integration that does not conserve energy",
          "[physics][guard]") {
    Scene s = small_scene();
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 1;
    s.output.block_cycles = 1;
    s.integrator.kind = IntegratorKind::gear6;
    s.integrator.dt = 2e-5;
    const fs::path dir = fs::path(GS_BINARY_DIR) / "physics-scratch" / "energy-guard";
    fs::remove_all(dir);
    fs::create_directories(dir);
    RunOptions o;
    o.out_file = (dir / "run.h5").string();
    try {
        run_scene(s, o);
        FAIL("the energy guard did not stop Gear-6 at dt = 2e-5");
    } catch (const gs::RunError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK_THAT(what, Catch::Matchers::Contains("energy guard stopped the run after cycle 1"));
        CHECK_THAT(what, Catch::Matchers::Contains("lambda dt < 0.163"));
    }
    CHECK(fs::exists(dir / "run.failed.h5"));
    CHECK_FALSE(fs::exists(dir / "run.h5"));
    s.integrator.kind = IntegratorKind::verlet;
    const RunSummary sum = run_scene(s, o);
    CHECK(sum.ledger_relative_residual < 1e-3);
    CHECK(fs::exists(dir / "run.h5"));
    fs::remove_all(dir);
}

// schedule.snapshot_phase shifts every snapshot (and cycle end) by phi cycles: the run takes
// exactly round(phi T / dt) more steps, and the field, sampled at other drive phases, differs,
// while phi = 0 reproduces the default bit for bit.
TEST_CASE("bed: the snapshot phase shifts the sampling of the field", "[physics][schedule]") {
    Scene s = small_scene();
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 2;
    s.output.block_cycles = 1;
    const fs::path dir = fs::path(GS_BINARY_DIR) / "physics-scratch" / "snapshot-phase";
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto run = [&](double phase, const char* name) {
        s.schedule.snapshot_phase = phase;
        RunOptions o;
        o.out_file = (dir / name).string();
        return std::pair{run_scene(s, o), o.out_file};
    };
    const auto [s0, f0] = run(0.0, "a.h5");
    const auto [q0, g0] = run(0.0, "b.h5");
    const auto [s1, f1] = run(0.25, "c.h5");
    const Timing tm = resolve_timing(s);
    CHECK(s1.steps - s0.steps == std::lround(0.25 * tm.period / tm.dt));
    const io::RunFileReader ra(f0), rb(g0), rc(f1);
    const std::string mean = "/fields/displacement/uy";
    REQUIRE(ra.has(mean));
    const auto x = ra.read_doubles(mean), y = rb.read_doubles(mean), z = rc.read_doubles(mean);
    REQUIRE(x.size() == z.size());
    CHECK(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
    CHECK(std::memcmp(x.data(), z.data(), x.size() * sizeof(double)) != 0);
    fs::remove_all(dir);
}
