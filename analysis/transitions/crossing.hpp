// Transition location in log gamma_n (docs/model.md §5.3): the seed-mean indicator curve over the
// gamma_n grid, the change of sign between neighbouring grid values located by linear
// interpolation in log gamma_n, and a bootstrap over seeds (seeds resampled with replacement at
// every gamma_n, the crossing located again) for the median and the 16-84 % interval; the grid
// half-spacing at the crossing is reported and added in quadrature for the total interval.
// Two decisions (DecisionSpec::significance):
//   by significance (the column indicators): every grid value's seed mean is t-tested (seed
//   scatter sd / sqrt(n), n - 1 degrees of freedom) at the one-sided level alpha in both
//   directions, so the feature is significantly present, significantly absent or undetermined
//   there; the transition is "located" when the significant points are ordered as expected
//   (present on the expected side) and the crossing of the seed-mean curve between them has the
//   expected direction; "absent" (from the range) when the significant points all say the same
//   and the grid value at the far end is among them, with the side (e.g. "gamma_1 > 10000");
//   otherwise "undetermined", with a bound where the evidence gives one;
//   by sign only (legacy; the pattern's binary seed fractions, which 3 seeds can never make
//   significant): "absent" when the seed-mean curve never changes sign.
// The interval: the percentile bootstrap's 16-84 % (q16, q84, as before) and the expanded
// percentile interval (ci_lo, ci_hi): bootstrap quantiles at Phi(+-sqrt(n/(n-1)) t_{0.84, nu}),
// nu the Welch-Satterthwaite degrees of freedom of the crossing (linear in the two bracketing
// means), which corrects the plug-in variance and the t tail for few seeds (nominal 68 %; its
// coverage is tested on synthetic families).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gs::analysis {

/// Which sign of the indicator means the feature is present: surface rolls S > 0, bulk rolls
/// D < 0, a majority of seeds with a pattern cell (fraction - 1/2) > 0. Zero counts as absent.
enum class PresentWhen { positive, negative };

/// The seeds' indicator values at one gamma_n (NaN values are ignored).
struct SeriesPoint {
    double gamma_n = 0;
    std::vector<double> values;
    std::vector<std::string> runs;
};

struct Crossing {
    bool found = false;
    double log_gamma = 0;       // ln gamma_n at the crossing
    int sign_changes = 0;       // sign changes of the curve (more than 1: non-monotonic)
    int lo = -1, hi = -1;       // indices (ascending grid) of the bracketing points
    bool present_below = false; // the feature is present below the crossing
};

/// Crossing of a curve on an ascending log gamma_n grid. With several sign changes, the one
/// that best separates the grid into a present and an absent side (fewest points on the wrong
/// side) is taken; ties go to the middle one.
/// want_present_below: 1 only crossings with the feature present below, 0 only present above,
/// -1 either.
Crossing locate_crossing(const std::vector<double>& log_gamma, const std::vector<double>& value,
                         PresentWhen when, int want_present_below = -1);

/// Where the feature is expected: present below the transition (surface rolls appear as gamma_n
/// falls), above it (bulk rolls vanish as gamma_n falls), or either (no expectation: wall flow).
enum class Expect { either, present_below, present_above };

struct DecisionSpec {
    bool significance = true; // false: the legacy sign-only decision
    double alpha = 0.02275;   // one-sided level per grid value (Phi(-2))
    Expect expect = Expect::either;
    std::string symbol = "gamma"; // for the bound text, e.g. "gamma_1"
    /// Binary seed values (a presence fraction: each seed +1/2 present, -1/2 absent, 0 a run whose
    /// classifier could not decide): an exact sign test per grid value (k of n seeds towards
    /// "present" against Binomial(n, 1/2), the undetermined runs in n, so counted against either
    /// decision) instead of the t-test, whose standard error is 0 whenever the seeds agree.
    bool sign_test = false;
    /// How the grid values are decided together (the sign test's and the t-test's alike):
    /// Holm's step-down rule over the 2m one-sided tests (both directions at each of the m grid
    /// values) at family-wise rate alpha, or each value alone at alpha (per_value: P(some false
    /// decision) = 1 - (1 - 2 alpha)^m over a null grid of exact tests, 0.43 for m = 12).
    enum class GridControl { per_value, holm };
    GridControl grid_control = GridControl::holm;
};

/// A grid value's seed test.
struct PointTest {
    double gamma_n = 0;
    int n = 0;               // seeds with a value
    double mean = 0, se = 0; // seed mean and sd / sqrt(n) (NaN for n < 2)
    double t = 0;            // mean / se, signed so that > 0 is towards "present"
    double p_present = 0;    // one-sided P(T >= t), t distribution with n - 1 dof (or sign test)
    double p_absent = 0;     // one-sided P(T <= t)
    std::string state;       // "present", "absent", "undetermined"
};

struct BootstrapSpec {
    int count = 1000;
    std::uint64_t seed = 1;
};

/// One located (or absent) transition, as written to transitions.json.
struct Transition {
    std::string name;                    // e.g. "surface rolls appear (gamma_1)"
    std::string key;                     // e.g. "gamma_1_columns"
    std::string indicator;               // e.g. "S"
    std::string method;                  // a one-line description
    std::string status;                  // "located", "absent", "undetermined", "insufficient data"
    double paper = 0;                    // the paper's value (2000 or 200)
    double range_min = 0, range_max = 0; // gamma_n range studied
    double estimate = 0;                 // crossing of the seed-mean curve (NaN if absent)
    double median = 0, q16 = 0, q84 = 0; // bootstrap (NaN without located resamples)
    double total_lo = 0, total_hi = 0;   // bootstrap and grid half-spacing in quadrature
    double half_spacing_log = 0;         // ln units, at the bracket
    double bracket_lo = 0, bracket_hi = 0; // gamma_n of the bracketing grid points
    double located_fraction = 0;           // of bootstrap resamples
    double unlocated_fraction = 0;         // resamples without a crossing (of the direction)
    double ci_lo = 0, ci_hi = 0;           // expanded percentile interval (nominal 68 %)
    double ci_dof = 0;                     // its Welch-Satterthwaite degrees of freedom
    int sign_changes = 0;
    std::string decision; // "significance (t-test per grid value, alpha ...)" or "sign only"
    std::string expected; // "present below", "present above", "either"
    std::string side;     // absent: "above" or "below" the range (or "" when unknown)
    std::string bound;    // what the evidence bounds, e.g. "gamma_1 > 10000"
    std::string evidence; // the significant points, one line
    std::vector<PointTest> tests; // per grid value (ascending gamma_n)
    int min_seeds = 0, max_seeds = 0;
    /// With the sign test: the fewest seeds that can decide a grid value, all agreeing (the
    /// smallest n with 2^-n below the first level the rule applies: alpha / (2m) under Holm over
    /// m grid values, alpha per value; 0 without the sign test).
    int sign_test_min_seeds = 0;
    bool present_below = false;
    int bootstrap_count = 0;
    std::uint64_t bootstrap_seed = 0;
    std::vector<std::string> runs; // runs used
    std::string note;
    std::vector<std::string> warnings; // what may make the result misleading (report, json)
};

/// Locates the transition of the seed-mean curve and bootstraps it. Fewer than two grid values
/// with data give status "insufficient data". The three-argument form decides by sign only.
Transition find_transition(const std::vector<SeriesPoint>& points, PresentWhen when,
                           const BootstrapSpec& boot);
Transition find_transition(const std::vector<SeriesPoint>& points, PresentWhen when,
                           const BootstrapSpec& boot, const DecisionSpec& decision);

/// The seed test of one grid value (values: the seeds'): a one-sided t-test of the seed mean, or
/// with sign_test the exact sign test (p_present = P(X >= k), p_absent = P(X >= a) for X ~
/// Binomial(n, 1/2), k the seeds towards "present", a those towards "absent", n all seeds with a
/// value: a zero, an undetermined run, counts against both; t is NaN). state at alpha alone.
PointTest point_test(double gamma_n, const std::vector<double>& values, PresentWhen when,
                     double alpha, bool sign_test = false);

/// The grid's states under Holm's rule: the 2m one-sided p-values (p_present, p_absent of every
/// test) stepped down at family-wise rate alpha (analysis/order/family.hpp holm); a value is
/// "present" ("absent") when its p_present (p_absent) is rejected, otherwise "undetermined".
/// P(some grid value decided wrongly) <= alpha for any dependence between the grid values.
void control_grid(std::vector<PointTest>& tests, double alpha);

/// Quantile of Student's t distribution with nu degrees of freedom (nu = inf: normal).
double t_quantile(double p, double nu);

/// Distinct bootstrap resamples of n values (multisets of size n): C(2n - 1, n).
double distinct_resamples(int n);

/// Appends to t.warnings (a located transition only) what may make it misleading: located between
/// the two lowest or the two highest grid values, a total interval beyond the grid, a bracketing
/// grid value with fewer than three seeds, a bracketing seed mean within one standard error
/// (sd / sqrt(n)) of zero; for every decision by significance, grid values with fewer than six
/// seeds (the claim rests on the seed scatter). `points` are the series t was located on.
void add_transition_warnings(Transition& t, const std::vector<SeriesPoint>& points);

/// Mean and standard error (sd / sqrt(n), NaN for n < 2) of the values.
std::pair<double, double> mean_and_se(const std::vector<double>& v);

} // namespace gs::analysis
