// A model-free reading of where an order parameter changes (docs/analysis.md, "Transitions of the
// seed-pooled flow"): the x = ln gamma_n at which a monotone curve through the grid points
// crosses the level half-way between its two ends. No step shape is assumed, so a curve the tanh
// step misfits (its Birge ratio above 1) is read without the misfit entering the interval; only
// monotonicity is. The curve is the centred isotonic regression of the points (weights 1/se^2):
// the pool-adjacent-violators fit in the direction that fits better, each pooled block put at
// its weighted mean x, linear between the blocks' centres, so the noise of a dense grid cannot
// make it cross the level more than once, and the ends pool the plateaus' points instead of
// taking the largest and smallest single point. The interval: the points redrawn from N(y, se^2)
// and the whole reading repeated (the direction kept). A curve whose ends differ by less than
// 3 standard errors of their blocks is flat: no reading.
#pragma once

#include <string>
#include <vector>

#include "analysis/order/step_fit.hpp"

namespace gs::analysis {

struct HalfRange {
    bool ok = false;        // at least 3 usable points
    std::string note;       // why not, or what the fit pooled
    Estimate crossing;      // ln gamma_n; value NaN when the fit is flat
    double level = 0;       // (first block's y + last block's y) / 2 of the data's fit
    double rise_z = 0;      // |last - first block| / its standard error
    bool increasing = true; // the fit's direction (in x)
    int blocks = 0;         // pooled blocks of the data's fit
    int raw_crossings = 0;  // times the plain interpolant of the points crosses the level
    double located = 0;     // share of the draws whose fit is not flat
    double x_min = 0, x_max = 0;
};

/// Centred isotonic regression of (x ascending, y, weight): the blocks' weighted mean x, their
/// weighted mean y (strictly monotone in the direction asked: ties pooled) and total weight.
struct IsoBlock {
    double x = 0, y = 0, w = 0;
};
std::vector<IsoBlock> centred_isotonic(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& w, bool increasing);

/// The crossing of the half-way level (points sorted by x internally; points with a non-finite y
/// or se <= 0 are ignored). spec.draws, spec.seed and spec.confidence as for the step fit.
HalfRange fit_half_range(const std::vector<CurvePoint>& points, const StepFitSpec& spec = {});

} // namespace gs::analysis
