// The convergence rules (analysis/convergence/convergence.hpp) on given cells: a transition whose
// estimate stays put while its interval shrinks as 1/sqrt(data) converges; one that moves by more
// than 1.96 of its 68 % half-widths, one whose interval does not shrink, and one not located at
// the second-longest averaging do not; an absence at the two longest averagings is consistent.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "analysis/convergence/convergence.hpp"

using namespace gs::analysis;
using Catch::Matchers::Contains;

namespace {

/// A 3 x 3 study (blocks 10, 20, 40 of 10 cycles; seeds 3, 6, 12) of one transition whose
/// estimate at (b, s) is est(b, s) and whose 68 % interval is est x exp(+-half(b, s)) in ln.
template <class Est, class Half, class Status>
ConvergenceStudy study(Est est, Half half, Status status) {
    ConvergenceStudy c;
    c.blocks = {10, 20, 40};
    c.seeds = {3, 6, 12};
    c.block_cycles = 10;
    for (int b : c.blocks)
        for (int s : c.seeds) {
            ConvergenceCell x;
            x.key = "gamma_2_flow";
            x.blocks = b;
            x.cycles = 10.0 * b;
            x.seeds = s;
            x.t.key = x.key;
            x.t.name = "bulk rolls vanish";
            x.t.status = status(b, s);
            const double e = est(b, s), h = half(b, s);
            x.t.estimate = e;
            x.t.q16 = e * std::exp(-h);
            x.t.q84 = e * std::exp(h);
            c.cells.push_back(x);
        }
    judge_convergence(c);
    return c;
}

// The statistical half-width: 0.4 in ln at 100 cycles x 3 seeds, falling as 1/sqrt(data).
double stat_half(int b, int s) {
    return 0.4 * std::sqrt(10.0 * 3.0 / (static_cast<double>(b) * s));
}
std::string located(int, int) {
    return "located";
}

} // namespace

TEST_CASE("convergence: a steady estimate with a shrinking interval converges",
          "[analysis][convergence]") {
    const ConvergenceStudy c = study([](int, int) { return 1500.0; }, stat_half, located);
    REQUIRE(c.verdicts.size() == 1);
    const ConvergenceVerdict& v = c.verdicts.front();
    CHECK(v.definition); // gamma_2_flow is a step-fit row of the table
    CHECK(v.verdict == "converged");
    CHECK(v.converged);
    CHECK(v.located == 9);
    CHECK(v.steps_tested == 12); // 3 x 2 along cycles, 3 x 2 along seeds
    CHECK(v.steps_stayed == 12);
    // 16 times the data: the width ratio is exactly 1/4, as expected.
    CHECK(v.overall_ratio == Approx(0.25).epsilon(1e-12));
    CHECK(v.overall_expected == Approx(0.25).epsilon(1e-12));
    for (const ConvergenceStep& s : c.steps)
        CHECK(s.expected == Approx(1 / std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("convergence: a shift beyond 1.96 half-widths is a move, just inside is not",
          "[analysis][convergence]") {
    // From 200 to 400 cycles at 12 seeds the estimate moves by f x 1.96 x the 200-cycle
    // half-width (ln).
    const auto with_shift = [](double f) {
        return study(
            [f](int b, int s) {
                const double h = stat_half(20, 12);
                return b == 40 && s == 12 ? 1500.0 * std::exp(f * 1.959963984540054 * h) : 1500.0;
            },
            stat_half, located);
    };
    const ConvergenceStudy in = with_shift(0.99), out = with_shift(1.01);
    CHECK(in.verdicts.front().converged);
    CHECK_FALSE(out.verdicts.front().converged);
    CHECK_THAT(out.verdicts.front().verdict, Contains("moved") && Contains("from 200 cycles x 12"));
    // Both the cycles step (200 -> 400 at 12 seeds) and the seeds step (6 -> 12 at 400) see it.
    CHECK(out.verdicts.front().steps_stayed == 10);
}

TEST_CASE("convergence: an interval that does not shrink fails, and so does a missing location",
          "[analysis][convergence]") {
    const ConvergenceStudy flat =
        study([](int, int) { return 1500.0; }, [](int, int) { return 0.3; }, located);
    CHECK_FALSE(flat.verdicts.front().converged);
    CHECK_THAT(flat.verdicts.front().verdict, Contains("shrank by 1"));
    const ConvergenceStudy gap =
        study([](int, int) { return 1500.0; }, stat_half,
              [](int b, int s) {
                  return b == 20 && s == 12 ? std::string("undetermined") : std::string("located");
              });
    CHECK_FALSE(gap.verdicts.front().converged);
    CHECK_THAT(gap.verdicts.front().verdict, Contains("second-longest"));
}

TEST_CASE("convergence: absent at the two longest averagings is a consistent absence",
          "[analysis][convergence]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const ConvergenceStudy c = study(
        [nan](int, int) { return nan; }, stat_half,
        [](int b, int) { return b >= 20 ? std::string("absent") : std::string("undetermined"); });
    CHECK(c.verdicts.front().converged);
    CHECK_THAT(c.verdicts.front().verdict, Contains("consistently absent"));
    CHECK(c.verdicts.front().steps_tested == 0);
}
