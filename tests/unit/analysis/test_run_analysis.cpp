// The one analysis of one run (analysis/run/) on a synthetic run file whose wall flow is known by
// construction, its table of named observables, the refusal of a non-finite field
// (analysis/fields/runs.cpp), and the consistency of the transition table
// (analysis/transitions/table.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/gsa/global_study.hpp"
#include "analysis/run/observables.hpp"
#include "analysis/run/run_analysis.hpp"
#include "analysis/transitions/table.hpp"
#include "capture.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/number.hpp"

using namespace gs::analysis;
using namespace gs::analysis::test;
using Catch::Matchers::Contains;
namespace layout = gs::engine::layout;

namespace {

constexpr int kNx = 10, kNy = 12;
constexpr double kCell = 2.0, kBed = 14.0; // cm: a bed up to y = 14 in a 20 x 24 cm grid

/// A binned field: solid fraction 0.8 in the bed and 0 above, u_x = 0, u_y = the row's centre
/// height y (cm per interval) in every column, 100 samples and 4 blocks per bed cell, standard
/// errors 0.1; no fluxes. `poison` >= 0: that cell's u_x is NaN (samples kept, or 0 if
/// `empty`).
std::string write_run(const ScratchDir& dir, int poison = -1, bool empty = false) {
    const std::string path = (dir.path() / "run.h5").string();
    gs::engine::io::RunFileWriter w(path);
    const std::string g = layout::kDisplacement;
    w.create_group(g);
    w.attr(g, layout::kFieldNx, std::int64_t{kNx});
    w.attr(g, layout::kFieldNy, std::int64_t{kNy});
    w.attr(g, layout::kFieldCellSize, kCell);
    w.attr(g, layout::kFieldIntervals, std::int64_t{50});
    const std::size_t n = kNx * kNy;
    std::vector<double> ux(n, 0), uy(n), se(n, 0.1), samples(n), blocks(n), phi(n), zero(n, 0);
    for (int iy = 0; iy < kNy; ++iy)
        for (int ix = 0; ix < kNx; ++ix) {
            const std::size_t c = static_cast<std::size_t>(iy * kNx + ix);
            const double y = (iy + 0.5) * kCell;
            const bool bed = y < kBed;
            uy[c] = bed ? y : std::nan("");
            ux[c] = bed ? 0.0 : std::nan("");
            samples[c] = bed ? 100 : 0;
            blocks[c] = bed ? 4 : 0;
            phi[c] = bed ? 0.8 : 0.0;
        }
    if (poison >= 0) {
        ux[static_cast<std::size_t>(poison)] = std::nan("");
        if (empty) samples[static_cast<std::size_t>(poison)] = 0;
    }
    auto put = [&](const char* name, const std::vector<double>& v) {
        w.write(g + "/" + name, v, {kNy, kNx});
    };
    put(layout::kFieldUx, ux);
    put(layout::kFieldUy, uy);
    put(layout::kFieldUxSe, se);
    put(layout::kFieldUySe, se);
    put(layout::kFieldSamples, samples);
    put(layout::kFieldBlocks, blocks);
    put(layout::kFieldAreaFraction, phi);
    put(layout::kFieldJx, zero);
    put(layout::kFieldJy, zero);
    w.commit();
    return path;
}

RunRecord record(const std::string& path) {
    RunRecord r;
    r.path = path;
    r.id = "synthetic";
    r.scene.container.width = kNx * kCell;
    r.mean_grain_mass = 1.0;
    return r;
}

/// The overlap-weighted mean over (lo, hi) of u_y = the row centre: rows of height kCell.
double band_of_rows(double lo, double hi) {
    double s = 0, w = 0;
    for (int iy = 0; iy < kNy; ++iy) {
        const double a = std::max(0.0, std::min(hi, (iy + 1) * kCell) - std::max(lo, iy * kCell));
        s += a * (iy + 0.5) * kCell;
        w += a;
    }
    return s / w;
}

} // namespace

TEST_CASE("run analysis: the wall flow of a known field, over the bed and below the band",
          "[run-analysis]") {
    ScratchDir dir("gs_run_analysis");
    const RunRecord rec = record(write_run(dir));
    AnalysisOptions o;
    resolve_options(o, rec.scene);
    const RunAnalysis a = analyse_run(rec, o);
    // The bed's top is where phi falls below half its bulk value: between the rows at 13 and 15.
    REQUIRE(a.bulk_col.h > 12.0);
    REQUIRE(a.bulk_col.h < 16.0);
    // u_y is the row centre in every column, so W and uy_wall are the band means of the rows
    // by hand (exact up to rounding: sums of a dozen terms, relative 1e-12).
    CHECK(a.W == Approx(band_of_rows(o.bottom, a.bulk_col.h)).epsilon(1e-12));
    CHECK(a.uy_wall ==
          Approx(band_of_rows(o.bottom, a.bulk_col.h - o.surface_band)).epsilon(1e-12));
    CHECK(a.uy_wall < a.W); // u_y grows with height: the band below the surface band is lower
    CHECK(std::isfinite(a.W_se));
    // Nothing flows sideways and the fluxes vanish: S = 0 and no roll cell anywhere.
    CHECK(a.ind.S == Approx(0.0).margin(1e-15));
    CHECK(a.topo.cells.empty());
    // No ledger in the file: its rates are NaN, as the cost without provenance times.
    CHECK(std::isnan(a.ledger.diss_normal));
    CHECK(std::isnan(a.seconds_per_cycle));
    // FieldChoice::none reads the ledger alone: no field, no columns.
    const RunAnalysis l = analyse_run(rec, o, FieldChoice::none);
    CHECK(l.field.grid.nx == 0);
    CHECK(std::isnan(l.ledger.wall_power));
}

TEST_CASE("run analysis: the observable table names each once, and reads the analysis",
          "[run-analysis]") {
    ScratchDir dir("gs_run_observables");
    const RunRecord rec = record(write_run(dir));
    AnalysisOptions o;
    resolve_options(o, rec.scene);
    const RunAnalysis a = analyse_run(rec, o);
    std::set<std::string> names;
    for (const Observable& obs : observables()) {
        INFO(obs.name);
        CHECK(names.insert(obs.name).second);
        CHECK(!obs.description.empty());
        CHECK((obs.type == Observable::Type::number ? obs.number != nullptr
                                                    : obs.category != nullptr));
        CHECK(find_observable(obs.name) == &obs);
        // Every one is a response of the global study, of the kind its source says.
        const gsa::ResponseSpec r = gsa::parse_response(obs.name);
        CHECK(r.kind == (obs.source == Observable::Source::ledger ? gsa::ResponseSpec::ledger
                                                                  : gsa::ResponseSpec::indicator));
        // A number's cell reads back as the number exactly (or is empty when not finite).
        if (obs.type == Observable::Type::number) {
            const std::string cell = observable_cell(obs, a);
            const double v = obs.number(a);
            if (std::isfinite(v))
                CHECK(gs::text::parse_number(cell).value() == v);
            else
                CHECK(cell.empty());
        }
    }
    CHECK(observable_number(a, "W") == a.W);
    CHECK(observable_number(a, "uy_wall") == a.uy_wall);
    CHECK(observable_cell(*find_observable("regime"), a) == a.ind.regime);
    CHECK(find_observable("speed") == nullptr);
    CHECK_THROWS_AS(observable_number(a, "regime"), gs::InputError);
    CHECK(observable_names().rfind("S, R, D, ", 0) == 0);
}

TEST_CASE("run analysis: a field with NaN where a cell has samples is refused, naming the cell",
          "[run-analysis]") {
    ScratchDir dir("gs_run_nan");
    const int cell = 3 * kNx + 4; // (ix 4, iy 3), inside the bed
    const RunRecord bad = record(write_run(dir, cell));
    CHECK_THROWS_WITH(load_binned_field(bad),
                      Contains("/fields/displacement/ux is nan at cell (ix 4, iy 3), which holds "
                               "100 samples: expected a finite value"));
    AnalysisOptions o;
    resolve_options(o, bad.scene);
    CHECK_THROWS_AS(analyse_run(bad, o), gs::InputError);
    // The same NaN in a cell without samples is how the engine marks an empty cell: accepted.
    ScratchDir dir2("gs_run_nan_empty");
    CHECK_NOTHROW(load_binned_field(record(write_run(dir2, cell, true))));
}

TEST_CASE("transition table: keys unique, partners and orders exist, decisions as the rows say",
          "[transitions]") {
    std::set<std::string> keys;
    for (const TransitionSpec& s : transition_specs())
        CHECK(keys.insert(s.key).second);
    AnalysisOptions o;
    o.significance = 2.5;
    for (const TransitionSpec& s : transition_specs()) {
        INFO(s.key);
        CHECK(s.value != nullptr);
        CHECK(s.method != nullptr);
        if (*s.cross_check_with) {
            CHECK(keys.count(s.cross_check_with) == 1);
            CHECK(*s.cross_check_label);
        }
        if (*s.above) CHECK(keys.count(s.above) == 1);
        CHECK(&transition_spec(s.key) == &s);
        const DecisionSpec d = decision_of(s, o);
        CHECK(d.significance == (s.rule != DecisionRule::sign_only));
        CHECK(d.sign_test == (s.rule == DecisionRule::sign_test));
        if (d.significance) {
            CHECK(d.alpha == Approx(one_sided_level(2.5)));
            CHECK(d.expect == s.expect);
        }
    }
    CHECK_THROWS(transition_spec("gamma_3"));
    // Every panel the figures draw has its first transition, and a rank is used once per panel.
    for (const Panel p :
         {Panel::surface, Panel::bulk, Panel::wall, Panel::order, Panel::order_columns}) {
        REQUIRE(first_marked(p) != nullptr);
        std::set<int> ranks;
        for (const TransitionSpec& s : transition_specs())
            if (s.mark.panel == p) CHECK(ranks.insert(s.mark.rank).second);
    }
}
