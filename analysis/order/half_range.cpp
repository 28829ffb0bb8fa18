// The half-way crossing of a curve and its Monte Carlo interval (see half_range.hpp).
#include "analysis/order/half_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace gs::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The crossing of (max + min) / 2 by the piecewise-linear curve (x ascending), or NaN unless it
/// crosses exactly once; `level` receives the level.
double crossing_of(const std::vector<double>& x, const std::vector<double>& y, double* level) {
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    const double l = 0.5 * (*lo + *hi);
    if (level) *level = l;
    double at = kNaN;
    int count = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const double a = y[i] - l, b = y[i + 1] - l;
        if ((a < 0) == (b < 0)) continue; // no crossing (a point exactly on the level is >= 0)
        ++count;
        at = x[i] + (x[i + 1] - x[i]) * a / (a - b);
    }
    return count == 1 ? at : kNaN;
}

} // namespace

HalfRange fit_half_range(const std::vector<CurvePoint>& points, const StepFitSpec& spec) {
    HalfRange r;
    const std::vector<CurvePoint> pts = usable_points(points);
    r.crossing = {kNaN, kNaN, kNaN};
    if (pts.size() < 3) {
        r.note = std::to_string(pts.size()) + " usable points; the half-way reading needs 3";
        return r;
    }
    r.ok = true;
    r.x_min = pts.front().x;
    r.x_max = pts.back().x;
    std::vector<double> x, y;
    for (const CurvePoint& p : pts) {
        x.push_back(p.x);
        y.push_back(p.y);
    }
    r.crossing.value = crossing_of(x, y, &r.level);
    std::mt19937_64 rng(spec.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<double> draws;
    std::vector<double> yd(y.size());
    for (int k = 0; k < spec.draws; ++k) {
        for (std::size_t i = 0; i < pts.size(); ++i)
            yd[i] = pts[i].y + pts[i].se * normal(rng);
        const double c = crossing_of(x, yd, nullptr);
        if (std::isfinite(c)) draws.push_back(c);
    }
    r.located = spec.draws > 0 ? static_cast<double>(draws.size()) / spec.draws : 0.0;
    const double tail = 0.5 * (1 - spec.confidence);
    r.crossing.lo = sample_quantile(draws, tail);
    r.crossing.hi = sample_quantile(draws, 1 - tail);
    if (!std::isfinite(r.crossing.value))
        r.note = "the points do not cross their half-way level " + std::to_string(r.level) +
                 " exactly once";
    return r;
}

} // namespace gs::analysis
