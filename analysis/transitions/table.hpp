// The transitions of the damping study as data (docs/analysis.md, "Transitions"): one row per
// transition, saying which per-run indicator it follows (a RunAnalysis accessor), which sign
// means the feature is present, where the feature is expected, how each grid value is decided
// (t-test, sign test, or the sign of the seed mean alone), the paper's value, the method text,
// which transition it is cross-checked against and where the figures mark it. The pipeline
// locates every row (bootstrap over seeds per grid value, crossing.hpp), and the tables, report,
// figures and the CI check iterate over the rows or name one by its key: a new transition, or a
// changed definition, is a change to this table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/flow/topology.hpp"
#include "analysis/options/options.hpp"
#include "analysis/order/step_fit.hpp"
#include "analysis/run/run_analysis.hpp"
#include "analysis/transitions/crossing.hpp"

namespace gs::analysis {

/// How a grid value's seeds decide presence (crossing.hpp, DecisionSpec).
enum class DecisionRule {
    sign_only, // the seed-mean curve's sign change alone (no significance; legacy)
    t_test,    // one-sided t-test of the seed mean at alpha = Phi(-significance)
    sign_test, // exact sign test of binary seed values at the same alpha
    step_fit,  // a smooth step fitted to a seed-pooled order parameter (analysis/order)
};

/// Which point of the fitted step is the transition (DecisionRule::step_fit).
enum class StepReading {
    centre,     // half-way between the two plateaus
    zero,       // where the step crosses zero (a signed order parameter such as Q)
    half_range, // no step: where the curve crosses half-way between its extreme points
};

/// Where the points of a step_fit row come from, one per grid value.
enum class SeriesSource {
    pooled_topology, // an order parameter of the grid value's seed-pooled topology, its error
    seed_mean,       // the seed mean of the row's per-run value, its error over the seeds
};

/// The series a step_fit row fits: pooled_topology reads value and se off the seed-pooled
/// topology (GammaGroup::topo); seed_mean averages the row's per-run value (TransitionSpec::value)
/// over the seeds of the grid value, its error the seeds' standard error sd / sqrt(n) scaled by
/// t_{0.8413, n-1} (a 68 % interval with the error's n - 1 degrees of freedom; NaN, so the point
/// is left out of the fit, with fewer than two seeds).
struct PooledSeries {
    double (*value)(const Topology&) = nullptr;
    double (*se)(const Topology&) = nullptr;
    StepReading reading = StepReading::centre;
    SeriesSource source = SeriesSource::pooled_topology;
};

/// The indicator panels of the figures (report/figures.cpp) on which a transition is marked:
/// surface, bulk (fig2_map, fig_indicators), wall (fig_indicators), order (every panel of
/// order_parameters, the seed-pooled flow's order parameters against gamma_n) and order_columns
/// (order_parameters' last panel: the step-fitted series of the rows marked there).
enum class Panel { none, surface, bulk, wall, order, order_columns };

struct FigureMark {
    Panel panel = Panel::none;
    int rank = 0; // order on its panel (0 first: the figures place labels by rank)
    const char* colour = "";
    const char* dash = ""; // gnuplot dash type
};

struct TransitionSpec {
    const char* key;                     // transitions.json key, e.g. "gamma_1_columns"
    const char* name;                    // e.g. "surface rolls appear (gamma_1)"
    const char* family;                  // how it is measured: "columns", "pattern", "topology"
    const char* indicator;               // its symbol, e.g. "S"
    double (*value)(const RunAnalysis&); // the per-run value whose seed mean crosses zero
    PresentWhen present;                 // which sign means the feature is present
    DecisionRule rule;
    Expect expect = Expect::either; // where the feature is expected (t_test, sign_test)
    const char* symbol = "gamma";   // the transition's symbol, e.g. "gamma_1" (bound texts)
    double paper = 0;               // the paper's value (0: not reported)
    /// The one-line method (options resolved; width: the container's).
    std::string (*method)(const AnalysisOptions& o, double width) = nullptr;
    /// Cross-checked against the transition `cross_check_with` (a key, "" for none), reported
    /// as `cross_check_label`: the partner as "columns", this one as "pattern".
    const char* cross_check_with = "";
    const char* cross_check_label = "";
    /// When this and the transition `above` (a key, "" for none) are both located, this one lies
    /// at the larger gamma_n (the paper's order, gamma_1 > gamma_2): the CI check asserts it.
    const char* above = "";
    FigureMark mark = {};
    /// DecisionRule::step_fit: the pooled order parameter the step is fitted to (value above is
    /// then the per-run value of the same quantity, for tables).
    PooledSeries pooled = {};
};

/// The error of the dominance Q = (G_s - G_b) / (G_s + G_b) from those of G_s and G_b (taken as
/// independent): dQ/dG_s = 2 G_b / (G_s + G_b)^2, dQ/dG_b = -2 G_s / (G_s + G_b)^2; NaN when
/// G_s + G_b is not positive. The error dominance_flow fits Q with, and order_parameters draws.
double dominance_se(const Topology& t);

/// Every transition, in the order of transitions.json.
const std::vector<TransitionSpec>& transition_specs();

/// The row with this key; throws std::invalid_argument naming it when there is none.
const TransitionSpec& transition_spec(std::string_view key);

/// The first row marked on `panel` (rank 0): the transition that panel is about, e.g. the wall
/// flow's on Panel::wall; nullptr when none is.
const TransitionSpec* first_marked(Panel panel);

/// The decision of a row under the options (alpha from o.significance).
DecisionSpec decision_of(const TransitionSpec& s, const AnalysisOptions& o);

/// Locates the transition of a row on its seed series (crossing.hpp find_transition with the
/// row's decision) and fills its key, name, indicator, method and paper value.
Transition locate_transition(const TransitionSpec& s, const std::vector<SeriesPoint>& points,
                             const BootstrapSpec& boot, const AnalysisOptions& o, double width);

/// The point of a step_fit row at one grid value (x = ln gamma_n): from the seed-pooled topology
/// `pooled` or, for SeriesSource::seed_mean, the seed mean and standard error of `run_values`
/// (the row's per-run value of each seed; non-finite ones left out).
CurvePoint series_point(const TransitionSpec& s, double gamma_n, const Topology& pooled,
                        const std::vector<double>& run_values);

/// Locates a step_fit row on the seed-pooled order parameter, one point per grid value (x =
/// ln gamma_n): the step's reading with its Monte Carlo 68 % interval (o.bootstrap draws from
/// o.bootstrap_seed); "located" only when that interval lies inside the grid.
Transition locate_pooled_transition(const TransitionSpec& s, const std::vector<CurvePoint>& curve,
                                    const AnalysisOptions& o, double width);

/// Column and pattern estimates of one transition compared.
struct CrossCheck {
    std::string transition; // the label, e.g. "gamma_1"
    bool agree = false;
    std::string note;
};

/// col (the partner, "columns") against pat (the cross-checked row, "pattern"): located both,
/// agree when their total intervals overlap; neither, when their statuses are the same.
CrossCheck cross_check(const std::string& label, const Transition& col, const Transition& pat);

} // namespace gs::analysis
