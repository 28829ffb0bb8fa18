// Everything one `study analyze` computes, in one place, for the CSV/JSON writers, the figures
// and report.md: per-run fields, columns, indicators and patterns; per-gamma_n seed averages;
// the transitions and the eta table.
#pragma once

#include <string>
#include <vector>

#include "analysis/cli/options.hpp"
#include "analysis/eta/eta_table.hpp"
#include "analysis/fields/field.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/profiles/profiles.hpp"
#include "analysis/transitions/crossing.hpp"
#include "analysis/transitions/indicators.hpp"
#include "analysis/transitions/stream.hpp"
#include "analysis/transitions/topology.hpp"

namespace gs::analysis {

struct RunAnalysis {
    RunRecord run;
    Field field;                 // as analysed (binned, re-binned or coarse-grained)
    std::string method_note;     // e.g. why the kernel was not used for this run
    std::vector<double> surface; // h(x) per column, cm
    double h = 0;                // median surface, cm
    FoldedColumn surface_col;    // u_x at surface_x and width - surface_x
    FoldedColumn bulk_col;       // u_y at bulk_x and width - bulk_x
    ColumnIndicators ind;
    Pattern pattern;
    bool agree = false; // column and pattern regimes are the same
    // Roll cells and regime from the topology of the folded stream function (topology.hpp).
    TopologyInput topo_in;
    Topology topo;
    std::string topo_disagreement; // empty if the column and topology regimes agree, else why
    // Wall flow: mean u_y of the wall (bulk) column over the bed, (bottom, h of the column); > 0
    // the grains rise along the wall, < 0 they sink. Its standard error from the field's blocks.
    double W = 0, W_se = 0; // cm per snapshot interval
};

/// Direction of the wall flow from a mean and its standard error: "up" (W > k se), "down"
/// (W < -k se) or "unclear".
std::string wall_flow_direction(double w, double se, double k);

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

/// Column and pattern estimates of one transition compared.
struct CrossCheck {
    std::string transition; // "gamma_1" or "gamma_2"
    bool agree = false;
    std::string note;
};

struct AnalysisResults {
    std::string dir;     // study folder
    std::string out_dir; // DIR/analysis
    AnalysisOptions options;
    Discovery discovery;
    std::vector<RunAnalysis> runs;       // same order as discovery.used
    std::vector<GammaGroup> groups;      // gamma_n descending
    std::vector<Transition> transitions; // gamma_1/gamma_2 x columns/pattern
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

} // namespace gs::analysis
