// The calibrate block of sweep files (study/sweep/reader_calibrate.cpp; docs/calibration.md, "The
// calibrate study kind"): its reading (factors in file order with their ranges and levels,
// targets with their gamma_n text, replicas, waves and their defaults), the index columns, its
// messages (file, line, key), the response check a program registers, and the replayer registry
// that expand_design goes through (the `study` binary's replayer is tested end to end by
// tests/study/calibrate.sh).

#include <catch2/catch.hpp>

#include <string>

#include "study/sweep/sweep.hpp"

using namespace gs::study;
using Catch::Contains;

namespace {

const std::string data = std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/";

std::string sweep_text(const std::string& body) {
    return "name: t\nscene: tiny_scene.yaml\nseed: 11\n" + body;
}

Sweep parse(const std::string& body) {
    return parse_sweep(sweep_text(body), data + "mem.yaml");
}

std::string error_of(const std::string& body) {
    try {
        parse(body);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

const std::string kGood = "calibrate:\n"                                      // 4
                          "  factors:\n"                                      // 5
                          "    material.mu: {uniform: [0.2, 0.8]}\n"          // 6
                          "    material.gamma_s: {loguniform: [100, 1000]}\n" // 7
                          "    material.tangential: {choice: [haff_werner, cundall_strack]}\n"
                          "  targets:\n"                                               // 9
                          "    - {response: W, gamma_n: 1e4, value: -0.1, sd: 0.03}\n" // 10
                          "    - {response: S, gamma_n: 200, value: 0.5, sd: 0.1, discrepancy_sd: "
                          "0.05}\n"                                     // 11
                          "  replicas: 3\n"                             // 12
                          "  waves: {first: 8, per_wave: 4, max: 3}\n"; // 13

} // namespace

TEST_CASE("calibrate block: read, with its defaults and index columns", "[study][calibrate]") {
    register_calibration({}, {});
    const Sweep s = parse(kGood);
    REQUIRE(s.calibrate);
    const Calibrate& c = *s.calibrate;
    REQUIRE(c.factors.size() == 3);
    CHECK(c.factors[0].key == "material.mu");
    CHECK(c.factors[0].kind == CalibrateFactor::uniform);
    CHECK(c.factors[0].lo == 0.2);
    CHECK(c.factors[0].hi == 0.8);
    CHECK(c.factors[0].line == 6);
    CHECK(c.factors[1].kind == CalibrateFactor::loguniform);
    CHECK(c.factors[2].kind == CalibrateFactor::choice);
    REQUIRE(c.factors[2].choices.size() == 2);
    CHECK(c.factors[2].choices[1].text == "cundall_strack");
    REQUIRE(c.targets.size() == 2);
    CHECK(c.targets[0].response == "W");
    CHECK(c.targets[0].gamma_n == 1e4);
    CHECK(c.targets[0].gamma_text == "10000");
    CHECK(c.targets[0].discrepancy_sd == 0);
    CHECK(c.targets[1].discrepancy_sd == 0.05);
    CHECK(c.targets[1].line == 11);
    CHECK(c.replicas == 3);
    CHECK(c.first == 8);
    CHECK(c.per_wave == 4);
    CHECK(c.max_waves == 3);
    CHECK(c.candidates == 5000); // defaults
    CHECK(c.cut == 3);
    CHECK(s.keys() == std::vector<std::string>{"material.mu", "material.gamma_s",
                                               "material.tangential", "material.gamma_n"});
}

TEST_CASE("calibrate block: bad input names the file, line and key", "[study][calibrate]") {
    register_calibration({}, {});
    const std::string head = "calibrate:\n  factors:\n";
    const std::string tail = "  targets:\n    - {response: W, gamma_n: 1e4, value: 0, sd: 1}\n"
                             "  waves: {first: 4, per_wave: 2, max: 2}\n";
    CHECK_THAT(error_of("calibrate: 3\n"),
               Contains("mem.yaml:4") && Contains("calibrate: expected a map"));
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [0.8, 0.2]}\n" + tail),
               Contains("mem.yaml:6") && Contains("'material.mu' uniform: expected lo < hi"));
    CHECK_THAT(error_of(head + "    material.gamma_s: {loguniform: [0, 10]}\n" + tail),
               Contains("mem.yaml:6") && Contains("expected lo > 0"));
    CHECK_THAT(error_of(head + "    material.mu: {normal: [0, 1]}\n" + tail),
               Contains("mem.yaml:6") && Contains("unknown range 'normal'") &&
                   Contains("need a bounded box"));
    CHECK_THAT(error_of(head + "    material.muu: {uniform: [0, 1]}\n" + tail),
               Contains("mem.yaml:6") && Contains("not a scene key"));
    CHECK_THAT(error_of(head + "    material.tangential: {choice: [a, b]}\n" + tail),
               Contains("mem.yaml:6") && Contains("at least one uniform, loguniform or integer"));
    CHECK_THAT(error_of(head + "    material.gamma_n: {uniform: [1, 2]}\n" + tail),
               Contains("mem.yaml:6") && Contains("gamma_n is the targets' axis"));
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [0, 1]}\n" +
                        "  targets:\n    - {response: W, gamma_n: 1e4, value: 0}\n"
                        "  waves: {first: 4, per_wave: 2, max: 2}\n"),
               Contains("mem.yaml:8") && Contains("missing required key 'sd'"));
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [0, 1]}\n" +
                        "  targets:\n    - {response: W, gamma_n: 1e4, value: 0, sd: 1}\n"
                        "    - {response: W, gamma_n: 10000, value: 1, sd: 1}\n"
                        "  waves: {first: 4, per_wave: 2, max: 2}\n"),
               Contains("mem.yaml:9") && Contains("already a target"));
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [0, 1]}\n" + tail + "  cut: 3\n"),
               Contains("mem.yaml:10") && Contains("unknown key 'cut'"));
    CHECK_THAT(error_of(head + "    material.mu: {uniform: [0, 1]}\n" +
                        "  targets:\n    - {response: W, gamma_n: 1e4, value: 0, sd: 1}\n"
                        "  waves: {first: 3, per_wave: 2, max: 2}\n"),
               Contains("mem.yaml:9") && Contains("key 'calibrate.waves.first'") &&
                   Contains("[4, 100000]"));
    CHECK_THAT(error_of("replicas: 2\n" + head + "    material.mu: {uniform: [0, 1]}\n" + tail),
               Contains("mem.yaml:5") && Contains("remove the sweep's top-level 'replicas'"));
    CHECK_THAT(error_of("vary:\n  material.mu: [0.3, 0.5]\n" + head +
                        "    material.gamma_s: {uniform: [1, 2]}\n" + tail),
               Contains("mem.yaml:6") && Contains("designs its own runs"));
    // Wave 1 beyond the limit on a sweep's runs: 20^5 levels x 4 points.
    std::string many = head + "    material.mu: {uniform: [0, 1]}\n";
    const char* keys[] = {"material.tangential", "material.clamp", "container.bottom",
                          "material.wall_meff", "integrator.scheme"};
    for (const char* k : keys) {
        many += std::string("    ") + k + ": {choice: [";
        for (int i = 0; i < 20; ++i)
            many += (i ? ", v" : "v") + std::to_string(i);
        many += "]}\n";
    }
    CHECK_THAT(error_of(many + tail),
               Contains("mem.yaml:14") && Contains("more than the 1000000 a sweep may have"));
}

TEST_CASE("calibrate block: the registered response check and replayer", "[study][calibrate]") {
    register_calibration(
        {}, [](const std::string& name) { return name == "W" ? std::string() : "only W here"; });
    CHECK_THAT(error_of(std::string(kGood)), Contains("mem.yaml:11") &&
                                                 Contains("key 'calibrate.targets[2].response'") &&
                                                 Contains("only W here"));
    // Without a replayer (a program without the analysis) a calibration cannot be expanded.
    register_calibration({}, {});
    const Sweep s = parse(kGood);
    CHECK_THROWS_WITH(expand_design(s),
                      Contains("mem.yaml:4") && Contains("this program cannot run calibrations"));
    // With one, expand_design is wave 1 of the replay of no folder.
    std::string seen_root = "unset";
    register_calibration(
        [&](const Sweep& sw, const std::string& root) {
            seen_root = root;
            CalibrationReplay r;
            RunSpec run;
            run.id = "0123456789abcdef";
            run.params = {{sw.keys().front(), "0.5"}};
            r.expansion.runs.push_back(run);
            r.expansion.rows.push_back({0, "", 0});
            r.waves = 1;
            return r;
        },
        {});
    const Expansion e = expand_design(s);
    CHECK(seen_root.empty());
    REQUIRE(e.runs.size() == 1);
    CHECK(e.runs.front().id == "0123456789abcdef");
    register_calibration({}, {});
}

TEST_CASE("calibrate block: integer and coupled factors", "[study][calibrate]") {
    register_calibration({}, {});
    const Sweep s = parse("calibrate:\n"                                     // 4
                          "  factors:\n"                                     // 5
                          "    grains.count: {integer: [100, 160]}\n"        // 6
                          "    wall_size:\n"                                 // 7
                          "      loguniform: [0.7, 1.6]\n"                   // 8
                          "      set:\n"                                     // 9
                          "        container.wall_radii.min: {times: 0.6}\n" // 10
                          "        container.wall_radii.max: {times: 1.4}\n" // 11
                          "    drive_speed:\n"                               // 12
                          "      uniform: [0.7, 1.4]\n"
                          "      set:\n"
                          "        drive.amplitude: {times: 4, power: 2}\n"
                          "        drive.frequency: {times: 10, power: -1}\n"
                          "  targets:\n"
                          "    - {response: W, gamma_n: 1e4, value: -0.1, sd: 0.03}\n"
                          "  waves: {first: 6, per_wave: 4, max: 3}\n");
    const Calibrate& c = *s.calibrate;
    REQUIRE(c.factors.size() == 3);
    CHECK(c.factors[0].kind == CalibrateFactor::integer);
    CHECK(c.factors[0].lo == 100);
    CHECK(c.factors[0].hi == 160);
    CHECK(c.factors[0].set.empty());
    CHECK(c.factors[1].key == "wall_size");
    CHECK(c.factors[1].kind == CalibrateFactor::loguniform);
    CHECK(c.factors[1].line == 7);
    REQUIRE(c.factors[1].set.size() == 2);
    CHECK(c.factors[1].set[0].key == "container.wall_radii.min");
    CHECK(c.factors[1].set[0].times == 0.6);
    CHECK(c.factors[1].set[0].power == 1);
    CHECK(c.factors[2].kind == CalibrateFactor::uniform);
    REQUIRE(c.factors[2].set.size() == 2);
    CHECK(c.factors[2].set[1].key == "drive.frequency");
    CHECK(c.factors[2].set[1].times == 10);
    CHECK(c.factors[2].set[1].power == -1);
    // The index columns: a coupled factor under its name.
    CHECK(s.keys() ==
          std::vector<std::string>{"grains.count", "wall_size", "drive_speed", "material.gamma_n"});
}

TEST_CASE("calibrate block: bad integer and coupled factors", "[study][calibrate]") {
    register_calibration({}, {});
    const std::string head = "calibrate:\n  factors:\n";
    const std::string tail = "  targets:\n    - {response: W, gamma_n: 1e4, value: 0, sd: 1}\n"
                             "  waves: {first: 4, per_wave: 2, max: 2}\n";
    CHECK_THAT(error_of(head + "    grains.count: {integer: [500.5, 1600]}\n" + tail),
               Contains("mem.yaml:6") &&
                   Contains("calibrate factor 'grains.count' integer lo: expected an integer"));
    CHECK_THAT(error_of(head + "    grains.count: {integer: [1600, 500]}\n" + tail),
               Contains("mem.yaml:6") && Contains("integer: expected lo < hi"));
    // A coupled factor: the sample block's rules and messages, named as a calibrate factor.
    const std::string coupled = "    s:\n      uniform: [0.7, 1.4]\n      set:\n";
    CHECK_THAT(error_of(head + coupled + "        drive.amplitude: {times: 4, powr: 2}\n" + tail),
               Contains("mem.yaml:9") &&
                   Contains("calibrate factor 's' set 'drive.amplitude': unknown key 'powr'"));
    CHECK_THAT(error_of(head + coupled + "        drive.amplitud: {times: 4}\n" + tail),
               Contains("mem.yaml:9") && Contains("not a scene key"));
    CHECK_THAT(error_of(head + coupled + "        material.gamma_n: {times: 4}\n" + tail),
               Contains("mem.yaml:9") && Contains("gamma_n is the targets' axis"));
    CHECK_THAT(error_of("set: {drive.amplitude: 3}\n" + head + coupled +
                        "        drive.amplitude: {times: 4}\n" + tail),
               Contains("mem.yaml:10") && Contains("also given by 'set' on line 4"));
    CHECK_THAT(error_of(head + "    drive.amplitude: {uniform: [1, 2]}\n" + coupled +
                        "        drive.amplitude: {times: 4}\n" + tail),
               Contains("mem.yaml:10") && Contains("'drive.amplitude': given twice"));
    CHECK_THAT(error_of(head +
                        "    s:\n      choice: [1, 2]\n      set:\n"
                        "        drive.amplitude: {times: 4}\n" +
                        tail),
               Contains("mem.yaml:6") && Contains("needs a numeric distribution"));
    CHECK_THAT(error_of(head +
                        "    s:\n      normal: {mean: 1, sd: 0.1}\n      set:\n"
                        "        drive.amplitude: {times: 4}\n" +
                        tail),
               Contains("mem.yaml:7") && Contains("unknown range 'normal'"));
    CHECK_THAT(error_of(head +
                        "    material.mu:\n      uniform: [0.7, 1.4]\n      set:\n"
                        "        drive.amplitude: {times: 4}\n" +
                        tail),
               Contains("mem.yaml:6") && Contains("is named by a word of letters"));
    CHECK_THAT(error_of(head +
                        "    gravity:\n      uniform: [0.7, 1.4]\n      set:\n"
                        "        drive.amplitude: {times: 4}\n" +
                        tail),
               Contains("mem.yaml:6") && Contains("must not be a scene key"));
    CHECK_THAT(error_of(head + "    s:\n      uniform: [0.7, 1.4]\n      set: 3\n" + tail),
               Contains("mem.yaml:8") && Contains("expected a map of dotted scene keys"));
}

TEST_CASE("calibrate block: transition targets and the gamma_n grid", "[study][calibrate]") {
    register_calibration({}, {});
    const std::string head = "calibrate:\n"                             // 4
                             "  factors:\n"                             // 5
                             "    material.mu: {uniform: [0.2, 0.8]}\n" // 6
                             "  targets:\n";                            // 7
    const std::string waves = "  waves: {first: 4, per_wave: 2, max: 2}\n";
    const Sweep s = parse(head +
                          "    - {response: W, crosses: 0, at_gamma_n: 200, ln_sd: 0.26}\n" // 8
                          "    - {response: W, gamma_n: 1e4, value: -0.1, sd: 0.03}\n"      // 9
                          "  gamma_n: [100, 200, 400, 1e4]\n" +                             // 10
                          waves);
    const Calibrate& c = *s.calibrate;
    REQUIRE(c.targets.size() == 2);
    CHECK(c.targets[0].crossing);
    CHECK(c.targets[0].value == 0);
    CHECK(c.targets[0].gamma_n == 200);
    CHECK(c.targets[0].ln_sd == 0.26);
    CHECK_FALSE(c.targets[1].crossing);
    CHECK(c.gamma_grid == std::vector<double>{100, 200, 400, 1e4});
    CHECK(c.gamma_grid_text.back() == "10000");
    CHECK(c.gamma_line == 10);
    const std::string cross = "    - {response: W, crosses: 0, at_gamma_n: 200, ln_sd: 0.26}\n";
    CHECK_THAT(error_of(head + cross + waves),
               Contains("mem.yaml:4") && Contains("missing key 'gamma_n'"));
    CHECK_THAT(error_of(head + "    - {response: W, gamma_n: 1e4, value: 0, sd: 1}\n" +
                        "  gamma_n: [100, 200, 400]\n" + waves),
               Contains("mem.yaml:9") && Contains("a gamma_n grid is for transition targets"));
    CHECK_THAT(error_of(head + cross + "  gamma_n: [100, 400, 200]\n" + waves),
               Contains("mem.yaml:9") && Contains("ascending order, got 200 after 400"));
    CHECK_THAT(error_of(head + cross + "  gamma_n: [100, 200]\n" + waves),
               Contains("mem.yaml:9") && Contains("a list of 3 to 50 numbers"));
    CHECK_THAT(error_of(head + cross + "  gamma_n: [300, 400, 800]\n" + waves),
               Contains("mem.yaml:8") && Contains("at gamma_n 200 lies outside the gamma_n grid"));
    CHECK_THAT(error_of(head +
                        "    - {response: W, crosses: 0, at_gamma_n: 200, ln_sd: 0.26, "
                        "sd: 1}\n" +
                        "  gamma_n: [100, 200, 400]\n" + waves),
               Contains("mem.yaml:8") &&
                   Contains("calibrate.targets[1]: key 'sd' belongs to a value target"));
    CHECK_THAT(error_of(head + "    - {response: W, crosses: 0, at_gamma_n: 200}\n" +
                        "  gamma_n: [100, 200, 400]\n" + waves),
               Contains("mem.yaml:8") && Contains("missing required key 'ln_sd'"));
    CHECK_THAT(error_of(head + "    - {response: W, crosses: 0, at_gamma_n: 200, ln_sd: 0}\n" +
                        "  gamma_n: [100, 200, 400]\n" + waves),
               Contains("mem.yaml:8") &&
                   Contains("key 'calibrate.targets[1].ln_sd': expected a number > 0"));
    CHECK_THAT(error_of(head + cross + cross + "  gamma_n: [100, 200, 400]\n" + waves),
               Contains("mem.yaml:9") && Contains("crossing at gamma_n 200 is already a target"));
    // Wave 1's runs count every gamma_n of the grid: 4 points x 10 gamma_n x 2 replicas x 20^4
    // levels = 1.28e7 > 1e6.
    std::string levels;
    for (const char* k :
         {"material.tangential", "material.clamp", "container.bottom", "material.wall_meff"}) {
        levels += std::string("    ") + k + ": {choice: [";
        for (int i = 0; i < 20; ++i)
            levels += (i ? ", v" : "v") + std::to_string(i);
        levels += "]}\n";
    }
    CHECK_THAT(error_of("calibrate:\n  factors:\n    material.mu: {uniform: [0.2, 0.8]}\n" +
                        levels + "  targets:\n" + cross +
                        "  gamma_n: [100, 150, 200, 250, 300, 350, 400, 450, 500, 550]\n" + waves),
               Contains("10 gamma_n x 2 replicas") && Contains("more than the 1000000"));
}
