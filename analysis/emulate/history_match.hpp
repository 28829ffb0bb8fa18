// History matching in waves (docs/calibration.md): each wave runs a space-filling design inside
// the part of the factor space not yet ruled out, fits one emulator per target response (and per
// level of the categorical factor: separate emulators per level), validates each by leave-one-out
// and rules out the points whose implausibility
//   I(x) = |z - E[f(x)]| / sqrt(Var_emulator(x) + Var_observation + Var_discrepancy)
// exceeds the cut (3: by Pukelsheim's three-sigma rule a unimodal error exceeds 3 sd with
// probability <= 5 %) for any target, using only emulators that passed their validation. The
// space still "not ruled out yet" after every wave (NROY) is tracked as the share of fresh
// quasi-random candidates over the whole box that pass every wave's cut. The loop stops when the
// NROY share is empty, stops shrinking, no emulator can cut, or the waves run out.
// The simulator is a callable so that the same loop drives engine runs (a calibration study) and
// the analytic test functions that verify it; it is called once per wave, outside any time loop.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/emulate/emulator.hpp"

namespace gs::analysis {

/// A continuous factor in the emulator's coordinates (a log-uniform factor enters as its log).
/// An integer factor (lo, hi integers) is emulated as continuous over [lo, hi]; its candidates,
/// hence its design points, are integers, each equally likely.
struct CalibrationFactor {
    std::string name;
    double lo = 0, hi = 1;
    bool integer = false;
};

/// An observed value of one response with its observation and model-discrepancy variances; or
/// (crossing) a transition: the response r(x, ln gamma_n) crosses the level `value` at
/// ln_gamma, that location observed with sd ln_sd. A crossing target's emulator has ln gamma_n
/// as its last input, trained on the responses at HistoryMatchSpec::ln_gamma_grid; its
/// implausibility is the delta method's (crossing_implausibility).
struct CalibrationTarget {
    std::string response;
    double value = 0;
    double obs_var = 0; // point targets (response units squared)
    double discrepancy_var = 0;
    bool crossing = false;
    double ln_gamma = 0, ln_sd = 0; // crossing targets
};

/// The simulator's answer at one point: per target response, the mean and its sampling variance
/// (a crossing target's entries are not read); per crossing target, its response's mean and
/// sampling variance at each ln gamma_n of the grid ([target][grid]; empty for point targets).
/// A NaN mean marks an entry not measured (its runs failed): the emulators train on the point's
/// other entries, and a target none of whose entries were measured does not see the point.
struct SimulatorOutput {
    std::vector<double> mean, var;
    bool ok = true; // false: every run failed (the point is reported, not emulated)
    std::vector<std::vector<double>> curve_mean{}, curve_var{};
};

/// Step of the central difference for the slope d E[r] / d ln gamma_n of a crossing target's
/// emulated mean: 0.05 in ln gamma_n (5 % in gamma_n), a fifth of the paper's reading error
/// (0.26) and well inside the grid's spacing, so the slope is the local one; the emulator's mean
/// is smooth (Matern 5/2: twice differentiable), the difference's error (h^2 / 6) r_3 (r_3 the
/// third derivative) negligible next to the slope.
inline constexpr double kCrossingSlopeStep = 0.05;

/// The delta method's terms of a crossing target at factor point x: the emulated mean and
/// variance at (x, ln gamma*), the slope of the mean there, and
///   I = |mean - level| / sqrt(var + (slope ln_sd)^2 + discrepancy_var).
struct CrossingTerms {
    double mean = 0, var = 0, slope = 0, implausibility = 0;
};
CrossingTerms crossing_implausibility(const Emulator& em, const std::vector<double>& x,
                                      const CalibrationTarget& target);

/// Runs the points (one categorical level, continuous coordinates) and returns their outputs.
using Simulator = std::function<std::vector<SimulatorOutput>(
    int level, const std::vector<std::vector<double>>& points)>;

struct HistoryMatchSpec {
    int levels = 1;           // levels of the categorical factor
    int first_wave_runs = 40; // runs per level in wave 1
    int runs_per_wave = 30;   // runs per level still alive in later waves
    int candidates = 20000;   // quasi-random candidates per level per wave
    double cut = 3.0;         // implausibility cut
    int max_waves = 6;
    double min_shrink = 0.8; // stop when a wave keeps more than this share of the NROY space
    std::uint64_t seed = 1;  // of the candidates' random shift
    EmulatorSpec emulator;
    /// ln gamma_n of the grid the crossing targets' responses are given on (ascending; >= 2
    /// values when there is a crossing target).
    std::vector<double> ln_gamma_grid;
};

struct WaveReport {
    int wave = 0;                       // 1, 2, ...
    int runs = 0;                       // runs made in this wave (all levels)
    int failed_runs = 0;                // of which failed
    std::vector<double> level_fraction; // NROY share of each level's box after the wave
    double fraction = 0;                // NROY share of the whole space (levels pooled)
    std::vector<std::vector<LooDiagnostics>> validation; // [level][target]
    std::vector<std::vector<bool>> used; // [level][target]: passed, so it cut the space
    std::string stop;                    // why the loop stopped after this wave (or empty)
};

/// The largest of per-target implausibilities, NaN (not judged) skipped; 0 when none is judged.
double largest_implausibility(const std::vector<double>& per_target);

/// The waves' emulators and reports, and every run made.
class HistoryMatch {
  public:
    std::vector<WaveReport> waves;
    struct Run {
        int wave = 0, level = 0;
        std::vector<double> x;
        SimulatorOutput out;
    };
    std::vector<Run> runs;

    /// Largest implausibility over the targets of the emulators of waves 1..upto (all waves
    /// when upto <= 0) that passed their validation; 0 when none can judge the point.
    double implausibility(int level, const std::vector<double>& x, int upto = 0) const;
    /// Per target, the largest implausibility of that target's validated emulators of waves
    /// 1..upto (all waves when upto <= 0); NaN where none of them judges the point.
    /// implausibility() is the largest of these (0 when all are NaN).
    std::vector<double> target_implausibility(int level, const std::vector<double>& x,
                                              int upto = 0) const;
    /// Target t's response at x as the latest validated emulator of waves 1..upto (all when
    /// upto <= 0) predicts it (a crossing target's at its ln gamma_n): mean and variance;
    /// nullopt where no validated emulator of the target exists.
    std::optional<Prediction> target_prediction(int level, const std::vector<double>& x,
                                                std::size_t t, int upto = 0) const;
    bool non_implausible(int level, const std::vector<double>& x, int upto = 0) const;

    /// Emulators of a wave: [level][target], null where none was fitted or it failed.
    struct WaveEmulators {
        std::vector<std::vector<std::shared_ptr<const Emulator>>> em;
    };
    std::vector<WaveEmulators> emulators;
    std::vector<CalibrationTarget> targets;
    double cut = 3.0;
};

/// Runs the waves. Throws gs::InputError for an empty factor list, a target list that does not
/// match the simulator's outputs, a spec with non-positive sizes, or a crossing target without
/// a grid of at least two ln gamma_n around its ln_gamma.
HistoryMatch history_match(const std::vector<CalibrationFactor>& factors,
                           const std::vector<CalibrationTarget>& targets,
                           const Simulator& simulator, const HistoryMatchSpec& spec);

/// Quasi-random points (Sobol, GSL) over the box, with a random shift modulo 1 (Cranley-Patterson)
/// drawn from seed so that waves draw fresh candidates. An integer factor's coordinate t in
/// [0, 1) is mapped to lo + floor(t (hi - lo + 1)): each of its integers takes an equal share.
std::vector<std::vector<double>> sobol_points(const std::vector<CalibrationFactor>& factors,
                                              int count, std::uint64_t seed);

/// The candidates on which wave `wave` (1, 2, ...) estimates a level's NROY share (the same
/// points history_match uses: WaveReport::level_fraction is the share of them with
/// implausibility <= cut by the emulators of waves 1..wave).
std::vector<std::vector<double>> nroy_candidates(const std::vector<CalibrationFactor>& factors,
                                                 const HistoryMatchSpec& spec, int wave, int level);

/// Greedy maximin subset: `count` of the points, each the farthest (in box-scaled distance) from
/// those already chosen and from `existing`.
std::vector<std::vector<double>> maximin_subset(const std::vector<std::vector<double>>& points,
                                                const std::vector<std::vector<double>>& existing,
                                                const std::vector<CalibrationFactor>& factors,
                                                int count);

} // namespace gs::analysis
