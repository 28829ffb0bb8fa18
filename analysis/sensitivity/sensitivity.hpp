// Sensitivity studies (docs/analysis.md, kind: sensitivity): runs that differ in model details
// (any scene keys) besides gamma_n and the seed. Runs are grouped into variants (equal scenes up
// to gamma_n and seed), each variant labelled by the keys in which the variants differ, and per
// (variant, gamma_n) the roll indicators, the mean vertical flow at the wall column, the surface
// height and the regime are tabulated with their seed scatter.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/options/options.hpp"

namespace gs::analysis {

struct SensitivityRow {
    int variant = 0;
    double gamma_n = 0;
    int runs = 0, failed = 0;
    std::string failure;
    double surface = 0;     // cm, seed mean of the median surface height
    double S = 0, S_se = 0; // surface-roll indicator at the surface column (x = 0.3 L)
    double D = 0, D_se = 0; // bulk-roll indicator at the bulk column (x = 0.1 L)
    double uy_wall = 0;     // cm per interval: mean u_y of the bulk column over the bed
    double uy_wall_se = 0;  //   (bottom .. surface - band), seed mean and standard error
    std::string regime;     // the runs' regimes, "a (2), b (1)" when they differ
    std::string wall_flow;  // "up", "down" or "unclear" (2 se of uy_wall)
};

struct SensitivityStudy {
    std::string dir, out_dir;
    std::vector<std::string> varied;    // the keys in which the variants differ
    std::vector<std::string> reference; // "key=value": each varied key's most common value
    std::vector<std::string> labels;    // per variant: departures from `reference`, "key=value, .."
    std::vector<SensitivityRow> rows;   // variant, then gamma_n descending
    std::vector<LeftOut> left_out;
    std::vector<std::string> files;
};

/// Reads the complete runs of dir (any scene differences) and the failed ones; throws
/// gs::InputError if there is no complete run.
SensitivityStudy analyse_sensitivity(const std::string& dir, AnalysisOptions options,
                                     std::ostream* log);

/// Writes sensitivity.csv and report.md into s.out_dir.
void write_sensitivity(SensitivityStudy& s);

} // namespace gs::analysis
