// Phase maps (docs/analysis.md, kind: phase-map): runs on a two-axis grid (two scene keys, e.g.
// material.gamma_n x container.width), per point the seed mean of the wall-column vertical flow
// W (the sign that separates the paper's high-damping pattern, grains down along the walls, from
// its low-damping one, grains up along the walls) with its seed standard error, a class decided
// by a t-test at a stated level, the column regime of every seed, the measured bed depth over the
// box width h/L and the dimensionless drive speed A 2 pi f / sqrt(L g); and the boundaries where
// the class changes between neighbours along each axis, located by the zero of the seed-mean W
// (linear in the log of the axis) with a bootstrap over seeds. Beside the wall flow, the roll
// regime from the topology of the seed-pooled stream function (analysis/report/regimes.hpp).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/options/options.hpp"

namespace gs::analysis {

/// One run's values.
struct PhaseRun {
    std::string id;
    double a = 0, b = 0;    // the two axis values
    double W = 0, W_se = 0; // cm per interval: mean u_y of the folded wall column over the bed
    double S = 0, D = 0;    // column indicators (docs/analysis.md)
    double h = 0;           // cm, median surface height
    double width = 0;       // cm
    double speed = 0;       // A 2 pi f / sqrt(L g)
    std::string regime;     // column regime of the run
    std::string topology;   // regime from the topology of the stream function (regimes.hpp)
    double dominance = 0;   // its order parameter Q = (G_s - G_b) / (G_s + G_b)
};

/// Seed statistics of one grid point.
struct PhasePoint {
    double a = 0, b = 0;
    int runs = 0, failed = 0;
    std::string failure;
    double W = 0, W_se = 0; // seed mean and standard error (one run: its block error)
    double t = 0;           // W / W_se
    double t_crit = 0;      // two-sided t quantile at the map's level, n - 1 degrees of freedom
    std::string wall_flow;  // "down", "up", "undetermined", "no data"
    double h_over_L = 0;    // seed means
    double speed = 0;
    std::string regimes;  // column regimes of the seeds, "a (2), b (1)"
    std::string topology; // topology regime of the seed-pooled stream function
    double dominance = 0; // its Q
    double kappa = 0;     // seed scatter over block error of psi (regimes.hpp)
};

/// A class change between neighbours along one axis at a fixed value of the other.
struct PhaseBoundary {
    std::string along;           // the axis key the boundary is crossed along
    std::string at_key;          // the other axis key
    double at = 0;               // its value
    double lo = 0, hi = 0;       // bracketing axis values
    double estimate = 0;         // zero of the seed-mean W (NaN if not found)
    double q16 = 0, q84 = 0;     // bootstrap interval (NaN without resamples)
    double located_fraction = 0; // of the bootstrap resamples
    std::string from, to;        // classes at lo and hi
    bool decided = false;        // both sides decided (not "undetermined")
};

struct PhaseMap {
    std::string dir, out_dir;
    std::string key_a, key_b;     // axes (a: the map's x axis, b: its y axis)
    std::vector<double> a_values; // ascending
    std::vector<double> b_values; // ascending
    double level = 0.95;          // two-sided confidence of the wall-flow class
    std::vector<PhaseRun> run_values;
    std::vector<PhasePoint> points; // b slowest, a fastest (both ascending)
    std::vector<PhaseBoundary> boundaries;
    std::vector<LeftOut> left_out;
    std::vector<std::string> files;
    std::string figures_note;
    const PhasePoint* at(std::size_t ia, std::size_t ib) const {
        return &points[ib * a_values.size() + ia];
    }
};

/// Two-sided Student-t quantile t_{1 - (1 - level)/2, dof} (dof >= 1), from GSL.
double t_quantile(double level, int dof);

/// Wall-flow class of a seed mean: "down" if W < -t_crit se, "up" if W > t_crit se,
/// "undetermined" otherwise (or without an error).
std::string wall_flow_class(double W, double se, double t_crit);

/// Reads the study's complete runs (any scene differences besides the two axes are refused),
/// failed runs, and builds the map. axes: two scene keys (options' `axes`, else the sweep's
/// varied keys); throws gs::InputError naming what is missing.
PhaseMap analyse_phase_map(const std::string& dir, AnalysisOptions options, std::ostream* log);

/// Boundaries along each axis from the points and the runs (bootstrap over seeds).
std::vector<PhaseBoundary> phase_boundaries(const PhaseMap& m, int bootstrap, std::uint64_t seed);

/// Writes phase.csv, phase_runs.csv, phase_boundaries.csv, report.md and, with figures on,
/// phase_map.png into m.out_dir.
void write_phase_map(PhaseMap& m, bool figures, std::ostream* log);

} // namespace gs::analysis
