// The stability guard's outputs on unstable runs of the stability study's scene
// (docs/validation.md, "Numerical stability"): no non-finite value or runaway ledger row in a
// stopped run's file, a diagnosis that blames a damping instability rather than the impact, and a
// grain pressed through the side-wall lining named as such.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "analysis/stability/stability.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/run/engine.hpp"
#include "engine/run/setup.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

using namespace gs::engine;
namespace fs = std::filesystem;

TEST_CASE("guard: no guard stop writes a non-finite value or a runaway ledger row",
          "[physics][guard]") {
    // Issue 5: an unstable run is stopped before a NaN or a runaway energy reaches its file.
    // (1) Verlet at 4x its damping limit (lambda dt = 4): the energy guard trips after cycle 1
    // and the row that tripped it is not recorded, so every stored row is within the bound.
    // (2) Gear-6 at gamma_n = 1e6, dt = 1e-5 s (lambda dt = 5.6, 34x its limit): grains shot off
    // at ~1e5 cm/s; the overlap guard's diagnosis must blame the damping instability, never call
    // the overlap physical and advise a larger guard.max_overlap_fraction.
    const fs::path dir = fs::path(GS_BINARY_DIR) / "physics-scratch" / "unstable-outputs";
    fs::remove_all(dir);
    fs::create_directories(dir);
    Scene s = gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/stability.yaml");
    s.integrator.dt_auto = false;
    struct Case {
        IntegratorKind kind;
        double dt, gamma_n;
        const char* expect;
    };
    for (const Case c :
         {Case{IntegratorKind::verlet, 2.75e-4, 1e3, "energy guard stopped the run"},
          Case{IntegratorKind::gear6, 1e-5, 1e6, "outside the gear6 damping-stability interval"}}) {
        s.integrator.kind = c.kind;
        s.integrator.dt = c.dt;
        s.material.gamma_n = c.gamma_n;
        RunOptions o;
        o.out_file = (dir / "run.h5").string();
        std::string what;
        try {
            run_scene(s, o);
        } catch (const gs::RunError& e) {
            what = e.what();
        }
        INFO(what);
        CHECK_THAT(what, Catch::Matchers::Contains(c.expect));
        CHECK_THAT(what, !Catch::Matchers::Contains("raise guard.max_overlap_fraction"));
        const gs::engine::io::RunFileReader r((dir / "run.failed.h5").string());
        const gs::analysis::FiniteCheck f = gs::analysis::check_finite(r);
        INFO(f.first_bad);
        CHECK(f.datasets > 20);
        CHECK(f.bad_values == 0);
        const gs::analysis::LedgerCheck l = gs::analysis::check_ledger(r);
        CHECK(l.present);
        CHECK(l.max_relative <= s.guard.max_ledger_residual);
        CHECK(r.attr_string("/provenance", "stop_phase") == "shake");
        CHECK(r.attr_double("/provenance", "stop_time") > 0);
    }
    fs::remove_all(dir);
}

TEST_CASE("guard: a grain pressed through the side-wall lining is diagnosed as such",
          "[physics][guard]") {
    // An 80 g shake (A = 20 cm at 10 Hz) of the stability scene at dt: auto, overlap limit 2 R:
    // the bed presses a grain between two wall particles at a few hundred cm/s (a smaller step
    // does not change that: docs/validation.md, "Numerical stability"). The guard must stop the run
    // and say where the grain went and what holds it, besides the step.
    Scene s = gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/stability.yaml");
    s.integrator.kind = IntegratorKind::gear6;
    s.drive.amplitude = 20;
    s.guard.max_overlap_fraction = 2.0;
    const fs::path dir = fs::path(GS_BINARY_DIR) / "physics-scratch" / "through-the-wall";
    fs::remove_all(dir);
    fs::create_directories(dir);
    RunOptions o;
    o.out_file = (dir / "run.h5").string();
    std::string what;
    try {
        run_scene(s, o);
    } catch (const gs::RunError& e) {
        what = e.what();
    }
    INFO(what);
    CHECK_THAT(what, Catch::Matchers::Contains("left the box: at x = -"));
    CHECK_THAT(what, Catch::Matchers::Contains("went through the particle-lined side wall (below "
                                               "its top at y = 40)"));
    CHECK_THAT(what, Catch::Matchers::Contains("container.wall_gap < 0"));
    fs::remove_all(dir);
}

TEST_CASE("guard: a fast grain far above the walls is diagnosed as a physical impact",
          "[physics][guard]") {
    // A grain of the hot gas above the bed (docs/validation.md, "A hot gas above the bed"): on
    // the settled small scene, grain 0 is put 80 cm above the 40 cm walls, beside the left flat
    // wall, flying into it at 4000 cm/s, with an overlap limit of 0.5 R. Its impact (xi ~ 1.5 R
    // on a flat wall at that speed, docs/validation.md "The default overlap limit") trips the
    // guard; the message must say the grain is far above the walls and advise the limit (or keeping
    // grains in the box), never a smaller dt.
    Scene s = gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.guard.max_overlap_fraction = 0.5;
    Engine e = build_engine(s);
    settle_and_start_drive(e, s);
    Particles& p = e.sys.p;
    const double xb = e.sys.drive.x(e.sys.time());
    p.x[0] = xb + 1.0 + p.radius[0] + 0.5; // the flat wall stands at the mean wall radius (~1 cm)
    p.y[0] = s.container.wall_height + 80.0;
    p.vx[0] = -4000.0;
    p.vy[0] = 0.0;
    e.init();
    std::string what;
    try {
        e.advance(2000); // 40 ms: the grain reaches the wall within 0.2 ms
    } catch (const gs::RunError& err) {
        what = err.what();
    }
    INFO(what);
    CHECK_THAT(what, Catch::Matchers::Contains("between grain 0"));
    CHECK_THAT(what, Catch::Matchers::Contains("above the top of the side walls (y = 40)"));
    CHECK_THAT(what, Catch::Matchers::Contains("raise guard.max_overlap_fraction"));
    CHECK_THAT(what, Catch::Matchers::Contains("container.wall_height"));
    CHECK_THAT(what, !Catch::Matchers::Contains("suggested dt"));
}
