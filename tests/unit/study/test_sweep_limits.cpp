// Sweep files at their limits (study/sweep/reader*.cpp): every refusal names the file, the line,
// the key and the real cause, and a stated range is the range accepted. The cases of issue 27
// (§3-§5): a duplicate key in `sample:`, the total-row limit, the `count` range, the cap on
// `refine.max_runs`, a refine width below what the axis resolves, a base scene that is a sweep,
// and the limit on a choice's values.

#include "study/sweep/sweep.hpp"

#include "engine/core/errors.hpp"
#include "engine/text/number.hpp"
#include "study/sweep/reader.hpp"
#include "study/sweep/refine.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <string>
#include <variant>

using namespace gs::study;
using Catch::Contains;

namespace {

const std::string data = std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/";

/// `body` after the required keys (lines 1-3), so its first line is line 4.
Sweep parse(const std::string& body, const std::string& scene = "tiny_scene.yaml") {
    return parse_sweep("name: t\nscene: " + scene + "\nseed: 11\n" + body, data + "mem.yaml");
}

std::string error_of(const std::string& body, const std::string& scene = "tiny_scene.yaml") {
    try {
        parse(body, scene);
    } catch (const gs::InputError& e) {
        return e.what();
    }
    return "no error";
}

void register_test_sign() {
    register_response({"test_sign", "test", [](const auto&, const Sweep&) { return "+"; }, {}});
}

const std::string kSample = "sample:\n  method: sobol\n  count: 8\n"
                            "  factors:\n    material.mu: {uniform: [0.1, 0.5]}\n";

} // namespace

TEST_CASE("sweep limits: a duplicate key inside sample is refused with both lines",
          "[study][sample]") {
    CHECK_THAT(error_of("sample:\n  method: sobol\n  count: 8\n  count: 16\n"
                        "  factors:\n    material.mu: {uniform: [0.1, 0.5]}\n"),
               Contains("mem.yaml:7: sample: duplicate key 'count' (first given on line 6)"));
    CHECK_THAT(error_of("sample:\n  factors:\n    material.mu: {uniform: [0.1, 0.5]}\n"
                        "  method: sobol\n  count: 8\n  method: lhs\n"),
               Contains("mem.yaml:9: sample: duplicate key 'method' (first given on line 7)"));
    CHECK_NOTHROW(parse(kSample));
}

TEST_CASE("sweep limits: the count range stated is the range accepted", "[study][sample]") {
    const auto with = [](const std::string& method, const std::string& count) {
        return "sample:\n  method: " + method + "\n  count: " + count +
               "\n  factors:\n    material.mu: {uniform: [0.1, 0.5]}\n";
    };
    // 0 was refused under a message that said [0, 1000000].
    CHECK_THAT(error_of(with("sobol", "0")),
               Contains("mem.yaml:6: sample key 'count': expected an integer in [1, 1000000], "
                        "got '0'"));
    CHECK_THAT(error_of(with("random", "1000001")), Contains("in [1, 1000000]"));
    CHECK_THAT(error_of(with("morris", "1")),
               Contains("expected an integer in [2, 1000000] (morris: the number of "
                        "trajectories), got '1'"));
    CHECK_THAT(error_of(with("saltelli", "1")), Contains("in [2, 1000000] (saltelli"));
    // Both ends of each stated range read (only the points are generated later).
    CHECK(parse(with("sobol", "1")).sample->design.count == 1);
    CHECK(parse(with("sobol", "1000000")).sample->design.count == 1000000);
    CHECK(parse(with("morris", "2")).sample->design.count == 2);
    CHECK_THAT(error_of("sample:\n  method: morris\n  count: 4\n  levels: 0\n"
                        "  factors:\n    material.mu: {uniform: [0.1, 0.5]}\n"),
               Contains("mem.yaml:7: sample key 'levels': expected an integer in [2, 1000]"));
}

TEST_CASE("sweep limits: more design rows than the limit are refused before any is made",
          "[study]") {
    // 10^6 replicas x 10^6 sample points ended in std::bad_alloc; now a message, at once.
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = error_of("replicas: 1000000\nsample:\n  method: sobol\n"
                                   "  count: 1000000\n"
                                   "  factors:\n    material.mu: {uniform: [0.1, 0.5]}\n");
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
    CHECK_THAT(e, Contains("mem.yaml:4: the sweep has 1e+12 design rows (1000000 sample points x "
                           "1000000 replicas), more than the limit of 1000000 rows of one "
                           "sweep; lower 'replicas'"));
    // A grid product: the largest factor's key and line are named (the last of equals).
    CHECK_THAT(error_of("replicas: 2\nvary:\n  material.gamma_n: {linspace: [100, 200, 1000]}\n"
                        "  material.mu: {linspace: [0.1, 0.5, 1000]}\n"),
               Contains("mem.yaml:7: the sweep has 2e+06 design rows (1000 axis "
                        "'material.gamma_n' x 1000 axis 'material.mu' x 2 replicas)") &&
                   Contains("lower 'material.mu'"));
    // Exactly the limit reads.
    CHECK(parse("vary:\n  material.gamma_n: {linspace: [100, 200, 1000]}\n"
                "  material.mu: {linspace: [0.1, 0.5, 1000]}\n")
              .points() == reader::kMaxRuns);
}

TEST_CASE("sweep limits: refine max_runs names its cap", "[study][refine]") {
    register_test_sign();
    const std::string head = "vary:\n  material.gamma_n: {logspace: [100, 10000, 5]}\n"
                             "refine:\n  axis: material.gamma_n\n  response: test_sign\n"
                             "  width: 0.2\n";
    CHECK_THAT(error_of(head + "  max_runs: 1e9\n"),
               Contains("mem.yaml:10: refine key 'max_runs': expected an integer >= the initial "
                        "grid's 5 runs (5 points x 1 replicas) and <= 1000000 (the limit on a "
                        "sweep's runs), got '1e9'"));
    CHECK(parse(head + "  max_runs: 1000000\n").refine->max_runs == 1000000);
}

TEST_CASE("sweep limits: a refine width below what the axis resolves is refused",
          "[study][refine]") {
    register_test_sign();
    const auto width = [](const std::string& axis, const std::string& w) {
        return "vary:\n  material.gamma_n: " + axis +
               "\nrefine:\n  axis: material.gamma_n\n  response: test_sign\n  width: " + w +
               "\n  max_runs: 40\n";
    };
    // logspace [100, 10000, 5]: a grid interval of ln(100)/4 = 1.15 halved 40 times is 1.05e-12;
    // the values' 12 significant digits resolve 1e-11 of a value (mantissa 1), so four steps,
    // 4e-11 in ln, is the bound.
    CHECK_THAT(error_of(width("{logspace: [100, 10000, 5]}", "1e-300")),
               Contains("mem.yaml:9: refine key 'width': expected a number >= 4e-11 (in ln of "
                        "'material.gamma_n'), the narrowest bracket this axis resolves (four "
                        "steps of the 12th significant digit its values keep), got '1e-300'"));
    CHECK(parse(width("{logspace: [100, 10000, 5]}", "4e-11")).refine->width == 4e-11);
    // logspace over 40 decades, 2 points: ln(1e40) = 92.1 / 2^40 = 8.38e-11 > 4e-11.
    const double depth = std::log(1e40) * std::ldexp(1.0, -kMaxRefineDepth);
    CHECK_THAT(error_of(width("{logspace: [1e-20, 1e20, 2]}", "1e-11")),
               Contains("expected a number >= " + gs::text::format_display(depth)) &&
                   Contains("a grid interval of 92.10340371976183 halved at most 40 times"));
    // linspace [100, 10000]: values up to 1e4 keep steps of 1e-7, four of them 4e-7.
    CHECK_THAT(error_of(width("{linspace: [100, 10000, 5]}", "1e-8")),
               Contains("expected a number >= 4e-07 (in units of 'material.gamma_n')"));
    CHECK_NOTHROW(parse(width("{linspace: [100, 10000, 5]}", "4e-7")));
}

TEST_CASE("sweep limits: a base scene that is a sweep is named as such", "[study]") {
    // tiny.yaml is a sweep (it has its own `scene:`): the scene reader used to answer
    // "unknown key 'scene' (did you mean 'seed'?)".
    CHECK_THAT(error_of("", "tiny.yaml"),
               Contains("mem.yaml:2: key 'scene': '") &&
                   Contains("tiny.yaml' is a sweep file (it has a top-level 'scene' key of its "
                            "own), not a scene"));
}

TEST_CASE("sweep limits: a choice of more values than the limit is refused at once",
          "[study][sample]") {
    // Each value is validated against the base scene (about 1.5 ms a value): 10^6 values ran
    // for half an hour. Now more than reader::kMaxChoices are refused before any is checked.
    const auto sweep_with = [](std::size_t n) {
        std::string list;
        for (std::size_t i = 0; i < n; ++i)
            list += (i ? ", " : "") + std::to_string(100 + i);
        return "sample:\n  method: random\n  count: 4\n"
               "  factors:\n    grains.count: {choice: [" +
               list + "]}\n";
    };
    const auto t0 = std::chrono::steady_clock::now();
    CHECK_THAT(error_of(sweep_with(100000)),
               Contains("mem.yaml:8: sample factor 'grains.count' choice: expected at most 1000 "
                        "values (each is checked against the scene; for a range of integers use "
                        "{integer: [lo, hi]}), got a sequence of 100000"));
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20));
    CHECK(std::get<gs::study::design::Choice>(
              parse(sweep_with(reader::kMaxChoices)).sample->design.factors[0].dist)
              .values.size() == reader::kMaxChoices);
    // A repeated value is still refused, naming it.
    CHECK_THAT(error_of("sample:\n  method: random\n  count: 4\n"
                        "  factors:\n    grains.count: {choice: [100, 200, 100]}\n"),
               Contains("mem.yaml:8: sample factor 'grains.count' choice: value '100' listed "
                        "twice"));
}
