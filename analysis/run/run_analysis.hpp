// The analysis of one run (docs/analysis.md, "One run"): everything the project computes from a
// single complete run file, computed once, in one place. Every analysis kind (the damping
// pipeline, sensitivity, bed accuracy, phase maps, global sensitivity) and `study`'s refinement
// responses start from a RunAnalysis; what they do afterwards (seed groups, transitions, indices)
// is theirs. A new per-run observable is a field here, computed in analyse_run, and (to be
// nameable as a response) a row of the observable table (observables.hpp).
#pragma once

#include <string>
#include <vector>

#include "analysis/fields/field.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/flow/indicators.hpp"
#include "analysis/flow/stream.hpp"
#include "analysis/flow/topology.hpp"
#include "analysis/options/options.hpp"
#include "analysis/profiles/profiles.hpp"

namespace gs::analysis {

/// Rates of the energy ledger over the averaged cycles (erg/s; NaN without a ledger) and its
/// worst closure: max |residual| over the run / |wall work at the end| (NaN without a ledger).
struct LedgerRates {
    double diss_normal = 0, diss_tangential = 0, wall_power = 0;
    double residual = 0;
};

struct RunAnalysis {
    RunRecord run;
    Field field;                 // as analysed (binned, re-binned or coarse-grained)
    std::string method_note;     // e.g. why the kernel was not used for this run
    std::vector<double> surface; // h(x) per column, cm
    double h = 0;                // median surface, cm
    FoldedColumn surface_col;    // u_x at surface_x and width - surface_x
    FoldedColumn bulk_col;       // u_y at bulk_x and width - bulk_x
    ColumnIndicators ind;        // per-run presences (single tests, no study-wide control)
    Pattern pattern;             // the stream-function pattern of the smoothed folded psi
    bool agree = false;          // column and pattern regimes are the same
    StreamFunction psi;          // the closed stream function of the field (stream.hpp)
    // Roll cells and regime from the topology of the folded stream function (topology.hpp),
    // with every continuous order parameter (Topology: G_s, G_b, areas, extents, depths, Q).
    TopologyInput topo_in;
    Topology topo;
    std::string topo_disagreement; // empty if the column and topology regimes agree, else why
    // Wall flow: mean u_y of the wall (bulk) column over the bed, (bottom, h of the column); > 0
    // the grains rise along the wall, < 0 they sink. Its standard error from the field's blocks.
    double W = 0, W_se = 0; // cm per snapshot interval
    // The same column below the surface band, (bottom, h of the column - band): the sensitivity
    // studies' and phase maps' wall flow (response uy_wall).
    double uy_wall = 0, uy_wall_se = 0; // cm per snapshot interval
    LedgerRates ledger;
    // Cost: wall seconds per drive cycle (settling counted as its share of cycles; NaN when the
    // run file lacks the times) and the resolved time step (s, NaN if not recorded).
    double seconds_per_cycle = 0, dt = 0;
};

/// Which field a run is analysed with: the stored binned field as it is, or the field the
/// options ask for (cell: re-binned by whole cells; kernel: coarse-grained from the frames, the
/// binned field when the run has no frames, with a method_note saying so); or none: only the
/// ledger and the cost are read (a run file without a field can be asked for those), every
/// field quantity left at its default.
enum class FieldChoice { stored, options, none };

/// Everything about one complete run. `o` must be resolved (resolve_options) for the run's
/// scene. With o.blocks > 0 the field is that of the first o.blocks averaging blocks
/// (fields/blocks.hpp), as a run averaged over them alone would have it. Throws gs::InputError for
/// an unreadable or inconsistent run file, or a cell that is not a whole multiple of the stored
/// one.
RunAnalysis analyse_run(const RunRecord& run, const AnalysisOptions& o,
                        FieldChoice field = FieldChoice::stored);

/// Direction of the wall flow from a mean and its standard error: "up" (W > k se), "down"
/// (W < -k se) or "unclear".
std::string wall_flow_direction(double w, double se, double k);

} // namespace gs::analysis
