// The rounds of a refined sweep (sweep `refine:`, docs/studies.md "Refining a boundary"),
// replayed from its results folder: round 0 is the sweep's grid; once every run so far has
// finished, each point is classified by the named response (study/sweep/refine.hpp) and
// plan_round adds the midpoints of the brackets still too wide; when it has nothing to add and the
// block has `replicas`, a round tops the undecided bracket ends up to that many replicas
// (plan_topup), after which bisection goes on if a class changed; the replay stops at the first
// round with runs not finished, or when nothing is left to add. The runs are those of the
// sweep with the axis's values replaced by every point so far (in round order), so a point's
// scene, seed and id are those it has in the finer grid it belongs to, and every executor,
// shard, resume and the cache work on them as on any sweep. refine.csv records the rounds.
#pragma once

#include <string>
#include <vector>

#include "study/exec/store.hpp"
#include "study/sweep/refine.hpp"
#include "study/sweep/sweep.hpp"

namespace gs::study {

/// The rounds' file in a refined sweep's results folder (beside engine/io/layout.hpp's index.csv).
inline constexpr char kRefineCsv[] = "refine.csv";

struct RefinedPoint {
    GridPoint at;
    double value = 0;
    std::string text; // the axis value as the runs' scenes have it
    int round = 0;
    std::string cls; // "" until classified (or undecided)
    bool classified = false;
    std::size_t runs = 0, done = 0, failed = 0;
    int replicas = 0;     // replicas so far (the sweep's, or refine.replicas once topped up)
    int topup_round = -1; // the round that topped it up (-1: none)
};

struct RefineRounds {
    std::vector<RefinedPoint> points; // round order: the grid, then each round's additions
    int rounds = 1;                   // rounds so far, the last possibly still running
    /// "running" (the last round has runs not finished), "converged" (every bracket of
    /// differing classes is at most `width` wide), "budget" (the next round would exceed
    /// max_runs) or "stuck" (a too-wide bracket whose midpoint is undecided; nothing else to do).
    std::string state;
    std::string detail;            // one line: why, with the brackets
    std::vector<Bracket> brackets; // of the last plan (every bracket of differing classes)
    Expansion expansion;           // the runs of every point so far, round after round
    std::size_t topped_up = 0;     // points topped up so far
    bool finished() const { return state != "running"; }
};

/// Replays the refinement of `sweep` (which has a refine block) from the runs on disk under
/// `dir`. Throws InputError (a scene error at a point, or a response that cannot read a run).
RefineRounds replay_refinement(const Sweep& sweep, const ResultsDir& dir);

/// refine.csv's text: '#' lines (the block, the state), then one row per point in round order.
std::string refine_csv(const Sweep& sweep, const RefineRounds& r);

/// `study status`'s lines for a folder's refine.csv (empty if there is none).
std::vector<std::string> refine_status(const std::string& root);

} // namespace gs::study
