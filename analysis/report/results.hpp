// Everything one `study analyze` computes, in one place, for the CSV/JSON writers, the figures
// and report.md: per-run fields, columns, indicators and patterns; per-gamma_n seed averages;
// the transitions and the eta table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/eta/eta_table.hpp"
#include "analysis/fields/field.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/flow/indicators.hpp"
#include "analysis/flow/stream.hpp"
#include "analysis/flow/topology.hpp"
#include "analysis/options/options.hpp"
#include "analysis/profiles/profiles.hpp"
#include "analysis/run/run_analysis.hpp"
#include "analysis/transitions/table.hpp"

namespace gs::analysis {

/// The seeds at one gamma_n.
struct GammaGroup {
    double gamma_n = 0;
    std::vector<std::size_t> runs; // indices into AnalysisResults::runs
    Field pooled;                  // seed-pooled field
    double h = 0;                  // surface of the pooled field (median over columns), cm
    MeanProfile ux_surface;        // seed mean of the folded u_x column at surface_x
    MeanProfile uy_bulk;           // seed mean of the folded u_y column at bulk_x
    double h_surface_col = 0, h_bulk_col = 0; // mean column surfaces, cm
    // Wall flow W: seed mean and standard error (sd / sqrt(n) over seeds; one seed: its own
    // block standard error), and its direction at `significance` standard errors.
    double W = 0, W_se = 0;
    std::string W_se_from; // "seeds" or "blocks (one seed)"
    std::string wall_flow;
    // The topology of the seed-averaged point (regimes.hpp: psi averaged over seeds, standard
    // error from the blocks scaled by the seeds' scatter ratio kappa when it exceeds 1).
    Topology topo;
    double kappa = 0;      // seed scatter / block error of psi over the field (NaN: one seed)
    std::string topo_runs; // the runs' topology classes, e.g. "3 coexisting, 1 undetermined"
};

struct AnalysisResults {
    std::string dir;     // study folder
    std::string out_dir; // DIR/analysis
    AnalysisOptions options;
    Discovery discovery;
    std::vector<RunAnalysis> runs;       // same order as discovery.used
    std::vector<GammaGroup> groups;      // gamma_n descending
    std::vector<Transition> transitions; // one per row of transition_specs(), in its order
    std::vector<CrossCheck> cross_checks;
    std::vector<EtaRow> eta; // grid rows, then rows at the located transitions
    EtaSetup eta_setup;
    std::vector<double> radii;         // radii of the eta table (rmin, mean, rmax)
    std::string method;                // "binning", "kernel ..." (with exceptions in method_note)
    std::string git_revision;          // of this binary
    std::string created;               // UTC time of the analysis
    std::vector<std::string> warnings; // study-wide: few seeds, options that fell back
    std::string presence_control;      // how the per-run presences were decided
    // Figures (filled by the figure writer).
    bool figures_made = false;
    std::string figures_note;         // why figures were skipped, or rendering errors
    int figure_errors = 0;            // figures gnuplot failed to render
    std::vector<std::string> figures; // PNG file names made
    std::vector<std::string> files;   // every file written (relative to out_dir)
};

/// The transition of r with this key (a TransitionSpec's key), or nullptr.
inline const Transition* transition_of(const AnalysisResults& r, std::string_view key) {
    for (const Transition& t : r.transitions)
        if (t.key == key) return &t;
    return nullptr;
}

} // namespace gs::analysis
