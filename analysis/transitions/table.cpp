// The table of transitions (see table.hpp).
#include "analysis/transitions/table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/flow/indicators.hpp"
#include "analysis/order/half_range.hpp"
#include "analysis/output/files.hpp"

namespace gs::analysis {

namespace {

using A = RunAnalysis;
using O = AnalysisOptions;

std::string pooled_method(const char* what, const char* reading) {
    return std::string("pooled flow: ") + what +
           " of the seed-pooled field per grid value with its error; a step m + d tanh((x - x0) "
           "/ w) fitted in x = ln gamma_n by weighted least squares; the transition is the "
           "step's " +
           reading +
           ", its 68 % interval from refits to the points redrawn within "
           "their errors (scaled by the Birge ratio when the fit's chi^2/dof exceeds 1)";
}

std::string column_fit_method(const std::string& what, const char* reading) {
    return "columns, the paper's reading as a step fit: " + what +
           "; its seed mean per grid value with the seeds' standard error sd / sqrt(n) scaled by "
           "t_{0.84, n - 1} (a 68 % interval of the mean); a step m + d tanh((x - x0) / w) fitted "
           "in x = ln gamma_n by weighted least squares; the transition is the step's " +
           reading +
           ", its 68 % interval from refits to the points redrawn within their errors (scaled "
           "by the Birge ratio when the fit's chi^2/dof exceeds 1)";
}

/// +1/2 present, -1/2 absent, 0 undetermined (counted against either decision, crossing.hpp).
double presence_value(const std::string& p) {
    return p == "present" ? 0.5 : (p == "absent" ? -0.5 : 0.0);
}

} // namespace

double dominance_se(const Topology& t) {
    const double s = t.gamma_surface, b = t.gamma_bulk, n = s + b;
    if (!(n > 0)) return std::numeric_limits<double>::quiet_NaN();
    return 2 * std::hypot(b * t.gamma_surface_se, s * t.gamma_bulk_se) / (n * n);
}

const std::vector<TransitionSpec>& transition_specs() {
    static const std::vector<TransitionSpec> t = {
        {.key = "gamma_1_columns",
         .name = "surface rolls appear (gamma_1)",
         .family = "columns",
         .indicator = "S",
         .value = [](const A& a) { return a.ind.S; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::t_test,
         .expect = Expect::present_below,
         .symbol = "gamma_1",
         .paper = 2000,
         .method =
             [](const O& o, double width) {
                 return "columns: S = mean u_x over the top " + format_g(o.surface_band, 8) +
                        " cm at x = " + format_g(o.surface_x, 8) +
                        " (and mirrored x = " + format_g(width - o.surface_x, 8) +
                        "); sign change of the seed mean (present: S > 0), linear in ln gamma_n";
             },
         .above = "gamma_2_columns",
         .mark = {Panel::surface, 0, "red", "2"}},
        {.key = "gamma_2_columns",
         .name = "bulk rolls disappear (gamma_2)",
         .family = "columns",
         .indicator = "D_ho",
         .value = [](const A& a) { return a.ind.D_ho; },
         .present = PresentWhen::negative,
         .rule = DecisionRule::t_test,
         .expect = Expect::present_above,
         .symbol = "gamma_2",
         .paper = 200,
         .method =
             [](const O& o, double width) {
                 return "columns: D_ho = (1/H) int u_y dy over the downward region of (" +
                        format_g(o.bottom, 8) + ", h - " + format_g(o.surface_band, 8) +
                        ") at x = " + format_g(o.bulk_x, 8) +
                        " (and mirrored x = " + format_g(width - o.bulk_x, 8) +
                        "), the region chosen on the mirror column (cross-fitted); sign change "
                        "of the seed mean (present: D_ho < 0), linear in ln gamma_n";
             },
         .mark = {Panel::bulk, 0, "red", "2"}},
        // The pattern's binary seed values (3 seeds can never make them significant): the sign
        // of the seed mean alone.
        {.key = "gamma_1_pattern",
         .name = "surface rolls appear (gamma_1)",
         .family = "pattern",
         .indicator = "P_cw",
         .value = [](const A& a) { return a.pattern.cw ? 0.5 : -0.5; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::sign_only,
         .symbol = "gamma_1",
         .paper = 2000,
         .method =
             [](const O&, double) {
                 return std::string(
                     "pattern: fraction of seeds whose folded stream function psi = int j_x dy "
                     "has a significant clockwise cell, minus 1/2; crossing linear in ln "
                     "gamma_n");
             },
         .cross_check_with = "gamma_1_columns",
         .cross_check_label = "gamma_1",
         .above = "gamma_2_pattern",
         .mark = {Panel::surface, 1, "blue", "3"}},
        {.key = "gamma_2_pattern",
         .name = "bulk rolls disappear (gamma_2)",
         .family = "pattern",
         .indicator = "P_ccw",
         .value = [](const A& a) { return a.pattern.ccw ? 0.5 : -0.5; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::sign_only,
         .symbol = "gamma_2",
         .paper = 200,
         .method =
             [](const O&, double) {
                 return std::string(
                     "pattern: fraction of seeds whose folded stream function has a significant "
                     "counter-clockwise cell, minus 1/2; crossing linear in ln gamma_n");
             },
         .cross_check_with = "gamma_2_columns",
         .cross_check_label = "gamma_2",
         .mark = {Panel::bulk, 1, "blue", "3"}},
        {.key = "wall_flow",
         .name = "wall flow changes direction",
         .family = "columns",
         .indicator = "W",
         .value = [](const A& a) { return a.W; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::t_test,
         .expect = Expect::either,
         .symbol = "gamma_w",
         .paper = 0, // the paper does not report it
         .method =
             [](const O& o, double width) {
                 return "columns: W = mean u_y over (" + format_g(o.bottom, 8) +
                        ", h) at x = " + format_g(o.bulk_x, 8) +
                        " (and mirrored x = " + format_g(width - o.bulk_x, 8) +
                        "); sign change of the seed mean (present: W > 0, grains rise along the "
                        "wall), linear in ln gamma_n";
             },
         .mark = {Panel::wall, 0, "dark-green", "2"}},
        // The topology: the fraction of seeds whose run has a cell of each kind present (seeds
        // where the classifier cannot decide count against either decision), decided by the exact
        // sign test under Holm over the grid (crossing.hpp DecisionSpec::grid_control); and the
        // dominance order parameter.
        {.key = "gamma_1_topology",
         .name = "surface rolls appear (gamma_1)",
         .family = "topology",
         .indicator = "T_s",
         .value = [](const A& a) { return presence_value(a.topo.surface); },
         .present = PresentWhen::positive,
         .rule = DecisionRule::sign_test,
         .expect = Expect::present_below,
         .symbol = "gamma_1",
         .paper = 2000,
         .method =
             [](const O&, double) {
                 return std::string(
                     "topology: fraction of seeds whose folded stream function has a "
                     "significant clockwise cell at the free surface (field-wide level), minus "
                     "1/2 (undecided seeds count against); crossing linear in ln gamma_n");
             },
         .cross_check_with = "gamma_1_columns",
         .cross_check_label = "gamma_1 (columns vs topology)"},
        {.key = "gamma_2_topology",
         .name = "bulk rolls disappear (gamma_2)",
         .family = "topology",
         .indicator = "T_b",
         .value = [](const A& a) { return presence_value(a.topo.bulk); },
         .present = PresentWhen::positive,
         .rule = DecisionRule::sign_test,
         .expect = Expect::present_above,
         .symbol = "gamma_2",
         .paper = 200,
         .method =
             [](const O&, double) {
                 return std::string(
                     "topology: fraction of seeds with a significant counter-clockwise cell "
                     "(wall-side flow down), minus 1/2 (undecided seeds count against); crossing "
                     "linear in ln gamma_n");
             },
         .cross_check_with = "gamma_2_columns",
         .cross_check_label = "gamma_2 (columns vs topology)"},
        {.key = "dominance_topology",
         .name = "surface rolls outweigh bulk rolls",
         .family = "topology",
         .indicator = "Q",
         .value = [](const A& a) { return a.topo.dominance; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::t_test,
         .expect = Expect::present_below,
         .symbol = "Q",
         .paper = 0,
         .method =
             [](const O&, double) {
                 return std::string(
                     "topology: Q = (G_s - G_b) / (G_s + G_b), G_s the strongest clockwise "
                     "extremum reaching the surface, G_b the strongest counter-clockwise one, "
                     "|psi| in g per interval; sign change of the seed mean (present: Q > 0), "
                     "linear in ln gamma_n");
             }},
        // The transitions of the seed-pooled flow (issue 25): continuous order parameters of the
        // pooled topology, which converge as averaging and seeds grow, where the seed fractions
        // above count how often single runs resolve a cell.
        {.key = "gamma_1_flow",
         .name = "surface cell strengthens (gamma_1, pooled flow)",
         .family = "flow",
         .indicator = "G_s",
         .value = [](const A& a) { return a.topo.gamma_surface; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::step_fit,
         .symbol = "gamma_1",
         .paper = 2000,
         .method =
             [](const O&, double) {
                 return pooled_method("G_s, the strongest clockwise extremum of psi reaching the "
                                      "surface (g per interval),",
                                      "centre (half-way between its weak- and strong-damping "
                                      "plateaus)");
             },
         .above = "gamma_2_flow",
         .mark = {Panel::order, 0, "red", "2"},
         .pooled = {[](const Topology& t) { return t.gamma_surface; },
                    [](const Topology& t) { return t.gamma_surface_se; }, StepReading::centre}},
        {.key = "gamma_2_flow",
         .name = "bulk cell weakens (gamma_2, pooled flow)",
         .family = "flow",
         .indicator = "G_b",
         .value = [](const A& a) { return a.topo.gamma_bulk; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::step_fit,
         .symbol = "gamma_2",
         .paper = 200,
         .method =
             [](const O&, double) {
                 return pooled_method("G_b, the strongest counter-clockwise extremum of psi (g per "
                                      "interval),",
                                      "centre (half-way between its plateaus; the weak-damping "
                                      "plateau says whether the cell vanishes)");
             },
         .mark = {Panel::order, 1, "blue", "3"},
         .pooled = {[](const Topology& t) { return t.gamma_bulk; },
                    [](const Topology& t) { return t.gamma_bulk_se; }, StepReading::centre}},
        // The same G_b read without a step shape (analysis/order/half_range.hpp): the tanh step
        // misfits G_b in the 75 cm box (Birge ratio 1.8), so its centre's interval is set by the
        // misfit; the half-way crossing's interval is the points' own.
        {.key = "gamma_2_flow_half",
         .name = "bulk cell half-way down (gamma_2, pooled flow, model-free)",
         .family = "flow",
         .indicator = "G_b",
         .value = [](const A& a) { return a.topo.gamma_bulk; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::step_fit,
         .symbol = "gamma_2",
         .paper = 200,
         .method =
             [](const O&, double) {
                 return std::string(
                     "G_b, the strongest counter-clockwise extremum of psi (g per interval), of "
                     "the seed-pooled topology per grid value with its error; the transition is "
                     "where the centred isotonic fit of the points (monotone, linear in ln "
                     "gamma_n between its pooled blocks) crosses the level half-way between its "
                     "two ends, its 68 % interval from the points redrawn within their errors "
                     "(no step shape assumed, only monotonicity)");
             },
         .mark = {Panel::order, 3, "purple", "4"},
         .pooled = {[](const Topology& t) { return t.gamma_bulk; },
                    [](const Topology& t) { return t.gamma_bulk_se; }, StepReading::half_range}},
        {.key = "dominance_flow",
         .name = "surface cell outweighs bulk cell (pooled flow)",
         .family = "flow",
         .indicator = "Q",
         .value = [](const A& a) { return a.topo.dominance; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::step_fit,
         .symbol = "Q",
         .paper = 0,
         .method =
             [](const O&, double) {
                 return pooled_method("Q = (G_s - G_b) / (G_s + G_b) (error propagated from G_s, "
                                      "G_b)",
                                      "zero crossing");
             },
         .mark = {Panel::order, 2, "dark-green", "4"},
         .pooled = {[](const Topology& t) { return t.dominance; }, dominance_se,
                    StepReading::zero}},
        // The paper's own readings of its Fig. 2 as step fits of the seed-mean column indicators
        // (issue 25): the same S and D_ho as gamma_1_columns and gamma_2_columns, whose per-value
        // t-tests stay as diagnostics of detection, here as curves over the grid with a fitted
        // step and its interval.
        {.key = "gamma_1_columns_fit",
         .name = "surface rolls appear (gamma_1, column step fit)",
         .family = "columns",
         .indicator = "S",
         .value = [](const A& a) { return a.ind.S; },
         .present = PresentWhen::positive,
         .rule = DecisionRule::step_fit,
         .symbol = "gamma_1",
         .paper = 2000,
         .method =
             [](const O& o, double width) {
                 return column_fit_method(
                     "S = mean u_x over the top " + format_g(o.surface_band, 8) +
                         " cm at x = " + format_g(o.surface_x, 8) +
                         " (and mirrored x = " + format_g(width - o.surface_x, 8) + ")",
                     "zero crossing (where the surface shade turns white, "
                     "S > 0: the paper's reading)");
             },
         .mark = {Panel::order_columns, 0, "red", "2"},
         .pooled = {nullptr, nullptr, StepReading::zero, SeriesSource::seed_mean}},
        {.key = "gamma_2_columns_fit",
         .name = "bulk rolls disappear (gamma_2, column step fit)",
         .family = "columns",
         .indicator = "D_ho",
         .value = [](const A& a) { return a.ind.D_ho; },
         .present = PresentWhen::negative,
         .rule = DecisionRule::step_fit,
         .symbol = "gamma_2",
         .paper = 200,
         .method =
             [](const O& o, double width) {
                 return column_fit_method(
                     "D_ho = (1/H) int u_y dy over the downward region of (" +
                         format_g(o.bottom, 8) + ", h - " + format_g(o.surface_band, 8) +
                         ") at x = " + format_g(o.bulk_x, 8) + " (and mirrored x = " +
                         format_g(width - o.bulk_x, 8) + "), the band of downward wall flow",
                     "centre (half-way between the band's strong-damping depth and its "
                     "weak-damping plateau, which says whether the band vanishes)");
             },
         .mark = {Panel::order_columns, 1, "blue", "3"},
         .pooled = {nullptr, nullptr, StepReading::centre, SeriesSource::seed_mean}},
    };
    return t;
}

const TransitionSpec& transition_spec(std::string_view key) {
    for (const TransitionSpec& s : transition_specs())
        if (key == s.key) return s;
    throw std::invalid_argument("no transition '" + std::string(key) + "' in the table");
}

const TransitionSpec* first_marked(Panel panel) {
    for (const TransitionSpec& s : transition_specs())
        if (s.mark.panel == panel && s.mark.rank == 0) return &s;
    return nullptr;
}

DecisionSpec decision_of(const TransitionSpec& s, const AnalysisOptions& o) {
    DecisionSpec d;
    if (s.rule == DecisionRule::sign_only) {
        d.significance = false;
        return d;
    }
    d.significance = true;
    d.alpha = one_sided_level(o.significance);
    d.expect = s.expect;
    d.symbol = s.symbol;
    d.sign_test = s.rule == DecisionRule::sign_test;
    return d;
}

Transition locate_transition(const TransitionSpec& s, const std::vector<SeriesPoint>& points,
                             const BootstrapSpec& boot, const AnalysisOptions& o, double width) {
    Transition t = find_transition(points, s.present, boot, decision_of(s, o));
    t.key = s.key;
    t.name = s.name;
    t.indicator = s.indicator;
    t.method = s.method(o, width);
    t.paper = s.paper;
    return t;
}

CurvePoint series_point(const TransitionSpec& s, double gamma_n, const Topology& pooled,
                        const std::vector<double>& run_values) {
    CurvePoint p;
    p.x = std::log(gamma_n);
    if (s.pooled.source == SeriesSource::pooled_topology) {
        p.y = s.pooled.value(pooled);
        p.se = s.pooled.se(pooled);
        return p;
    }
    std::vector<double> v;
    for (const double x : run_values)
        if (std::isfinite(x)) v.push_back(x);
    const auto [m, se] = mean_and_se(v);
    p.y = m;
    p.se = se;
    // The seed mean's error has n - 1 degrees of freedom: scaled by t_{0.8413, n-1}, +-se is a
    // 68.27 % interval of the mean as +-1 normal error is (1.32 for 3 seeds, 1.11 for 6); without
    // it the fit trusts the points whose few seeds happen to agree, and its 68 % interval covered
    // 0.61 (3 seeds) and 0.66 (6) on the synthetic families of test_column_fit.cpp.
    if (v.size() >= 2)
        p.se = se * t_quantile(0.8413447460685429, static_cast<double>(v.size()) - 1.0);
    return p;
}

Transition locate_pooled_transition(const TransitionSpec& s, const std::vector<CurvePoint>& curve,
                                    const AnalysisOptions& o, double width) {
    Transition t;
    t.key = s.key;
    t.name = s.name;
    t.indicator = s.indicator;
    t.method = s.method(o, width);
    t.paper = s.paper;
    const bool seeds = s.pooled.source == SeriesSource::seed_mean;
    t.decision = seeds ? "step fit of the seed mean of the per-run value (68 % Monte Carlo "
                         "interval)"
                       : "step fit of the seed-pooled order parameter (68 % Monte Carlo interval)";
    t.expected = "either";
    t.bootstrap_count = o.bootstrap;
    t.bootstrap_seed = o.bootstrap_seed;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    t.estimate = t.median = t.q16 = t.q84 = t.total_lo = t.total_hi = t.ci_lo = t.ci_hi = nan;
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
    int usable = 0;
    for (const CurvePoint& p : curve) {
        xmin = std::min(xmin, p.x);
        xmax = std::max(xmax, p.x);
        usable += std::isfinite(p.y) && std::isfinite(p.se) && p.se > 0;
    }
    if (!curve.empty()) {
        t.range_min = std::exp(xmin);
        t.range_max = std::exp(xmax);
    }
    if (usable < 5) {
        t.status = "insufficient data";
        t.note = std::to_string(usable) +
                 (seeds ? " grid values with a seed mean and its standard error (two or more "
                          "seeds); the step fit needs 5"
                        : " grid values with a pooled value and an error; the step fit needs 5");
        return t;
    }
    StepFitSpec fs;
    fs.draws = std::max(o.bootstrap, 100);
    fs.seed = o.bootstrap_seed;
    fs.confidence = 0.6827;
    if (s.pooled.reading == StepReading::half_range) {
        const HalfRange h = fit_half_range(curve, fs);
        t.decision = "half-way crossing of the monotone fit of the seed-pooled order parameter, "
                     "model-free (68 % Monte Carlo interval)";
        t.located_fraction = h.located;
        t.unlocated_fraction = 1.0 - h.located;
        t.note = "level " + format_g(h.level, 8) + " (half-way between the " +
                 (h.increasing ? "increasing" : "decreasing") + " monotone fit's ends, " +
                 std::to_string(h.blocks) + " blocks, ends " + format_g(h.rise_z, 8) +
                 " standard errors apart); the plain interpolant of the points crosses it " +
                 std::to_string(h.raw_crossings) + " times; " + format_g(h.located, 8) +
                 " of the redrawn fits are not flat";
        if (!std::isfinite(h.crossing.value) || !std::isfinite(h.crossing.lo) || h.located < 0.5) {
            t.status = "undetermined";
            t.bound = std::string(s.symbol) + ": " +
                      (h.note.empty() ? "fewer than half of the redrawn fits rise 3 standard "
                                        "errors from end to end"
                                      : h.note);
            return t;
        }
        t.estimate = t.median = std::exp(h.crossing.value);
        t.q16 = t.total_lo = t.ci_lo = std::exp(h.crossing.lo);
        t.q84 = t.total_hi = t.ci_hi = std::exp(h.crossing.hi);
        t.status = "located";
        if (h.located < 0.9)
            t.warnings.push_back("only " + format_g(h.located, 8) +
                                 " of the redrawn fits are not flat: the interval rests on "
                                 "those");
        return t;
    }
    const StepFit f = fit_step(curve, fs);
    if (!f.ok) {
        t.status = "undetermined";
        t.note = f.note;
        return t;
    }
    const Estimate& e = s.pooled.reading == StepReading::zero ? f.zero : f.centre;
    auto g = [](double x) { return std::exp(x); };
    t.note = "plateaus: weak damping " + format_g(f.low.value, 8) + " [" + format_g(f.low.lo, 8) +
             ", " + format_g(f.low.hi, 8) + "], strong damping " + format_g(f.high.value, 8) +
             " [" + format_g(f.high.lo, 8) + ", " + format_g(f.high.hi, 8) + "]; width " +
             format_g(f.width.value, 8) + " in ln gamma_n; chi^2 " + format_g(f.chi2, 8) + " for " +
             std::to_string(f.dof) + " dof";
    // As a bootstrap's: the share of the Monte Carlo refits that locate the transition inside
    // the grid (the refits that did not converge count as not locating it).
    {
        const double good =
            fs.draws > 0 ? 1.0 - static_cast<double>(f.failed_draws) / fs.draws : 0.0;
        t.located_fraction =
            good * (s.pooled.reading == StepReading::zero ? f.zero_in_grid : f.centre_in_grid);
        t.unlocated_fraction = 1.0 - t.located_fraction;
    }
    if (!std::isfinite(e.value)) {
        t.status = "absent";
        t.bound = std::string(s.symbol) + ": the fitted step does not cross zero in [" +
                  format_g(t.range_min, 8) + ", " + format_g(t.range_max, 8) + "]";
        return t;
    }
    t.estimate = t.median = g(e.value);
    // Which side the feature is on (a seed-mean row's present sign against its plateaus: weak
    // damping, low gamma_n, is f.low); the pooled rows leave it unset, as they always have.
    if (seeds)
        t.present_below =
            (s.present == PresentWhen::positive ? 1.0 : -1.0) * (f.low.value - f.high.value) > 0;
    t.q16 = t.total_lo = t.ci_lo = g(e.lo);
    t.q84 = t.total_hi = t.ci_hi = g(e.hi);
    if (e.lo >= xmin && e.hi <= xmax) {
        t.status = "located";
    } else {
        t.status = "undetermined";
        t.bound = std::string(s.symbol) + ": the step's interval [" + format_g(t.q16, 8) + ", " +
                  format_g(t.q84, 8) + "] reaches beyond the grid [" + format_g(t.range_min, 8) +
                  ", " + format_g(t.range_max, 8) + "]";
    }
    if (f.birge > 1.5)
        t.warnings.push_back("the step fits the points worse than their errors say (Birge ratio " +
                             format_g(f.birge, 8) + "): the interval is widened by that factor");
    if (f.failed_draws > fs.draws / 20)
        t.warnings.push_back(std::to_string(f.failed_draws) + " of " + std::to_string(fs.draws) +
                             " Monte Carlo refits failed");
    return t;
}

CrossCheck cross_check(const std::string& label, const Transition& col, const Transition& pat) {
    // Each side is named by its row's key, so a reader sees which reading (a column t-test, a
    // detection fraction, a pattern sign) is located and which is not.
    CrossCheck c;
    c.transition = label;
    const bool lc = col.status == "located", lp = pat.status == "located";
    const std::string a = col.key.empty() ? "columns" : col.key;
    const std::string b = pat.key.empty() ? "pattern" : pat.key;
    if (lc && lp) {
        c.agree = col.total_lo <= pat.total_hi && pat.total_lo <= col.total_hi;
        c.note = a + " " + format_g(col.estimate, 8) + " [" + format_g(col.total_lo, 8) + ", " +
                 format_g(col.total_hi, 8) + "], " + b + " " + format_g(pat.estimate, 8) + " [" +
                 format_g(pat.total_lo, 8) + ", " + format_g(pat.total_hi, 8) + "]: intervals " +
                 (c.agree ? "overlap" : "do not overlap");
    } else if (!lc && !lp) {
        c.agree = col.status == pat.status;
        c.note = a + " " + col.status + ", " + b + " " + pat.status;
    } else {
        c.agree = false;
        c.note = a + " " + (lc ? "located at " + format_g(col.estimate, 8) : col.status) + ", " +
                 b + " " + (lp ? "located at " + format_g(pat.estimate, 8) : pat.status);
    }
    return c;
}

} // namespace gs::analysis
