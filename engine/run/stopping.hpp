// Sequential stopping of the averaging (scene `schedule.stop`, docs/scene-file.md; the rule and
// its measured error rate: docs/studies.md, "Stopping the averaging early"). One indicator: the
// mean displacement component (u_x or u_y, cm per snapshot interval) of the grains in a region
// of the field, folded about the box centre as the analysis folds its columns (u_x changes sign
// in the mirror). At the end of every block of the field (output.block_cycles), from
// averaged cycle min_cycles on, the block means b_1..b_K of the indicator give its mean m and
// standard error se = sd(b) / sqrt(K); the averaging ends when
//  - rule se:   se < schedule.stop.se, or
//  - rule sign: |m| / se > t_{K-1}(1 - alpha / (2 L)), L the number of looks between min_cycles
//    and averaged_cycles (Bonferroni over the looks with Student's t: a wrong sign, or any
//    decision at zero mean, has probability <= alpha for independent normal block means),
// and at averaged_cycles otherwise. Rule none (the default) does nothing: the loop is the fixed
// schedule's. The block means come from the field's public result(), so they are exactly the
// samples of the stored field.
#pragma once

#include <string>
#include <vector>

#include "engine/observe/field.hpp"
#include "engine/scene/scene.hpp"

namespace gs::engine {

// Attributes of /fields/displacement written when schedule.stop.rule is not none.
inline constexpr char kAveragingStop[] = "averaging_stop";           // why the averaging ended
inline constexpr char kAveragingCycles[] = "averaging_cycles";       // averaged cycles done
inline constexpr char kAveragingIndicator[] = "averaging_indicator"; // [m, se, blocks]
inline constexpr char kAveragingBlocks[] = "averaging_blocks";       // the block means

/// Bonferroni-t threshold of the sign rule: t_{dof}(1 - alpha / (2 looks)).
double sign_threshold(double alpha, int looks, int dof);

class AveragingStop {
  public:
    /// Region cells from the field's grid (set up already); thresholds from the scene.
    AveragingStop(const Scene& s, const DisplacementField& f);
    /// The rule alone, on block counts (for the error-rate tests): looks from min_blocks to
    /// max_blocks.
    AveragingStop(StopRule rule, double target_se, double alpha, int min_blocks, int max_blocks);
    bool enabled() const { return rule_ != StopRule::none; }

    /// After the snapshots of averaged cycle `cycles` (1-based): at a block end, take the
    /// block's mean; true when the rule says stop (reason() then says why).
    bool after_cycle(const DisplacementField& f, long cycles);

    const std::string& reason() const { return reason_; }
    double mean() const { return mean_; }
    double se() const { return se_; }
    long blocks() const { return static_cast<long>(blocks_.size()); }
    const std::vector<double>& block_means() const { return blocks_; }

    /// The decision on a series of block means as the rule makes it after its last block
    /// (exposed for the error-rate tests): true to stop; `why` filled.
    bool decide(const std::vector<double>& blocks, std::string& why);

  private:
    void set_thresholds();

    StopRule rule_ = StopRule::none;
    double target_se_ = 0, alpha_ = 0;
    int block_cycles_ = 1, min_blocks_ = 2, max_blocks_ = 2;
    std::vector<int> cells_;    // row-major cell index
    std::vector<double> signs_; // +1, or -1 for u_x in the mirror half
    bool ux_ = false;
    double sum_prev_ = 0, n_prev_ = 0;
    std::vector<double> blocks_;
    std::vector<double> thresholds_; // by block count (sign rule)
    double mean_ = 0, se_ = 0;
    std::string reason_;
};

} // namespace gs::engine
