// Warnings on a located transition (docs/analysis.md, "Transitions"): at the edge of the grid,
// from fewer than three seeds, resting on a seed mean within its standard error; and none for a
// crossing well inside the grid from three clearly signed seeds per value.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "analysis/transitions/crossing.hpp"

using namespace gs::analysis;

namespace {

/// A series on gamma_n = 1e4, 1e3, 1e2, 10, 1 (descending, as the analysis orders its groups):
/// at each value the seeds `spread` around `mean[i]`.
std::vector<SeriesPoint> series(const std::vector<double>& mean, int seeds, double spread) {
    const std::vector<double> g = {1e4, 1e3, 1e2, 10, 1};
    std::vector<SeriesPoint> pts;
    for (std::size_t i = 0; i < mean.size(); ++i) {
        SeriesPoint p;
        p.gamma_n = g[i];
        for (int k = 0; k < seeds; ++k) {
            // Symmetric offsets: the seed mean is exactly mean[i].
            const double off = seeds == 1 ? 0.0 : spread * (2.0 * k / (seeds - 1) - 1.0);
            p.values.push_back(mean[i] + off);
            p.runs.push_back(std::string("r").append(std::to_string(i)).append(std::to_string(k)));
        }
        pts.push_back(std::move(p));
    }
    return pts;
}

std::vector<std::string> warnings_of(const std::vector<SeriesPoint>& pts) {
    Transition t = find_transition(pts, PresentWhen::positive, {200, 1});
    REQUIRE(t.status == "located");
    add_transition_warnings(t, pts);
    return t.warnings;
}

bool any_contains(const std::vector<std::string>& w, const std::string& what) {
    for (const std::string& x : w)
        if (x.find(what) != std::string::npos) return true;
    return false;
}

} // namespace

TEST_CASE("warnings: a clear crossing inside the grid from three seeds has none", "[analysis]") {
    // +1 above, -1 below 100..1000; seeds +-0.1: se = 0.1/sqrt(3) << 1 at every value.
    const auto w = warnings_of(series({1, 1, -1, -1, -1}, 3, 0.1));
    INFO(w.size());
    CHECK(w.empty());
}

TEST_CASE("warnings: a crossing between the two lowest grid values is at the edge", "[analysis]") {
    const auto w = warnings_of(series({1, 1, 1, 1, -1}, 3, 0.1));
    CHECK(any_contains(w, "between the two lowest grid values (1, 10)"));
    const auto w2 = warnings_of(series({1, -1, -1, -1, -1}, 3, 0.1));
    CHECK(any_contains(w2, "between the two highest grid values (1000, 1e+04)"));
}

TEST_CASE("warnings: fewer than three seeds at the bracket", "[analysis]") {
    const auto w = warnings_of(series({1, 1, -1, -1, -1}, 2, 0.1));
    CHECK(any_contains(w, "from 2 seed(s) at gamma_n 1000 (fewer than three)"));
    CHECK(any_contains(w, "from 2 seed(s) at gamma_n 100 (fewer than three)"));
    CHECK_FALSE(any_contains(w, "edge"));
}

TEST_CASE("warnings: a bracketing seed mean within one standard error of zero", "[analysis]") {
    // At 100 the seeds are -0.65, -0.05, 0.55: mean -0.05, sd 0.6, standard error
    // 0.6/sqrt(3) = 0.3464 > 0.05: the sign is not resolved. (The indicator name is empty here.)
    const auto w = warnings_of(series({1, 1, -0.05, -1, -1}, 3, 0.6));
    CHECK(any_contains(w, "rests on  = -0.05 ± 0.3464 at gamma_n 100"));
    // The same crossing with small seed scatter at 100 resolves it.
    const auto w2 = warnings_of(series({1, 1, -0.05, -1, -1}, 3, 0.01));
    CHECK_FALSE(any_contains(w2, "within one standard error"));
}
