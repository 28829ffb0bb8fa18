// The transitions of the seed-pooled flow (analysis/transitions/table.hpp, DecisionRule::step_fit)
// on synthetic order-parameter curves with a known step: located at the step's centre or zero
// crossing inside the grid, undetermined when the step lies beyond it, short curves refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/transitions/table.hpp"

using namespace gs::analysis;

namespace {

std::vector<CurvePoint> curve(double m, double d, double x0, double w, double se) {
    std::vector<CurvePoint> c;
    for (int i = 0; i < 12; ++i) {
        const double x = std::log(50.0) + i * (std::log(4e4) - std::log(50.0)) / 11;
        c.push_back({x, step_value(m, d, x0, w, x), se});
    }
    return c;
}

} // namespace

TEST_CASE("pooled transitions: the table has the three step-fit rows", "[order]") {
    for (const char* key : {"gamma_1_flow", "gamma_2_flow", "dominance_flow"}) {
        const TransitionSpec& s = transition_spec(key);
        CHECK(s.rule == DecisionRule::step_fit);
        CHECK(s.pooled.value != nullptr);
        CHECK(s.pooled.se != nullptr);
    }
    CHECK(transition_spec("dominance_flow").pooled.reading == StepReading::zero);
}

TEST_CASE("pooled transitions: a step inside the grid is located at its centre", "[order]") {
    AnalysisOptions o;
    o.bootstrap = 200;
    // Noise-free points with small stated errors: the estimate is the true centre, 1700.
    const Transition t = locate_pooled_transition(
        transition_spec("gamma_2_flow"), curve(5.6, 2.9, std::log(1700.0), 1.0, 0.05), o, 75);
    REQUIRE(t.status == "located");
    CHECK(t.estimate == Approx(1700).epsilon(1e-4));
    CHECK(t.total_lo < 1700);
    CHECK(t.total_hi > 1700);
    CHECK(t.key == "gamma_2_flow");
}

TEST_CASE("pooled transitions: Q located at its zero crossing", "[order]") {
    AnalysisOptions o;
    o.bootstrap = 200;
    // Q = -0.2 - 0.6 tanh((x - x0)/w): zero at x0 + w atanh(-1/3).
    const double x0 = std::log(3000.0), w = 1.2;
    const Transition t = locate_pooled_transition(transition_spec("dominance_flow"),
                                                  curve(-0.2, -0.6, x0, w, 0.005), o, 75);
    REQUIRE(t.status == "located");
    CHECK(std::log(t.estimate) == Approx(x0 + w * std::atanh(-1.0 / 3)).margin(1e-4));
}

TEST_CASE("pooled transitions: a step beyond the grid or too few points is not located",
          "[order]") {
    AnalysisOptions o;
    o.bootstrap = 200;
    const Transition beyond = locate_pooled_transition(
        transition_spec("gamma_1_flow"), curve(7, -3, std::log(4e5), 0.8, 0.3), o, 75);
    CHECK(beyond.status == "undetermined");
    CHECK_FALSE(beyond.bound.empty());
    std::vector<CurvePoint> few = curve(7, -3, 7.0, 1.0, 0.1);
    few.resize(4);
    CHECK(locate_pooled_transition(transition_spec("gamma_1_flow"), few, o, 75).status ==
          "insufficient data");
}
