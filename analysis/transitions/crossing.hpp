// Transition location in log gamma_n (docs/model.md §5.3): the seed-mean indicator curve over the
// gamma_n grid, the change of sign between neighbouring grid values located by linear
// interpolation in log gamma_n, and a bootstrap over seeds (seeds resampled with replacement at
// every gamma_n, the crossing located again) for the median and the 16-84 % interval; the grid
// half-spacing at the crossing is reported and added in quadrature for the total interval. A
// curve that never changes sign gives "absent in [min, max]": no crossing is ever forced.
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
Crossing locate_crossing(const std::vector<double>& log_gamma, const std::vector<double>& value,
                         PresentWhen when);

struct BootstrapSpec {
    int count = 1000;
    std::uint64_t seed = 1;
};

/// One located (or absent) transition, as written to transitions.json.
struct Transition {
    std::string name;                      // e.g. "surface rolls appear (gamma_1)"
    std::string key;                       // e.g. "gamma_1_columns"
    std::string indicator;                 // e.g. "S"
    std::string method;                    // a one-line description
    std::string status;                    // "located", "absent", "insufficient data"
    double paper = 0;                      // the paper's value (2000 or 200)
    double range_min = 0, range_max = 0;   // gamma_n range studied
    double estimate = 0;                   // crossing of the seed-mean curve (NaN if absent)
    double median = 0, q16 = 0, q84 = 0;   // bootstrap (NaN without located resamples)
    double total_lo = 0, total_hi = 0;     // bootstrap and grid half-spacing in quadrature
    double half_spacing_log = 0;           // ln units, at the bracket
    double bracket_lo = 0, bracket_hi = 0; // gamma_n of the bracketing grid points
    double located_fraction = 0;           // of bootstrap resamples
    int sign_changes = 0;
    bool present_below = false;
    int bootstrap_count = 0;
    std::uint64_t bootstrap_seed = 0;
    std::vector<std::string> runs; // runs used
    std::string note;
    std::vector<std::string> warnings; // what may make the result misleading (report, json)
};

/// Locates the transition of the seed-mean curve and bootstraps it. Fewer than two grid values
/// with data give status "insufficient data".
Transition find_transition(const std::vector<SeriesPoint>& points, PresentWhen when,
                           const BootstrapSpec& boot);

/// Appends to t.warnings (a located transition only) what may make it misleading: located between
/// the two lowest or the two highest grid values, a total interval beyond the grid, a bracketing
/// grid value with fewer than three seeds, a bracketing seed mean within one standard error
/// (sd / sqrt(n)) of zero. `points` are the series t was located on.
void add_transition_warnings(Transition& t, const std::vector<SeriesPoint>& points);

/// Mean and standard error (sd / sqrt(n), NaN for n < 2) of the values.
std::pair<double, double> mean_and_se(const std::vector<double>& v);

} // namespace gs::analysis
