// The first K averaging blocks of a run (analysis/fields/blocks.hpp) against a run averaged over
// those K blocks alone: the same scene and seed, so the same trajectory (the observers do not act
// on the dynamics), and the field binned over the shorter window must come out of the longer
// run's block means. Exact quantities are compared to round-off: sums of the same doubles in
// another order differ by a few ulp of the largest term, so 1e-12 relative to the field's scale.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/fields/blocks.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/flow/stream.hpp"
#include "capture.hpp"
#include "engine/core/errors.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

using namespace gs::analysis;
using namespace gs::analysis::test;

namespace {

gs::engine::Scene scene(int averaged) {
    gs::engine::Scene s =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.material.gamma_n = 2000;
    s.seed = 7;
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = averaged;
    s.output.block_cycles = 1;
    s.output.snapshot_every = 0;
    s.integrator.dt = 1e-5;
    return s;
}

RunRecord run(const ScratchDir& dir, const std::string& name, int averaged) {
    RunRecord r;
    r.path = dir.file(name);
    gs::engine::RunOptions o;
    o.out_file = r.path;
    gs::engine::run_scene(scene(averaged), o);
    r.id = name;
    r.mean_grain_mass = 1.0;
    return r;
}

/// max |a - b| over the entries where both are finite; NaN patterns must agree.
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
    REQUIRE(a.size() == b.size());
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        REQUIRE(std::isfinite(a[i]) == std::isfinite(b[i]));
        if (std::isfinite(a[i])) m = std::max(m, std::abs(a[i] - b[i]));
    }
    return m;
}

double scale(const std::vector<double>& a) {
    double m = 0;
    for (double v : a)
        if (std::isfinite(v)) m = std::max(m, std::abs(v));
    return m;
}

} // namespace

TEST_CASE("blocks: the first blocks of a long run are the field of the short run",
          "[analysis][blocks]") {
    ScratchDir dir("gs_blocks");
    const RunRecord long_run = run(dir, "long.h5", 4), short_run = run(dir, "short.h5", 2);
    const Field full = load_binned_field(long_run), want = load_binned_field(short_run);
    REQUIRE(full.faces);
    REQUIRE(full.faces->blocks == 4);
    const Field got = leading_blocks(full, 2, long_run.mean_grain_mass, "long.h5");
    const double tol = 1e-12;
    CHECK(max_diff(got.samples, want.samples) == 0);
    CHECK(max_diff(got.blocks, want.blocks) == 0);
    CHECK(max_diff(got.ux, want.ux) <= tol * scale(want.ux));
    CHECK(max_diff(got.uy, want.uy) <= tol * scale(want.uy));
    CHECK(max_diff(got.ux_se, want.ux_se) <= tol * scale(want.ux_se));
    CHECK(max_diff(got.uy_se, want.uy_se) <= tol * scale(want.uy_se));
    REQUIRE(got.faces);
    REQUIRE(want.faces);
    CHECK(got.faces->intervals == want.faces->intervals);
    CHECK(max_diff(got.faces->fx, want.faces->fx) <= tol * scale(want.faces->fx));
    CHECK(max_diff(got.faces->fy, want.faces->fy) <= tol * scale(want.faces->fy));
    CHECK(max_diff(got.faces->mass_start, want.faces->mass_start) == 0);
    // mass_end from the balance: exact up to the round-off of intervals x the face sums.
    CHECK(max_diff(got.faces->mass_end, want.faces->mass_end) <=
          1e-9 * scale(want.faces->mass_start));
    CHECK(max_diff(got.faces->block_ux, want.faces->block_ux) == 0);
    // The closed stream function from the faces, and its block errors, follow.
    const StreamFunction a = stream_of(got), b = stream_of(want);
    CHECK(max_diff(a.psi, b.psi) <= 1e-10 * scale(b.psi));
    CHECK(max_diff(a.psi_se, b.psi_se) <= 1e-10 * scale(b.psi_se));
    // The mass flux is not stored per block: it is rebuilt as mean grain mass x samples x u /
    // (cell area x intervals) (blocks.hpp), which is the definition checked here; the exact one
    // sums each grain's own mass, and the two differ in sign where u_x is small (they do in about
    // one cell in ten here), so the pattern cross-check of a truncated field is approximate.
    const double area = want.grid.cell * want.grid.cell;
    for (std::size_t c = 0; c < want.jx.size(); ++c)
        if (want.samples[c] > 0)
            CHECK(got.jx[c] == Approx(long_run.mean_grain_mass * got.samples[c] * got.ux[c] /
                                      (area * got.faces->intervals))
                                   .margin(1e-15));
    // All blocks of a run without a partial block: the stored field itself.
    const Field all = leading_blocks(full, 4, long_run.mean_grain_mass, "long.h5");
    CHECK(all.method == full.method);
    CHECK(max_diff(all.jx, full.jx) == 0);
}

TEST_CASE("blocks: asking for more blocks than a run stores is refused, naming the run",
          "[analysis][blocks]") {
    ScratchDir dir("gs_blocks");
    const RunRecord r = run(dir, "two.h5", 2);
    const Field f = load_binned_field(r);
    CHECK_THROWS_WITH(leading_blocks(f, 3, 1.0, "two.h5"),
                      Catch::Matchers::Contains("two.h5") &&
                          Catch::Matchers::Contains("requested, the run stores 2"));
    CHECK_THROWS_AS(leading_blocks(f, 0, 1.0, "two.h5"), gs::InputError);
    Field bare = f;
    bare.faces.reset();
    CHECK_THROWS_WITH(leading_blocks(bare, 1, 1.0, "two.h5"),
                      Catch::Matchers::Contains("no block means"));
}
