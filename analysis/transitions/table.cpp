// The table of transitions (see table.hpp).
#include "analysis/transitions/table.hpp"

#include <limits>
#include <stdexcept>

#include "analysis/flow/indicators.hpp"
#include "analysis/output/files.hpp"

namespace gs::analysis {

namespace {

using A = RunAnalysis;
using O = AnalysisOptions;

std::string num(double v) {
    return format_g(v, 8);
}

/// +1/2 present, -1/2 absent, NaN undetermined (left out of the seed mean).
double presence_value(const std::string& p) {
    return p == "present" ? 0.5 : (p == "absent" ? -0.5 : std::numeric_limits<double>::quiet_NaN());
}

} // namespace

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
                 return "columns: S = mean u_x over the top " + num(o.surface_band) +
                        " cm at x = " + num(o.surface_x) +
                        " (and mirrored x = " + num(width - o.surface_x) +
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
                        num(o.bottom) + ", h - " + num(o.surface_band) +
                        ") at x = " + num(o.bulk_x) +
                        " (and mirrored x = " + num(width - o.bulk_x) +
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
                 return "columns: W = mean u_y over (" + num(o.bottom) +
                        ", h) at x = " + num(o.bulk_x) +
                        " (and mirrored x = " + num(width - o.bulk_x) +
                        "); sign change of the seed mean (present: W > 0, grains rise along the "
                        "wall), linear in ln gamma_n";
             },
         .mark = {Panel::wall, 0, "dark-green", "2"}},
        // The topology: the fraction of seeds whose run has a cell of each kind present (seeds
        // where the classifier cannot decide do not count), decided per grid value by the exact
        // sign test (6 agreeing seeds reach p = 1/64 < alpha; 5 do not), so a few agreeing seeds
        // do not decide alone; and the dominance order parameter.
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
                     "1/2 (undecided seeds left out); crossing linear in ln gamma_n");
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
                     "(wall-side flow down), minus 1/2 (undecided seeds left out); crossing "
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

CrossCheck cross_check(const std::string& label, const Transition& col, const Transition& pat) {
    CrossCheck c;
    c.transition = label;
    const bool lc = col.status == "located", lp = pat.status == "located";
    if (lc && lp) {
        c.agree = col.total_lo <= pat.total_hi && pat.total_lo <= col.total_hi;
        c.note = "columns " + num(col.estimate) + " [" + num(col.total_lo) + ", " +
                 num(col.total_hi) + "], pattern " + num(pat.estimate) + " [" + num(pat.total_lo) +
                 ", " + num(pat.total_hi) + "]: intervals " +
                 (c.agree ? "overlap" : "do not overlap");
    } else if (!lc && !lp) {
        c.agree = col.status == pat.status;
        c.note = "columns " + col.status + ", pattern " + pat.status;
    } else {
        c.agree = false;
        c.note = "columns " + (lc ? "located at " + num(col.estimate) : col.status) + ", pattern " +
                 (lp ? "located at " + num(pat.estimate) : pat.status);
    }
    return c;
}

} // namespace gs::analysis
