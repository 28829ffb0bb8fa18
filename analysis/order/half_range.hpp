// A model-free reading of where an order parameter changes (docs/analysis.md, "Transitions of the
// seed-pooled flow"): the x = ln gamma_n at which the curve through the grid points, linear in x
// between neighbouring points, crosses the level half-way between its largest and smallest point.
// No step shape is assumed, so a curve the tanh step misfits (its Birge ratio above 1) is read
// without the misfit entering the interval. The interval: the points redrawn from N(y, se^2) and
// the reading repeated; a draw whose curve crosses its level more than once (noise at the
// level) does not locate it.
#pragma once

#include <vector>

#include "analysis/order/step_fit.hpp"

namespace gs::analysis {

struct HalfRange {
    bool ok = false;    // at least 3 usable points
    std::string note;   // why not, or how many crossings the data have
    Estimate crossing;  // ln gamma_n; value NaN when the data do not cross their level once
    double level = 0;   // (max y + min y) / 2 of the data
    double located = 0; // share of the draws that cross their level exactly once
    double x_min = 0, x_max = 0;
};

/// The crossing of the half-way level (points sorted by x internally; points with a non-finite y
/// or se <= 0 are ignored). spec.draws, spec.seed and spec.confidence as for the step fit.
HalfRange fit_half_range(const std::vector<CurvePoint>& points, const StepFitSpec& spec = {});

} // namespace gs::analysis
