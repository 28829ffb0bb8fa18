// The analysis of one run (see run_analysis.hpp): field, surface, columns, indicators, stream
// function, pattern, topology, wall flow, ledger and cost, in that order.
#include "analysis/run/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "analysis/fields/blocks.hpp"
#include "analysis/fields/kernel.hpp"
#include "analysis/fields/surface.hpp"
#include "analysis/flow/regimes.hpp"
#include "analysis/output/files.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis {

namespace layout = engine::layout;
using engine::io::RunFileReader;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The field a run is analysed with, per the options.
Field options_field(const RunRecord& run, const AnalysisOptions& o, std::string& note) {
    Field stored = load_binned_field(run);
    if (o.kernel.type == KernelType::none) {
        if (o.cell > 0 && std::abs(o.cell - stored.grid.cell) > 1e-9 * stored.grid.cell) {
            const double ratio = o.cell / stored.grid.cell;
            const int k = static_cast<int>(std::lround(ratio));
            if (k < 1 || std::abs(ratio - k) > 1e-6)
                throw InputError("analysis option cell: " + format_g(o.cell, 8) +
                                 " cm is not a whole multiple of the stored cell " +
                                 format_g(stored.grid.cell, 8) + " cm (" + run.path +
                                 "); re-binning merges whole cells");
            return rebin(stored, k);
        }
        return stored;
    }
    const std::optional<Frames> fr = load_frames(run);
    if (!fr) {
        note = "kernel requested, but the run has no particle frames in its averaging window "
               "(scene output.snapshot_every = 0): binned field used";
        return stored;
    }
    const double w = run.scene.container.width;
    const double want = o.cell > 0 ? o.cell : stored.grid.cell;
    Grid g;
    g.nx = std::max(1, static_cast<int>(std::lround(w / want)));
    g.cell = w / g.nx;
    g.ny = std::max(1, static_cast<int>(std::floor(stored.grid.height() / g.cell + 1e-9)));
    return coarse_grain(*fr, g, o.kernel);
}

/// Rate of a ledger column over the averaged cycles (erg/s), or NaN.
double ledger_rate(const RunFileReader& r, const engine::Scene& s, const char* column) {
    const std::string g = std::string(layout::kEnergy) + "/";
    if (!r.has(g + column) || !r.has(g + layout::kEnergyTime)) return kNaN;
    const std::vector<double> t = r.read_doubles(g + layout::kEnergyTime);
    const std::vector<double> x = r.read_doubles(g + column);
    if (t.size() != x.size() || t.size() < 2) return kNaN;
    const double period = 1.0 / s.drive.frequency;
    const double t0 = s.schedule.transient_cycles * period - 1e-6 * period;
    std::size_t k0 = 0;
    while (k0 < t.size() && t[k0] < t0)
        ++k0;
    const std::size_t k1 = t.size() - 1;
    if (k0 >= k1 || !(t[k1] > t[k0])) return kNaN;
    return (x[k1] - x[k0]) / (t[k1] - t[k0]);
}

/// max |ledger residual| / |wall work at the end|, or NaN without a ledger.
double ledger_residual(const RunFileReader& r) {
    if (!r.has(layout::member(layout::kEnergy, layout::kEnergyResidual))) return kNaN;
    const std::vector<double> res =
        r.read_doubles(layout::member(layout::kEnergy, layout::kEnergyResidual));
    const std::vector<double> work =
        r.read_doubles(layout::member(layout::kEnergy, layout::kEnergyWallWork));
    if (res.empty() || work.empty() || work.back() == 0) return kNaN;
    double m = 0;
    for (double v : res)
        m = std::max(m, std::abs(v));
    return m / std::abs(work.back());
}

/// The ledger and the cost attributes of the run file.
void read_ledger_and_cost(RunAnalysis& a) {
    const engine::Scene& s = a.run.scene;
    const RunFileReader r(a.run.path);
    a.ledger.diss_normal = ledger_rate(r, s, layout::kEnergyDissNormal);
    a.ledger.diss_tangential = ledger_rate(r, s, layout::kEnergyDissTangential);
    a.ledger.wall_power = ledger_rate(r, s, layout::kEnergyWallWork);
    a.ledger.residual = ledger_residual(r);
    a.dt = r.has_attr(layout::kParameters, layout::kDt)
               ? r.attr_double(layout::kParameters, layout::kDt)
               : kNaN;
    a.seconds_per_cycle = kNaN;
    if (r.has_attr(layout::kProvenance, layout::kWallSeconds) &&
        r.has_attr(layout::kSettle, layout::kSettleTime)) {
        const double wall = r.attr_double(layout::kProvenance, layout::kWallSeconds);
        const double settle = r.attr_double(layout::kSettle, layout::kSettleTime);
        const double period = 1.0 / s.drive.frequency;
        const double cycles = s.schedule.transient_cycles + s.schedule.averaged_cycles;
        a.seconds_per_cycle = wall * period / (settle + cycles * period);
    }
}

} // namespace

RunAnalysis analyse_run(const RunRecord& run, const AnalysisOptions& o, FieldChoice field) {
    RunAnalysis a;
    a.run = run;
    read_ledger_and_cost(a);
    if (field == FieldChoice::none) return a;
    a.field = field == FieldChoice::options ? options_field(run, o, a.method_note)
                                            : load_binned_field(run);
    if (o.blocks > 0)
        a.field = leading_blocks(a.field, static_cast<std::size_t>(o.blocks), run.mean_grain_mass,
                                 run.path.c_str());
    const double cell = a.field.grid.cell;
    a.surface = surface_heights(a.field, SurfaceSpec{o.surface_fraction, o.bottom});
    a.h = median_surface(a.surface);
    a.surface_col = folded_column(a.field, a.surface, o.surface_x, o.column_width, Component::ux);
    a.bulk_col = folded_column(a.field, a.surface, o.bulk_x, o.column_width, Component::uy);
    a.ind = column_indicators(a.surface_col, a.bulk_col, cell,
                              IndicatorSpec{o.bottom, o.surface_band, o.significance});
    a.pattern = stream_pattern(
        a.field, a.h,
        PatternSpec{o.bottom, o.psi_significance, o.psi_threshold, o.psi_min_cells, true});
    a.agree = a.ind.regime == a.pattern.regime;
    a.psi = stream_of(a.field);
    a.topo_in = topology_input(a.field, a.psi, a.surface, o.bottom);
    a.topo = classify_topology(a.topo_in, TopologySpec{});
    a.topo_disagreement = regime_disagreement(a.ind, a.topo, o);
    const BandMean w = band_mean(a.bulk_col.folded, cell, o.bottom, a.ind.h_bulk_col);
    a.W = w.mean;
    a.W_se = w.se;
    const BandMean u = band_mean(a.bulk_col.folded, cell, o.bottom, a.bulk_col.h - o.surface_band);
    a.uy_wall = u.mean;
    a.uy_wall_se = u.se;
    return a;
}

std::string wall_flow_direction(double w, double se, double k) {
    if (!std::isfinite(w) || !std::isfinite(se)) return "unclear";
    if (w > k * se) return "up";
    if (w < -k * se) return "down";
    return "unclear";
}

} // namespace gs::analysis
