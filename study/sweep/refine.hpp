// Refinement of a boundary along one sweep axis (sweep.hpp `Refine`, docs/studies.md "Refining a
// boundary"): the named responses that classify a parameter point from its runs, and the
// bisection planner. The study layer does not read run files' physics itself: the `study`
// binary registers the responses (study/cli/responses.cpp, from the analysis), tests register
// their own. What is planned depends only on the points and their classes, so it is replayed
// from the results folder on every `study run`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "study/sweep/sweep.hpp"

namespace gs::study {

/// A response for `refine: {response: NAME}`: the class of one parameter point ("+", "-", a
/// regime name, ...) from the complete run files of its replicas (at least one), or "" when it
/// cannot be decided (the point is then left out of the brackets). Neighbours whose classes
/// differ bracket the boundary. May throw gs::InputError (a run file it cannot read).
struct RefineResponse {
    std::string name;
    std::string description; // one line, for messages and the docs
    std::function<std::string(const std::vector<std::string>& run_files, const Sweep& sweep)>
        classify;
    /// Optional, for `refine.replicas`: true when the point's class is decided beyond seed noise
    /// (a signed indicator: its seed mean's t-test). Without it every bracket end counts as
    /// undecided, so every end is topped up.
    std::function<bool(const std::vector<std::string>& run_files, const Sweep& sweep)> decided;
};

/// Adds (or replaces) a response by name.
void register_response(RefineResponse r);
/// The response of that name, or nullptr.
const RefineResponse* find_response(const std::string& name);
/// Registered names, sorted.
std::vector<std::string> response_names();

/// "+" if mean > 0, "-" if mean < 0, "0" if it is 0, "" if it is not finite: the class of a
/// signed indicator's seed mean, the quantity whose sign change the analysis locates.
std::string sign_class(double mean);

/// One point of a refined axis: index `index` of the grid with (count - 1) 2^depth + 1 points
/// over the axis's [first, last] (depth 0: the sweep's own grid); stored with the smallest depth
/// (an odd index unless depth is 0), so equal points compare equal.
struct GridPoint {
    std::uint64_t index = 0;
    int depth = 0;
    bool operator==(const GridPoint&) const = default;
};

/// Largest depth a point may have: 2^40 subintervals of each grid interval.
inline constexpr int kMaxRefineDepth = 40;

/// The point's position in [0, 1] along the axis (0: first, 1: last).
double grid_position(const GridPoint& p, std::size_t count);
/// The point's value (sweep.hpp grid_value over the finer grid).
double grid_point_value(const Axis& axis, std::size_t count, const GridPoint& p);
/// The midpoint of two points (normalised), one depth below the finer of the two.
GridPoint grid_midpoint(const GridPoint& a, const GridPoint& b);
/// The width of the bracket [a, b] in the refinement's units: |ln(b/a)| for logspace, |b - a|
/// for linspace (values of the points).
double bracket_width(const Axis& axis, std::size_t count, const GridPoint& a, const GridPoint& b);

/// A point with its class ("" undecided; points not yet run are not passed to the planner).
struct ClassedPoint {
    GridPoint at;
    std::string cls;
};

/// A bracket to bisect: two neighbouring decided points of different classes.
struct Bracket {
    GridPoint lo, hi; // lo before hi along the axis
    double width = 0;
};

/// The next round: the brackets wider than `width` between neighbouring decided points whose
/// classes differ (points in axis order; undecided points are skipped), bisected widest first
/// (ties in axis order) while `runs_so_far + replicas x (points added)` stays <= max_runs.
/// `open` receives every bracket that is too wide (bisected or not), `kept_out` how many of
/// them the budget left out, `stuck` how many have an undecided point at their midpoint
/// already (not bisected again). Empty result with kept_out 0: converged (or stuck); with
/// kept_out > 0: the budget is spent.
struct RoundPlan {
    std::vector<GridPoint> add; // in axis order
    std::vector<Bracket> open;  // too wide, in axis order
    std::vector<Bracket> all;   // every bracket of differing classes, in axis order
    std::size_t kept_out = 0;
    std::size_t stuck = 0;
};
RoundPlan plan_round(const Axis& axis, std::size_t count, std::vector<ClassedPoint> points,
                     double width, std::size_t runs_so_far, int replicas, std::size_t max_runs);

/// A bracket end as the top-up sees it: its replicas so far and whether its class is decided.
struct EndState {
    GridPoint at;
    int replicas = 0;
    bool decided = false;
};

/// The top-up (`refine.replicas`), once bisection has nothing to add: the ends of `brackets`
/// with fewer than `target` replicas and an undecided class, brackets widest first (ties in
/// axis order, lo before hi), each topped up to `target` while `runs_so_far` plus the added
/// replicas stays <= max_runs. `ends` holds the state of every end (others are ignored).
struct TopUpPlan {
    std::vector<GridPoint> add; // in axis order
    std::size_t runs = 0;       // replicas added in all
    std::size_t kept_out = 0;   // ends the budget left out
};
TopUpPlan plan_topup(const std::vector<Bracket>& brackets, const std::vector<EndState>& ends,
                     int target, std::size_t runs_so_far, std::size_t max_runs);

} // namespace gs::study
