// Sweep files with sampled designs and variants: the product with grid axes and replicas, the
// design rows and their blocks, runs that sample points share, the stability of ids as a design
// grows, the design table, and the file:line:key errors of bad designs.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "engine/core/errors.hpp"
#include "study/exec/design_table.hpp"
#include "study/sweep/sweep.hpp"

using namespace gs::study;

namespace {

const std::string data = std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/";

Sweep sweep(const std::string& body) {
    return parse_sweep("name: s\nscene: tiny_scene.yaml\nseed: 7\n" + body, data + "mem.yaml");
}

/// The message of the InputError that parsing and expanding `body` throws ("" if none).
std::string error_of(const std::string& body) {
    try {
        expand_design(sweep(body));
    } catch (const gs::InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("sample: a Sobol sample crossed with a grid axis and replicas", "[study][sample]") {
    const Sweep sw = sweep("replicas: 2\n"
                           "vary:\n  material.gamma_n: [1000, 100]\n"
                           "sample:\n  method: sobol\n  count: 5\n  factors:\n"
                           "    material.mu: {uniform: [0.2, 0.8]}\n"
                           "    grains.count: {integer: [20, 30]}\n");
    CHECK(sw.keys() == std::vector<std::string>{"material.gamma_n", "material.mu", "grains.count"});
    CHECK(sw.points() == 10);
    const Expansion e = expand_design(sw);
    REQUIRE(e.rows.size() == 20);
    CHECK(e.runs.size() == 20);
    // Order: grid point, then sample point, replicas innermost.
    CHECK(e.runs[0].params[0].second == e.runs[9].params[0].second);
    CHECK(e.runs[0].params[0].second != e.runs[10].params[0].second);
    CHECK(e.runs[0].params[1] == e.runs[1].params[1]);
    CHECK(e.runs[0].replica == 0);
    CHECK(e.runs[1].replica == 1);
    CHECK(e.runs[0].seed != e.runs[1].seed);
    // Sobol's first point is (1/2, 1/2): mu = 0.5, count = 20 + floor(0.5 * 11) = 25.
    CHECK(RunSpec::display(e.runs[0].params[1].second) == "0.5");
    CHECK(e.runs[0].scene.grains.count == 25);
    for (const auto& r : e.rows)
        CHECK(r.block.empty());
    // The same points at both gamma_n.
    CHECK(e.runs[2].params[1] == e.runs[12].params[1]);
}

TEST_CASE("sample: a larger sobol count keeps every earlier run, lhs does not", "[study][sample]") {
    auto ids = [](const std::string& method, int count) {
        std::vector<std::string> out;
        for (const auto& r :
             expand(sweep("sample:\n  method: " + method + "\n  count: " + std::to_string(count) +
                          "\n  factors:\n    material.mu: {uniform: [0.2, 0.8]}\n"
                          "    material.gamma_s: {loguniform: [100, 3000]}\n")))
            out.push_back(r.id);
        return out;
    };
    for (const std::string m : {"sobol", "halton", "random", "lhs"}) {
        INFO(m);
        const auto a = ids(m, 4), b = ids(m, 9);
        const bool kept = std::equal(a.begin(), a.end(), b.begin());
        CHECK(kept == (m != "lhs"));
    }
}

TEST_CASE("sample: Morris and Saltelli blocks, shared scenes are one run", "[study][sample]") {
    const Sweep m = sweep("sample:\n  method: morris\n  count: 6\n  levels: 4\n  factors:\n"
                          "    material.mu: {uniform: [0.2, 0.8]}\n"
                          "    material.tangential: {choice: [haff_werner, cundall_strack]}\n");
    const Expansion e = expand_design(m);
    REQUIRE(e.rows.size() == 6 * 3);
    CHECK(e.rows[0].block == "T0S0");
    CHECK(e.rows[4].block == "T1S1");
    // Two factors of 2 and 4 levels: at most 8 distinct scenes, so trajectories share runs.
    CHECK(e.runs.size() <= 8);
    CHECK(e.runs.size() < e.rows.size());
    std::set<std::string> ids;
    for (const auto& r : e.runs)
        CHECK(ids.insert(r.id).second); // runs are distinct
    for (const auto& r : e.rows)
        CHECK(r.run < e.runs.size());
    const std::string csv = design_csv(m, e);
    CHECK(csv.rfind("id,seed,replica,block,material.mu,material.tangential\n", 0) == 0);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 19);

    const Sweep s = sweep("sample:\n  method: saltelli\n  count: 3\n  second_order: true\n"
                          "  factors:\n    material.mu: {uniform: [0.2, 0.8]}\n"
                          "    material.gamma_s: {loguniform: [100, 3000]}\n");
    const Expansion es = expand_design(s);
    REQUIRE(es.rows.size() == 3 * 6);
    const std::vector<std::string> blocks = {"A", "B", "AB1", "AB2", "BA1", "BA2"};
    for (std::size_t k = 0; k < es.rows.size(); ++k)
        CHECK(es.rows[k].block == blocks[k % 6]);
}

TEST_CASE("sample: variants are one more axis, named in the runs' parameters", "[study][sample]") {
    const Sweep sw =
        sweep("vary:\n  material.gamma_n: [1000, 100]\n"
              "variants:\n  - {name: reference}\n"
              "  - {name: deep bed, set: {container.width: 12}}\n"
              "  - name: no friction\n    set: {material.mu: 0, material.gamma_s: 0}\n");
    CHECK(sw.keys() == std::vector<std::string>{"variant", "material.gamma_n"});
    const auto runs = expand(sw);
    REQUIRE(runs.size() == 6);
    CHECK(runs[0].params[0].second == "reference");
    CHECK(runs[2].params[0].second == "deep bed");
    CHECK(runs[2].scene.container.width == 12);
    CHECK(runs[5].scene.material.mu == 0);
    CHECK(runs[5].label() == "variant=no friction material.gamma_n=100 replica=0");
    // Two variants with the same scene are refused by name.
    const std::string err = error_of("variants:\n  - {name: a}\n  - {name: b, set: {}}\n");
    CHECK_THAT(err, Catch::Contains("variants 'a' and 'b' give the same run"));
}

TEST_CASE("sample: bad designs get file:line:key errors", "[study][sample]") {
    const std::string head = "sample:\n  method: morris\n  count: 3\n  factors:\n";
    // Unknown sample key, with a suggestion.
    CHECK_THAT(error_of("sample:\n  method: sobol\n  cout: 3\n  factors:\n    material.mu: "
                        "{uniform: [0, 1]}\n"),
               Catch::Contains("mem.yaml:6: sample: unknown key 'cout'") &&
                   Catch::Contains("did you mean 'count'"));
    // Unknown factor key.
    CHECK_THAT(error_of(head + "    material.muu: {uniform: [0, 1]}\n"),
               Catch::Contains("mem.yaml:8: sample factor 'material.muu': not a scene key"));
    // Inverted bounds.
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [0.9, 0.1]}\n"),
               Catch::Contains("mem.yaml:8: ") && Catch::Contains("expected lo < hi"));
    // A choice value the key refuses.
    CHECK_THAT(error_of(head + "    material.tangential: {choice: [haff_werner, coulomb]}\n"),
               Catch::Contains("mem.yaml:8: sample factor 'material.tangential' value 'coulomb'"));
    // A bound the key refuses.
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [-0.5, 0.5]}\n"),
               Catch::Contains("mem.yaml:8: sample factor 'material.mu' value '-0.5'"));
    // A count the method cannot use, odd levels, an unbounded normal for morris.
    CHECK_THAT(error_of("sample:\n  method: morris\n  count: 1\n  factors:\n    material.mu: "
                        "{uniform: [0, 1]}\n"),
               Catch::Contains("mem.yaml:6: sample key 'count': expected an integer in [2, "
                               "1000000] (morris: the number of trajectories), got '1'"));
    CHECK_THAT(error_of("sample:\n  method: morris\n  count: 4\n  levels: 5\n  factors:\n    "
                        "material.mu: {uniform: [0, 1]}\n"),
               Catch::Contains("mem.yaml:7: sample: levels"));
    CHECK_THAT(error_of(head + "    material.mu: {normal: {mean: 0.5, sd: 0.1}}\n"),
               Catch::Contains("mem.yaml:8: ") && Catch::Contains("needs both min and max"));
    CHECK_THAT(error_of(head + "    material.mu: {beta: [1, 2]}\n"),
               Catch::Contains("unknown distribution 'beta'"));
    // A factor that an axis varies too.
    CHECK_THAT(error_of("vary:\n  material.mu: [0.1, 0.2]\n" + head +
                        "    material.mu: {uniform: [0, 1]}\n"),
               Catch::Contains("mem.yaml:10: sample factor 'material.mu' is also an axis"));
    // Variants: a duplicate name, a refused value.
    CHECK_THAT(error_of("variants:\n  - {name: a}\n  - {name: a, set: {material.mu: 0.2}}\n"),
               Catch::Contains("mem.yaml:6: variant 2: name 'a' given twice"));
    CHECK_THAT(error_of("variants:\n  - {name: a}\n  - {name: b, set: {material.mu: -1}}\n"),
               Catch::Contains("mem.yaml:6: variant 'b' set 'material.mu' value '-1'"));
}

TEST_CASE("sample: a coupled factor sets its scene keys to times x^power", "[study][sample]") {
    // Drive speed ratio s at fixed peak acceleration: A = 2.18 s^2, f = 10 / s, so that
    // A (2 pi f)^2 is the base scene's at every point while A 2 pi f scales with s.
    const Sweep sw = sweep("sample:\n  method: morris\n  count: 3\n  factors:\n"
                           "    material.mu: {uniform: [0.2, 0.8]}\n"
                           "    drive_speed:\n      loguniform: [0.5, 2]\n      set:\n"
                           "        drive.amplitude: {times: 2.18, power: 2}\n"
                           "        drive.frequency: {times: 10, power: -1}\n");
    CHECK(sw.keys() == std::vector<std::string>{"material.mu", "drive_speed"});
    const Expansion e = expand_design(sw);
    REQUIRE(e.rows.size() == 9);
    std::set<std::string> speeds;
    for (const RunSpec& r : e.runs) {
        REQUIRE(r.params.size() == 2);
        CHECK(r.params[1].first == "drive_speed");
        const double s = std::stod(r.params[1].second);
        speeds.insert(RunSpec::display(r.params[1].second));
        // Each value rounded to 12 significant digits: relative 5e-12 at most.
        CHECK(r.scene.drive.amplitude == Approx(2.18 * s * s).epsilon(1e-11));
        CHECK(r.scene.drive.frequency == Approx(10.0 / s).epsilon(1e-11));
        const double acc = r.scene.drive.amplitude * std::pow(r.scene.drive.frequency, 2);
        CHECK(acc == Approx(2.18 * 100.0).epsilon(3e-11));
    }
    // Morris levels of a log-uniform [0.5, 2] at p = 4: 0.5 * 4^(i/3).
    for (const std::string& v : speeds)
        CHECK((v == "0.5" || v == "0.793700525984" || v == "1.25992104989" || v == "2"));
    // The design table has the factor's own value under its name.
    const std::string csv = design_csv(sw, e);
    CHECK_THAT(csv, Catch::StartsWith("id,seed,replica,block,material.mu,drive_speed\n"));
    // Sizes: both radius bounds scaled.
    const Sweep sz = sweep("sample:\n  method: random\n  count: 4\n  factors:\n"
                           "    wall_size:\n      uniform: [0.5, 1.5]\n      set:\n"
                           "        container.wall_radii.min: {times: 0.6}\n"
                           "        container.wall_radii.max: {times: 1.4}\n");
    for (const RunSpec& r : expand(sz)) {
        const double s = std::stod(r.params[0].second);
        CHECK(r.scene.container.wall_radii.min == Approx(0.6 * s).epsilon(1e-11));
        CHECK(r.scene.container.wall_radii.max == Approx(1.4 * s).epsilon(1e-11));
    }
}

TEST_CASE("sample: bad coupled factors get file:line:key errors", "[study][sample]") {
    const std::string head = "sample:\n  method: morris\n  count: 3\n  factors:\n";
    auto coupled = [&](const std::string& name, const std::string& dist, const std::string& set) {
        return error_of(head + "    " + name + ":\n      " + dist + "\n      set:\n" + set);
    };
    const std::string amp = "        drive.amplitude: {times: 2, power: 2}\n";
    // The name of a coupled factor is not a scene key.
    CHECK_THAT(coupled("material.mu", "uniform: [0.5, 2]", amp),
               Catch::Contains("mem.yaml:8: sample factor 'material.mu'") &&
                   Catch::Contains("named by a word"));
    CHECK_THAT(coupled("s", "choice: [1, 2]", amp),
               Catch::Contains("mem.yaml:8: ") && Catch::Contains("numeric distribution"));
    // A coupled key that is not a scene key, with its line.
    CHECK_THAT(coupled("s", "uniform: [0.5, 2]", "        drive.amplitud: {times: 2}\n"),
               Catch::Contains("mem.yaml:11: sample factor 's' sets 'drive.amplitud': not a scene "
                               "key") &&
                   Catch::Contains("did you mean 'drive.amplitude'"));
    CHECK_THAT(coupled("s", "uniform: [0.5, 2]", "        drive.amplitude: {time: 2}\n"),
               Catch::Contains("mem.yaml:11: ") && Catch::Contains("unknown key 'time'"));
    // A coupled key that an axis varies, or another factor sets.
    CHECK_THAT(error_of("vary:\n  drive.amplitude: [1, 2]\n" + head +
                        "    s:\n      uniform: [0.5, 2]\n      set:\n" + amp),
               Catch::Contains("mem.yaml:13: sample factor 's' sets 'drive.amplitude' is also an "
                               "axis"));
    CHECK_THAT(error_of(head + "    drive.amplitude: {uniform: [1, 2]}\n" +
                        "    s:\n      uniform: [0.5, 2]\n      set:\n" + amp),
               Catch::Contains("mem.yaml:12: ") &&
                   Catch::Contains("given twice (first on line 8)"));
    // Values the key refuses at a bound, and values that are not finite.
    CHECK_THAT(coupled("s", "uniform: [0.5, 2]", "        material.mu: {times: -1}\n"),
               Catch::Contains("mem.yaml:8: sample factor 's' value '0.5' (material.mu = -0.5)"));
    CHECK_THAT(coupled("s", "uniform: [-1, 2]", "        material.mu: {power: 0.5}\n"),
               Catch::Contains("mem.yaml:8: ") && Catch::Contains("is not a finite number"));
    CHECK_THAT(coupled("s", "uniform: [0.5, 2]", "        {}\n"),
               Catch::Contains("expected a map of dotted scene keys"));
}
