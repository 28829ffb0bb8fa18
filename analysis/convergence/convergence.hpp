// The convergence test of a damping study's transitions (docs/analysis.md, "Convergence"): the
// same study analysed with less averaging and fewer seeds — the first K averaging blocks of
// every run (fields/blocks.hpp) crossed with replicas 0 .. N-1 at every gamma_n — and, for every
// transition of the table (transitions/table.hpp), whether its located value stays inside its
// interval as the averaging and the seeds double and whether the interval shrinks as the data
// grow. The step-fit rows (continuous order parameters of the seed-pooled flow) are the
// definitions under test; the other rows are reported beside them as diagnostics.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/options/options.hpp"
#include "analysis/transitions/crossing.hpp"

namespace gs::analysis {

/// One transition at one setting (blocks, seeds).
struct ConvergenceCell {
    std::string key;
    int blocks = 0;    // averaging blocks per run
    double cycles = 0; // averaged drive cycles per run (blocks x block_cycles)
    int seeds = 0;     // replicas per gamma_n
    Transition t;      // as the damping analysis locates it at this setting
};

/// One step from a setting to the next larger one along one axis (cycles or seeds).
struct ConvergenceStep {
    std::string key;
    std::string axis; // "cycles" or "seeds"
    const ConvergenceCell* from = nullptr;
    const ConvergenceCell* to = nullptr;
    bool both_located = false;
    double shift = 0;    // ln(gamma_to / gamma_from)
    double allowed = 0;  // 1.96 x the from-setting's 68 % half-width on the side of the shift
    bool stays = false;  // |shift| <= allowed (both located)
    double ratio = 0;    // 68 % width (ln) at `to` / at `from`
    double expected = 0; // sqrt(data at from / data at to): the ratio of statistical errors
};

/// A transition's verdict over all settings.
struct ConvergenceVerdict {
    std::string key, name;
    bool definition = false; // a step-fit row (the definition under test); else a diagnostic
    std::string verdict;     // "converged", "consistently absent", "not converged: ..."
    bool converged = false;
    int located = 0, cells = 0;
    int steps_tested = 0, steps_stayed = 0;
    double overall_ratio = 0, overall_expected = 0; // first located setting -> the full study
};

struct ConvergenceStudy {
    std::string dir, out_dir;
    AnalysisOptions options;
    std::vector<int> blocks, seeds; // the settings, ascending
    double block_cycles = 0;        // cycles per averaging block
    int stored_blocks = 0;          // fewest blocks any run stores
    int replicas = 0;               // fewest replicas at any gamma_n
    int runs = 0;
    std::vector<ConvergenceCell> cells; // transition-major, then blocks, then seeds
    std::vector<ConvergenceStep> steps;
    std::vector<ConvergenceVerdict> verdicts; // in the table's order
    std::vector<std::string> warnings;
    std::vector<std::string> files;
};

/// Analyses the study folder at every (blocks, seeds) setting and judges every transition.
/// Throws gs::InputError for a folder without usable runs, runs without block means, or a
/// setting beyond what the study holds.
ConvergenceStudy analyse_convergence(const std::string& dir, const AnalysisOptions& o,
                                     std::ostream* log = nullptr);

/// The steps and verdicts of c from its cells, blocks, seeds (ascending) and block_cycles:
/// called by analyse_convergence; public so that the rules can be tested on given cells.
void judge_convergence(ConvergenceStudy& c);

/// Writes convergence.csv, steps.csv and report.md into the output folder (DIR/convergence or
/// the options' out).
void write_convergence(ConvergenceStudy& c);

} // namespace gs::analysis
