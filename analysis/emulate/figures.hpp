// The standard history-matching pictures' data and gnuplot scripts (docs/calibration.md,
// "Figures"): per wave and level, the minimum-implausibility and optical-depth maps over the two
// factors that constrain most, from the very candidates the wave's NROY share is estimated on
// (so the maps' NROY share is the wave's); the NROY share per wave; the emulators' leave-one-out
// predictions against the runs. The data are CSV texts (the files behind the figures, checked by
// the tests); the scripts render them with gnuplot's pngcairo (analysis/plot/gnuplot.hpp).
#pragma once

#include <string>
#include <vector>

#include "analysis/emulate/history_match.hpp"

namespace gs::analysis {

/// Per factor, how much of its range the cut rules out whatever the other factors are: the mean
/// over `bins` equal slices of the factor's range of the smallest implausibility of the slice's
/// candidates (capped at 2 cut, so one far-off slice does not dominate; an empty slice counts
/// the cap). Larger: more constraining.
std::vector<double> constraint_scores(const std::vector<std::vector<double>>& candidates,
                                      const std::vector<double>& implausibility,
                                      const std::vector<CalibrationFactor>& factors, double cut,
                                      int bins = 10);

/// One wave's whole-box candidates of one level (nroy_candidates) judged once by the emulators
/// of waves 1..wave: each target's implausibility (HistoryMatch::target_implausibility, NaN
/// where none judges) and the largest (HistoryMatch::implausibility). The map, the target
/// compatibilities and a calibration's best candidate are all read from it.
struct JudgedCandidates {
    int wave = 0, level = 0;
    double cut = 3.0;
    std::vector<std::vector<double>> points;
    std::vector<std::vector<double>> target_implausibility; // [point][target]
    std::vector<double> implausibility;                     // [point]
};
JudgedCandidates judge_candidates(const HistoryMatch& hm,
                                  const std::vector<CalibrationFactor>& factors,
                                  const HistoryMatchSpec& spec, int wave, int level);

/// A 2D projection of one wave's judgement of one level's candidates.
struct ImplausibilityMap {
    int wave = 0, level = 0;
    std::size_t fx = 0, fy = 0; // the two most constraining factors (fy == fx for one factor)
    int nx = 0, ny = 0;         // cells (ny = 1 for one factor)
    /// Per cell, [ix * ny + iy]: the candidates in it, the smallest implausibility among them
    /// and the optical depth, the share of them with implausibility <= cut (NaN: no candidate).
    std::vector<int> count;
    std::vector<double> min_implausibility, depth;
    std::vector<double> scores;   // constraint_scores of every factor
    int candidates = 0, kept = 0; // all candidates, those with implausibility <= cut
};

/// The map of wave `wave` (1 ...) and `level` on nroy_candidates(factors, spec, wave, level),
/// judged by the emulators of waves 1..wave; kept / candidates is then the wave's
/// WaveReport::level_fraction. `bins` cells per side.
ImplausibilityMap implausibility_map(const HistoryMatch& hm,
                                     const std::vector<CalibrationFactor>& factors,
                                     const HistoryMatchSpec& spec, int wave, int level,
                                     int bins = 20);
ImplausibilityMap implausibility_map(const JudgedCandidates& judged,
                                     const std::vector<CalibrationFactor>& factors, int bins = 20);

/// The map as CSV: a comment line naming the wave, level and factors, a header row, one row per
/// cell: x, y (cell centres, emulator coordinates), candidates, min_implausibility,
/// optical_depth. labels: an axis label per factor (e.g. "ln material.gamma_s").
std::string map_csv(const ImplausibilityMap& m, const std::vector<CalibrationFactor>& factors,
                    const std::vector<std::string>& labels);

/// gnuplot script rendering `csv` (a map_csv file in the same folder) into `png`: the
/// minimum-implausibility map (capped at 2 cut, the cut's contour marked) beside the optical
/// depth.
std::string map_gnuplot(const ImplausibilityMap& m, const std::vector<CalibrationFactor>& factors,
                        const std::vector<std::string>& labels, double cut, const std::string& csv,
                        const std::string& png, const std::string& title);

/// The leave-one-out predictions of one wave's fitted emulators as CSV: one row per training
/// point: panel (1, 2, ... per level and target), level, target, point, run (the run value),
/// loo_mean, loo_sd (the emulator's), noise_sd, z, passed (1: the emulator cut the space).
/// level_names, target_names: for the columns.
std::string loo_csv(const HistoryMatch& hm, int wave, const std::vector<std::string>& level_names,
                    const std::vector<std::string>& target_names);

/// gnuplot script: emulator prediction against the run value (bars: +- 2 sd of the LOO
/// prediction with the run's noise) with the diagonal, one panel per fitted emulator of the wave.
std::string loo_gnuplot(const HistoryMatch& hm, int wave,
                        const std::vector<std::string>& level_names,
                        const std::vector<std::string>& target_names, const std::string& csv,
                        const std::string& png);

/// Which target rules out which part of one level's box at one wave, and which targets cannot be
/// met together: on the wave's whole-box candidates (nroy_candidates, as the map), each target's
/// implausibility by its validated emulators of waves 1..wave (HistoryMatch::
/// target_implausibility). A target no emulator judges keeps every candidate.
struct TargetCompatibility {
    int wave = 0, level = 0, candidates = 0;
    std::vector<bool> judged; // per target: some validated emulator of waves 1..wave judges it
    /// [a][b]: the share of candidates with I_a <= cut and I_b <= cut (a == b: target a alone).
    std::vector<std::vector<double>> kept;
    double kept_all = 0; // every target: the wave's NROY share of the level
    /// Per target: the share of the candidates ruled out whose largest implausibility is this
    /// target's (what stops them); the shares add up to 1 - kept_all.
    std::vector<double> stops;
};
TargetCompatibility target_compatibility(const HistoryMatch& hm,
                                         const std::vector<CalibrationFactor>& factors,
                                         const HistoryMatchSpec& spec, int wave, int level);
TargetCompatibility target_compatibility(const JudgedCandidates& judged);

/// The compatibilities of every level of a wave as CSV: one row per level and pair of targets
/// (a <= b; a == b the target alone): level, target_a, target_b, judged_a, judged_b, kept_a,
/// kept_b, kept_both, independent (kept_a kept_b: the pair's share if the two cut independently),
/// stops_a, kept_all. kept_both = 0 with kept_a, kept_b > 0: the two cannot be met together.
std::string compatibility_csv(const std::vector<TargetCompatibility>& levels,
                              const std::vector<std::string>& level_names,
                              const std::vector<std::string>& target_names);

/// The NROY share per wave as CSV (wave, nroy, then one column per level) and its script.
std::string nroy_csv(const HistoryMatch& hm, const std::vector<std::string>& level_names);
std::string nroy_gnuplot(const std::vector<std::string>& level_names, int waves,
                         const std::string& csv, const std::string& png);

} // namespace gs::analysis
