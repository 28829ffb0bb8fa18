// A smooth step fitted to a continuous order parameter against ln gamma_n (docs/analysis.md,
// "Transitions of the seed-pooled flow"): y(x) = m + d tanh((x - x0) / w), x = ln gamma_n, by
// weighted least squares (GSL's trust-region Levenberg-Marquardt) with weights 1 / se^2. The
// step's centre x0 is where the order parameter is half-way between its two plateaus m - d
// (x -> -inf, weak damping) and m + d (x -> +inf, strong damping); the points where the step
// has covered a fraction f of its rise lie at x0 + w atanh(2 f - 1). Intervals by a parametric
// Monte Carlo: every point redrawn from N(y_i, (s se_i)^2) and the step refitted, with s the
// Birge ratio sqrt(chi^2 / dof) when it exceeds 1 (errors scaled to the scatter the fit sees).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs::analysis {

/// One grid value: x = ln gamma_n, the order parameter y and its standard error se (> 0).
struct CurvePoint {
    double x = 0;
    double y = 0;
    double se = 0;
};

struct StepFitSpec {
    int draws = 1000;            // Monte Carlo refits for the intervals
    std::uint64_t seed = 1;      // of the Monte Carlo draws
    double confidence = 0.95;    // central interval of every parameter
    double onset_fraction = 0.1; // the onset points: the step's 10 % and 90 % of its rise
};

/// An estimate with its central interval.
struct Estimate {
    double value = 0;
    double lo = 0, hi = 0;
};

struct StepFit {
    bool ok = false; // the fit converged (else note says why)
    std::string note;
    Estimate centre;     // x0, ln gamma_n
    Estimate width;      // w > 0, ln gamma_n
    Estimate low;        // plateau at weak damping (x -> -inf): m - d
    Estimate high;       // plateau at strong damping (x -> +inf): m + d
    Estimate onset_low;  // x0 + w atanh(2 f - 1): fraction f of the rise from the low side
    Estimate onset_high; // x0 + w atanh(1 - 2 f)
    Estimate zero;       // where the step crosses 0 (NaN value if it does not)
    double chi2 = 0;     // weighted residual sum of squares
    int dof = 0;         // points - 4
    double birge = 1;    // max(1, sqrt(chi2 / dof)): the scale applied to the errors
    int failed_draws = 0;
    /// The centre's interval lies inside the data's x range (the step is resolved by the grid).
    bool centre_inside = false;
    /// Of the converged Monte Carlo refits, the fraction whose centre (zero crossing) lies
    /// inside the data's x range: how often a redrawn grid locates the step (the analogue of a
    /// bootstrap's located fraction).
    double centre_in_grid = 0, zero_in_grid = 0;
    double x_min = 0, x_max = 0;
};

/// The points with a finite x, y and se > 0, sorted by x (what the fits use).
std::vector<CurvePoint> usable_points(const std::vector<CurvePoint>& points);

/// The q-quantile of v by linear interpolation between order statistics (NaN for an empty v).
double sample_quantile(std::vector<double> v, double q);

/// The step model at x.
double step_value(double m, double d, double x0, double w, double x);

/// Fits the step; needs at least 5 points with finite y and se > 0 (others are ignored).
StepFit fit_step(const std::vector<CurvePoint>& points, const StepFitSpec& spec = {});

} // namespace gs::analysis
