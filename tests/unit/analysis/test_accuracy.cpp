// Accuracy studies (analysis/accuracy): the collision probe run (scene probe.kind = collision)
// against the exact ODE, the collision-study analysis (worst cases, observed orders, files) and
// the bed-level analysis on a tiny real study of two (integrator, dt) points with two seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/accuracy/bed.hpp"
#include "analysis/cli/commands.hpp"
#include "capture.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/run/probes.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "theory/restitution.hpp"

namespace fs = std::filesystem;
using namespace gs::analysis;
using namespace gs::analysis::test;
using gs::engine::IntegratorKind;
using gs::engine::Scene;

namespace {

Scene probe_scene(IntegratorKind k, double dt, double gamma_n, double r1, double r2, bool wall) {
    Scene s = gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/paper.yaml");
    s.probe.kind = gs::engine::ProbeKind::collision;
    s.probe.r1 = r1;
    s.probe.r2 = r2;
    s.probe.wall = wall;
    s.probe.repeat = 3;
    s.material.gamma_n = gamma_n;
    s.integrator.kind = k;
    s.integrator.dt = dt;
    return s;
}

void run_into(const fs::path& runs, const std::string& id, const Scene& s,
              const std::string& sweep) {
    fs::create_directories(runs / id);
    gs::engine::RunOptions o;
    o.out_file = (runs / id / "run.h5").string();
    o.provenance = {{"sweep", sweep}, {"run_id", id}, {"replica", "0"}};
    gs::engine::run_scene(s, o);
}

/// "c3" etc. (appending, not "c" + std::string: GCC 12 warns falsely about that with -O2).
std::string run_id(const char* prefix, int k) {
    std::string id = prefix;
    id += std::to_string(k);
    return id;
}

} // namespace

TEST_CASE("accuracy: a collision probe run records the engine's collision and the exact one",
          "[accuracy]") {
    ScratchDir dir("gs_probe");
    const Scene s = probe_scene(IntegratorKind::verlet, 1e-5, 1e4, 0.6, 1.4, false);
    run_into(dir.path() / "runs", "p", s, "probe");
    gs::engine::io::RunFileReader r((dir.path() / "runs" / "p" / "run.h5").string());
    const std::string g = "/observables/collision";
    CHECK(r.attr_int("/provenance", "complete") == 1);

    gs::engine::CollideSpec c;
    c.r1 = 0.6;
    c.r2 = 1.4;
    c.gamma_n = 1e4;
    c.integrator = IntegratorKind::verlet;
    c.dt = 1e-5;
    c.v = s.probe.velocity; // 2 pi A f of the paper scene
    const gs::engine::CollideResult mine = gs::engine::collide(c);
    const gs::theory::CollisionResult exact = gs::theory::exact_collision(
        gs::theory::sphere_pair(1e8, 1e4, 2.0, 0.6, 1.4, false, true), c.v);
    // The same computation, so the same bits.
    CHECK(r.attr_double(g, "eps") == mine.eps);
    CHECK(r.attr_double(g, "eps_exact") == exact.eps);
    CHECK(r.attr_double(g, "eps_error") == mine.eps - exact.eps);
    CHECK(r.attr_double(g, "contact_time_error") == mine.contact_time / exact.contact_time - 1);
    CHECK(r.attr_double(g, "steps") == static_cast<double>(mine.steps));
    CHECK(r.attr_double(g, "seconds_per_collision") > 0);
    // Verlet at 1e-5 is within the study's 1e-3 bound (tests/physics/test_collisions.cpp).
    CHECK(std::abs(r.attr_double(g, "eps_error")) < 1e-3);
    // The probe's canonical scene carries the probe block; the paper scene's does not.
    CHECK_THAT(r.read_string("/parameters/scene"), Catch::Matchers::Contains("kind: collision"));
}

TEST_CASE("accuracy: collision study analysis finds worst cases, orders and writes its files",
          "[accuracy]") {
    ScratchDir dir("gs_collstudy");
    const fs::path runs = dir.path() / "runs";
    int n = 0;
    for (const IntegratorKind k : {IntegratorKind::gear6, IntegratorKind::verlet})
        for (const double dt : {2.5e-6, 5e-6, 1e-5, 2e-5})
            for (const bool wall : {false, true})
                run_into(runs, run_id("c", n++), probe_scene(k, dt, 1e4, 0.6, 0.6, wall), "coll");
    REQUIRE(is_collision_study(dir.str()));
    CollisionStudy c = analyse_collisions(dir.str());
    CHECK(c.rows.size() == 16);
    REQUIRE(c.steps.size() == 8);
    for (const StepSummary& s : c.steps) {
        CHECK(s.cases == 2);
        double worst = 0;
        for (const CollisionRow& row : c.rows)
            if (row.integrator == s.integrator && row.dt == s.dt)
                worst = std::max(worst, std::abs(row.eps_error));
        CHECK(s.max_eps_error == worst);
    }
    // Observed orders: the least-squares slope of ln|error| on ln dt over the steps <= fit_dt_max
    // (2e-5 s: all four here), recomputed from the rows. (What the orders should be is the
    // physics tests' matter: tests/physics/test_collisions.cpp.)
    REQUIRE(c.fits.size() == 4);
    for (const OrderFit& f : c.fits) {
        INFO(f.integrator << " wall " << f.wall << " order " << f.order_eps);
        CHECK(f.points == 4);
        double n = 0, sx = 0, sxx = 0, se = 0, sxe = 0, st = 0, sxt = 0;
        for (const CollisionRow& row : c.rows) {
            if (row.integrator != f.integrator || row.wall != f.wall) continue;
            const double x = std::log(row.dt), ye = std::log(std::abs(row.eps_error)),
                         yt = std::log(std::abs(row.contact_time_error));
            n += 1;
            sx += x;
            sxx += x * x;
            se += ye;
            sxe += x * ye;
            st += yt;
            sxt += x * yt;
        }
        REQUIRE(n == 4);
        const double den = n * sxx - sx * sx;
        CHECK(f.order_eps == Approx((n * sxe - sx * se) / den).epsilon(1e-12));
        CHECK(f.order_contact_time == Approx((n * sxt - sx * st) / den).epsilon(1e-12));
    }
    // Through the command: every file, in DIR/analysis.
    StdoutCapture cap;
    Args a({"analyze", dir.str(), "--no-figures"});
    CHECK(analyze_command(a.argc(), a.argv()) == 0);
    for (const char* f : {"collisions.csv", "orders.csv", "steps.csv", "report.md",
                          "fig_convergence.gp", "fig_convergence.dat"})
        CHECK(fs::exists(dir.path() / "analysis" / f));
}

TEST_CASE("accuracy: bed-level analysis compares points with the finest Gear-6 step",
          "[accuracy]") {
    ScratchDir coll("gs_bedcoll");
    int n = 0;
    for (const IntegratorKind k : {IntegratorKind::gear6, IntegratorKind::verlet})
        for (const double dt : {1e-5, 2e-5})
            run_into(coll.path() / "runs", run_id("c", n++),
                     probe_scene(k, dt, 1e3, 1.0, 1.0, false), "coll");

    ScratchDir dir("gs_bed");
    auto bed = [](IntegratorKind k, double dt, std::uint64_t seed) {
        Scene s = gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
        s.integrator.kind = k;
        s.integrator.dt = dt;
        s.seed = seed;
        s.schedule.transient_cycles = 1;
        s.schedule.averaged_cycles = 4;
        s.output.block_cycles = 2;
        return s;
    };
    n = 0;
    for (const std::uint64_t seed : {1, 2}) {
        run_into(dir.path() / "runs", run_id("b", n++), bed(IntegratorKind::gear6, 1e-5, seed),
                 "bed");
        run_into(dir.path() / "runs", run_id("b", n++), bed(IntegratorKind::verlet, 2e-5, seed),
                 "bed");
    }
    AnalysisOptions o;
    o.out = (dir.path() / "out").string();
    BedStudy b = analyse_bed_accuracy(dir.str(), coll.str(), o, nullptr);
    REQUIRE(b.points.size() == 2);
    REQUIRE(b.reference == 0);
    const BedPoint& ref = b.points[0];
    const BedPoint& v = b.points[1];
    CHECK(ref.integrator == "gear6");
    CHECK(ref.reference);
    CHECK(v.integrator == "verlet");
    CHECK(v.runs == 2);
    CHECK(v.failed == 0);
    CHECK(v.cells > 10);
    CHECK(std::isfinite(v.q_field));
    CHECK(v.q_field > 0);
    CHECK(v.seconds_per_cycle > 0);
    // The point's ledger residual: the median over its runs (b1, b3) of max_t |residual| over
    // the final wall work, read here from the run files; its restitution error: the collision
    // study's Verlet 2e-5 run (c3), |eps - eps_exact| as that run recorded it.
    {
        namespace layout = gs::engine::layout;
        double sum = 0;
        for (const char* id : {"b1", "b3"}) {
            gs::engine::io::RunFileReader r((dir.path() / "runs" / id / "run.h5").string());
            const auto res =
                r.read_doubles(layout::member(layout::kEnergy, layout::kEnergyResidual));
            const auto work =
                r.read_doubles(layout::member(layout::kEnergy, layout::kEnergyWallWork));
            double m = 0;
            for (const double x : res)
                m = std::max(m, std::abs(x));
            sum += m / std::abs(work.back());
        }
        CHECK(v.residual == Approx(sum / 2).epsilon(1e-12));
        gs::engine::io::RunFileReader cr((coll.path() / "runs" / "c3" / "run.h5").string());
        CHECK(v.restitution_error ==
              std::abs(cr.attr_double("/observables/collision", "eps_error")));
    }
    // Verlet's production step against the docs' acceptance bounds (docs/validation.md, the
    // verification table; tests/physics/test_bed.cpp, test_collisions.cpp).
    CHECK(v.residual < 1e-3);
    CHECK(v.restitution_error < 1e-3);
    // Exactly one default is chosen, or none with a reason.
    int chosen = 0;
    for (const BedPoint& p : b.points)
        chosen += p.chosen;
    CHECK(chosen <= 1);
    CHECK(!b.choice.empty());
    write_bed_study(b, false, nullptr);
    for (const char* f : {"accuracy.csv", "report.md", "fig_pareto.gp", "fig_field_error.gp"})
        CHECK(fs::exists(dir.path() / "out" / f));
}
