// Sweep files (study/sweep/sweep.hpp): expansion order of products, zips and their mix; exact
// linspace/logspace endpoints; seeds and ids that depend only on a run's own parameters (a sweep
// that grows keeps its runs), survive reformatting and change with any scene parameter; and the
// messages for bad input.

#include "study/sweep/sweep.hpp"

#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/source_error.hpp"
#include "study/design/hash.hpp"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>

using namespace gs::study;
using Catch::Contains;

namespace {

const std::string data = std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/";

/// A sweep text on the tiny test scene; `body` follows the required keys (lines 4 on).
std::string sweep_text(const std::string& body, const std::string& scene = "tiny_scene.yaml") {
    return "name: t\nscene: " + scene + "\nseed: 11\n" + body;
}

std::vector<RunSpec> runs_of(const std::string& body,
                             const std::string& scene = "tiny_scene.yaml") {
    return expand(parse_sweep(sweep_text(body, scene), data + "mem.yaml"));
}

/// The InputError message of parsing and expanding `body`.
std::string error_of(const std::string& body, const std::string& scene = "tiny_scene.yaml") {
    try {
        runs_of(body, scene);
    } catch (const gs::InputError& e) {
        return e.what();
    }
    return "no error";
}

std::string param(const RunSpec& r, const std::string& key) {
    for (const auto& [k, v] : r.params)
        if (k == key) return RunSpec::display(v);
    return "?";
}

} // namespace

TEST_CASE("study: hashes are the documented FNV-1a and SplitMix64", "[study]") {
    CHECK(fnv1a64("") == 0xcbf29ce484222325ULL);
    CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
    CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
    CHECK(hex16(0x0123456789abcdefULL) == "0123456789abcdef");
    // Pinned: a change here changes every seed and run id of every study.
    CHECK(derive_seed(42, 0, "name: \"x\"\n") == 6593553132117640289ULL);
    CHECK(derive_seed(42, 1, "name: \"x\"\n") != derive_seed(42, 0, "name: \"x\"\n"));
    CHECK(run_id("x", 1) != run_id("x", 2));
}

TEST_CASE("study: a product expands with the first axis slowest and replicas innermost",
          "[study]") {
    const auto runs = runs_of("replicas: 2\nvary:\n  material.gamma_n: [100, 200]\n"
                              "  material.mu: {values: [0.1, 0.2, 0.3]}\n");
    REQUIRE(runs.size() == 12);
    const char* g[] = {"100", "200"};
    const char* m[] = {"0.1", "0.2", "0.3"};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        CHECK(runs[i].index == i);
        CHECK(param(runs[i], "material.gamma_n") == g[i / 6]);
        CHECK(param(runs[i], "material.mu") == m[(i / 2) % 3]);
        CHECK(runs[i].replica == static_cast<int>(i % 2));
        CHECK(runs[i].scene.material.gamma_n == std::stod(g[i / 6]));
        CHECK(runs[i].scene.seed == runs[i].seed);
    }
    std::set<std::string> ids;
    std::set<std::uint64_t> seeds;
    for (const RunSpec& r : runs) {
        ids.insert(r.id);
        seeds.insert(r.seed);
    }
    CHECK(ids.size() == 12);
    CHECK(seeds.size() == 12);
}

TEST_CASE("study: a zip group pairs values, a product of zips and axes mixes both", "[study]") {
    const auto zipped = runs_of("zip:\n  - material.gamma_n: [100, 200, 300]\n"
                                "    material.mu: [0.1, 0.2, 0.3]\n");
    REQUIRE(zipped.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(param(zipped[i], "material.gamma_n") == std::to_string(100 * (i + 1)));
        CHECK(zipped[i].scene.material.mu == Approx(0.1 * static_cast<double>(i + 1)));
    }

    // vary axis x zip group 1 x zip group 2: 2 x 3 x 2 points.
    const auto mixed = runs_of("vary:\n  drive.frequency: [10, 12]\n"
                               "zip:\n  - material.gamma_n: [100, 200, 300]\n"
                               "    material.mu: [0.1, 0.2, 0.3]\n"
                               "  - integrator.scheme: [verlet, gear6]\n"
                               "    integrator.dt: [2.0e-5, 1.0e-5]\n");
    REQUIRE(mixed.size() == 12);
    for (std::size_t i = 0; i < mixed.size(); ++i) {
        const RunSpec& r = mixed[i];
        CHECK(r.scene.drive.frequency == (i < 6 ? 10 : 12));
        const std::size_t z1 = (i / 2) % 3, z2 = i % 2;
        CHECK(r.scene.material.gamma_n == 100.0 * static_cast<double>(z1 + 1));
        CHECK(r.scene.material.mu == Approx(0.1 * static_cast<double>(z1 + 1)));
        CHECK(r.scene.integrator.kind ==
              (z2 == 0 ? gs::engine::IntegratorKind::verlet : gs::engine::IntegratorKind::gear6));
        CHECK(r.scene.integrator.dt == (z2 == 0 ? 2.0e-5 : 1.0e-5));
    }
    CHECK(mixed.front().params.size() == 5);
}

TEST_CASE("study: logspace and linspace hit their endpoints exactly", "[study]") {
    const auto log = runs_of("vary:\n  material.gamma_n: {logspace: [50, 10000, 30]}\n");
    REQUIRE(log.size() == 30);
    CHECK(log.front().scene.material.gamma_n == 50.0);
    CHECK(log.back().scene.material.gamma_n == 10000.0);
    CHECK(param(log.front(), "material.gamma_n") == "50");
    CHECK(param(log.back(), "material.gamma_n") == "10000");
    for (std::size_t i = 1; i < log.size(); ++i) {
        const double ratio = log[i].scene.material.gamma_n / log[i - 1].scene.material.gamma_n;
        CHECK(ratio == Approx(std::pow(200.0, 1.0 / 29)).epsilon(1e-10));
    }
    const auto lin = runs_of("vary:\n  material.mu: {linspace: [0.1, 0.5, 5]}\n");
    REQUIRE(lin.size() == 5);
    const double want[] = {0.1, 0.2, 0.3, 0.4, 0.5};
    for (std::size_t i = 0; i < 5; ++i)
        CHECK(lin[i].scene.material.mu ==
              want[i]); // rounded to 12 digits: exactly 0.3, not 0.30..04
    // Integer keys take integral linspace points; one point needs equal endpoints.
    const auto cyc = runs_of("vary:\n  schedule.averaged_cycles: {linspace: [2, 6, 3]}\n");
    CHECK(cyc[1].scene.schedule.averaged_cycles == 4);
    CHECK(runs_of("vary:\n  material.mu: {linspace: [0.3, 0.3, 1]}\n").size() == 1);
}

TEST_CASE("study: a growing sweep keeps the seeds and ids of its existing runs", "[study]") {
    const auto small = runs_of("replicas: 2\nvary:\n  material.gamma_n: [100, 1000]\n");
    // More points, a third replica and a new axis whose only value is the scene's own.
    const auto grown = runs_of("replicas: 3\nvary:\n  material.gamma_n: [100, 300, 1000]\n"
                               "  material.mu: [0.5]\n");
    REQUIRE(grown.size() == 9);
    std::map<std::pair<std::string, int>, const RunSpec*> by_point;
    for (const RunSpec& r : grown)
        by_point[{param(r, "material.gamma_n"), r.replica}] = &r;
    std::size_t moved = 0;
    for (const RunSpec& r : small) {
        const RunSpec* g = by_point.at({param(r, "material.gamma_n"), r.replica});
        moved += g->index != r.index; // another position in the list...
        CHECK(g->seed == r.seed);     // ...but the same run
        CHECK(g->id == r.id);
        CHECK(g->canonical == r.canonical);
    }
    CHECK(moved == 2);
    // The master seed changes every seed, and so every id.
    const auto other = expand(parse_sweep(
        "name: t\nscene: tiny_scene.yaml\nseed: 12\nreplicas: 2\nvary:\n  material.gamma_n: "
        "[100, 1000]\n",
        data + "mem.yaml"));
    for (std::size_t i = 0; i < small.size(); ++i) {
        CHECK(other[i].seed != small[i].seed);
        CHECK(other[i].id != small[i].id);
    }
}

TEST_CASE("study: ids and seeds ignore formatting, key order and number spelling", "[study]") {
    const auto a = runs_of("replicas: 2\nvary:\n  material.gamma_n: [1000, 2000]\n"
                           "  drive.frequency: [10]\n");
    // Reformatted scene (flow maps, other key order, 1e8 spelled out, comments dropped), the axes
    // in another order and the numbers spelled differently.
    const auto b = runs_of("replicas: 2\nvary:\n  drive.frequency: {values: [1.0e1]}\n"
                           "  material.gamma_n: {values: [1e3, 2.0e3]}\n",
                           "tiny_scene_reformatted.yaml");
    REQUIRE(a.size() == b.size());
    std::map<std::string, std::uint64_t> seeds;
    for (const RunSpec& r : a)
        seeds[r.id] = r.seed;
    for (const RunSpec& r : b) {
        REQUIRE(seeds.contains(r.id));
        CHECK(seeds[r.id] == r.seed);
    }
}

TEST_CASE("study: any change of a scene parameter changes the run id", "[study]") {
    const Sweep sw = parse_sweep(sweep_text(""), data + "mem.yaml");
    const RunSpec base = expand(sw).at(0);
    const std::map<std::string, std::string> flip = {
        {"true", "false"},     {"false", "true"},       {"gear6", "verlet"}, {"verlet", "gear6"},
        {"zero", "none"},      {"haff_werner", "none"}, {"pair", "grain"},   {"\"tiny\"", "tiny2"},
        {"none", "collision"}, {"same", "0.5"},         {"sphere", "disc"},  {"uy", "ux"}};
    std::size_t changed = 0;
    for (const std::string& key : scene_keys()) {
        // The canonical scene with this key's value altered (set in the tree, so that keys the
        // canonical text leaves out at their defaults are covered too).
        const std::string v = gs::engine::canonical_value_of(base.scene, key);
        std::string nv;
        if (key == "material.rolling") {
            nv = "constant_torque"; // default none (the flip table's none is probe.kind's)
        } else if (key == "container.bottom") {
            nv = "flat"; // default particles
        } else if (key == "container.bottom_radii.min") {
            nv = "0.5"; // default same (wall_radii.min 0.6)
        } else if (key == "container.bottom_radii.max") {
            nv = "2.0"; // default same (wall_radii.max 1.4)
        } else if (key == "container.bottom_gap") {
            nv = "0.1"; // default same (wall_gap 0), below grains.radii.min / 2
        } else if (key == "schedule.stop.rule") {
            nv = "se"; // default none; a rule needs a region and two blocks (set below)
        } else if (flip.contains(v)) {
            nv = flip.at(v);
        } else {
            const double x = std::stod(v);
            nv = std::to_string(x == std::floor(x) && x < 1e6 ? x + 1 : x * 0.75);
            if (key == "guard.max_overlap_fraction") nv = "0.5"; // default 1.5, in (0, 2]
            if (key == "container.wall_gap") nv = "0.25";        // default 0, below R_min
            if (key == "schedule.snapshot_phase") nv = "0.25";   // default 0, in [0, 1)
            if (key == "grains.start_overlap") nv = "0.5";       // default 0, in [0, 1)
            if (key == "seed") nv = "12345";
        }
        YAML::Node root = YAML::Load(base.canonical);
        std::vector<YAML::Node> chain{root};
        for (std::size_t start = 0;;) {
            const std::size_t dot = key.find('.', start);
            const std::string part =
                key.substr(start, dot == std::string::npos ? dot : dot - start);
            if (dot == std::string::npos) {
                chain.back()[part] = nv;
                break;
            }
            if (!chain.back()[part]) chain.back()[part] = YAML::Node(YAML::NodeType::Map);
            chain.push_back(chain.back()[part]);
            start = dot + 1;
        }
        if (key == "schedule.stop.rule") {
            root["schedule"]["averaged_cycles"] = "4";
            root["output"]["block_cycles"] = "2";
            for (const char* k : {"x_max", "y_max", "min_cycles"})
                root["schedule"]["stop"][k] = "4";
        }
        YAML::Emitter emit;
        emit << root;
        const std::string text = emit.c_str();
        const bool altered = !v.empty() && nv != v;
        REQUIRE(altered);
        gs::engine::Scene s;
        try {
            s = gs::engine::parse_scene(text, "altered.yaml");
        } catch (const gs::InputError& e) {
            FAIL_CHECK(key << ": " << e.what());
            continue;
        }
        const std::string canon = gs::engine::to_canonical_yaml(s);
        INFO(key);
        // How a run is carried out, never its results (docs/studies.md, Checkpoints): the one
        // key that must not change the id.
        if (key == "schedule.checkpoint_every")
            CHECK(run_id(canon, gs::engine::build::model_version) == base.id);
        else
            CHECK(run_id(canon, gs::engine::build::model_version) != base.id);
        ++changed;
    }
    CHECK(changed == scene_keys().size());
    CHECK(scene_keys().size() >= 40);
}

TEST_CASE("study: scene_keys lists the schema's leaf keys", "[study]") {
    for (const std::string& k : scene_keys())
        CHECK(gs::engine::is_scene_key(k));
    CHECK(scene_keys().front() == "name");
}

TEST_CASE("study: bad sweep files name the file, line, key and what was expected", "[study]") {
    const std::string f = data + "mem.yaml";
    CHECK_THAT(error_of("replica: 2\n"),
               Contains(f + ":4: unknown key 'replica'; accepted keys at the top level: name"));
    CHECK_THAT(error_of("vary:\n  material.gama_n: [1, 2]\n"),
               Contains(f + ":5: axis 'material.gama_n': not a scene key (did you mean "
                            "'material.gamma_n'?)"));
    CHECK_THAT(error_of("vary:\n  gamma_n: [1, 2]\n"),
               Contains("did you mean 'material.gamma_n'?"));
    CHECK_THAT(error_of("vary:\n  grains.radii: [1, 2]\n"),
               Contains(f + ":5: axis 'grains.radii': expected a scene key naming one value, got "
                            "the map 'grains.radii'"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: []\n"),
               Contains(f + ":5: axis 'material.gamma_n': expected a non-empty sequence of "
                            "values, got an empty sequence"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: 5\n"),
               Contains(f + ":5: axis 'material.gamma_n': expected values: [v, ...]"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {values: [1, [2]]}\n"),
               Contains("axis 'material.gamma_n' value 2: expected a scalar, got a sequence"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {linspace: [1, 2]}\n"),
               Contains(f + ":5: axis 'material.gamma_n' linspace: expected [first, last, "
                            "count], got a sequence of 2"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {linspace: [1, x, 3]}\n"),
               Contains("axis 'material.gamma_n' linspace last: expected a number, got 'x'"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {logspace: [-1, 10, 3]}\n"),
               Contains("logspace: expected endpoints > 0, got -1 and 10"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {logspace: [1, 10, 0]}\n"),
               Contains("logspace count: expected an integer in [1, 1000000], got '0'"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {linspace: [1, 10, 1]}\n"),
               Contains("a count of 1 needs first == last"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {steps: [1, 10]}\n"),
               Contains(f + ":5: axis 'material.gamma_n': unknown form 'steps'"));
    CHECK_THAT(error_of("zip:\n  - material.gamma_n: [1, 2, 3]\n    material.mu: [0.1, 0.2]\n"),
               Contains(f + ":5: zip group 1: expected axes of equal length, got "
                            "'material.gamma_n' with 3 values and 'material.mu' with 2"));
    CHECK_THAT(error_of("zip: {a: 1}\n"), Contains(f + ":4: key 'zip': expected a sequence"));
    CHECK_THAT(error_of("replicas: 0\n"),
               Contains(f + ":4: key 'replicas': expected an integer in [1, 1000000], got '0'"));
    CHECK_THAT(error_of("replicas: -2\n"), Contains("got '-2'"));
    CHECK_THAT(error_of("replicas: two\n"), Contains("got 'two'"));
    CHECK_THAT(error_of("", "no_such.yaml"),
               Contains(f + ":2: key 'scene': cannot read scene file '" + data +
                        "no_such.yaml': No such file or directory"));
    CHECK_THAT(error_of("", "bad"), Contains(":2: key 'scene': cannot read scene file '" + data +
                                             "bad': it is a directory"));
    CHECK_THAT(error_of("", "../bad/bad_gamma.yaml"),
               Contains("bad_gamma.yaml:22: key 'material.gamma_n': expected a number >= 0"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: [100, -3]\n"),
               Contains(f + ":5: axis 'material.gamma_n' value '-3': " + data +
                        "tiny_scene.yaml:21: key 'material.gamma_n': expected a number >= 0, "
                        "got '-3'"));
    CHECK_THAT(error_of("vary:\n  schedule.averaged_cycles: {linspace: [2, 3, 3]}\n"),
               Contains("axis 'schedule.averaged_cycles' value '2.5'"));
    CHECK_THAT(error_of("vary:\n  material.mu: [0.1]\nzip:\n  - material.mu: [0.2]\n"),
               Contains(f + ":7: axis 'material.mu' given twice (first on line 5)"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: [1000, 1e3]\n"),
               Contains(f + ":5: axis 'material.gamma_n': the values '1000' and '1e3' give the "
                            "same run"));
    CHECK_THAT(error_of("vary:\n  seed: [1, 2]\n"),
               Contains(f + ":5: axis 'seed': the seed is not set or varied directly; use "
                            "'replicas'"));
    CHECK_THAT(error_of("set:\n  seed: 3\n"),
               Contains(f + ":5: set 'seed': the seed is not set or varied directly"));
    CHECK_THAT(error_of("set:\n  material.gama_n: 3\n"),
               Contains(f + ":5: set 'material.gama_n': not a scene key (did you mean "
                            "'material.gamma_n'?)"));
    CHECK_THAT(error_of("set:\n  material.gamma_n: [3]\n"),
               Contains(f + ":5: set 'material.gamma_n': expected a scalar value, got a "
                            "sequence of 1"));
    CHECK_THAT(error_of("set:\n  material.gamma_n: -3\n"),
               Contains(f + ":5: set 'material.gamma_n' value '-3': "));
    CHECK_THAT(error_of("set:\n  material.mu: 0.1\nvary:\n  material.mu: [0.2]\n"),
               Contains(f + ":7: axis 'material.mu' given twice (first on line 5)"));
    CHECK_THAT(error_of("set: []\n"), Contains(f + ":4: key 'set': expected a map"));
    CHECK_THAT(error_of("vary: {}\n"), Contains(f + ":4: key 'vary': expected a map"));
    CHECK_THAT(error_of("output: ''\n"), Contains(f + ":4: key 'output': expected a folder path"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: [1, 2\n"), Contains("YAML syntax error"));
    CHECK_THAT(error_of("seed: 3\n"),
               Contains(f + ":4: duplicate key 'seed' (first given on line 3)"));

    auto parse_error = [&](const std::string& text) {
        try {
            parse_sweep(text, f);
        } catch (const gs::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(parse_error("name: t\nscene: tiny_scene.yaml\n"),
               Contains(f + ":1: missing required key 'seed'"));
    CHECK_THAT(parse_error("scene: tiny_scene.yaml\nseed: 1\n"),
               Contains("missing required key 'name'"));
    CHECK_THAT(parse_error("name: a b\nscene: tiny_scene.yaml\nseed: 1\n"),
               Contains(f + ":1: key 'name': expected a name of letters, digits"));
    CHECK_THAT(parse_error("name: t\nscene: tiny_scene.yaml\nseed: -1\n"),
               Contains(f + ":3: key 'seed': expected a non-negative integer, got '-1'"));
    CHECK_THAT(parse_error(""), Contains(f + ":1: expected a map of sweep keys"));
    CHECK_THAT(parse_error("- 1\n"), Contains(f + ":1: expected a map of sweep keys"));
}

TEST_CASE("study: sweep numbers are lexed as the scene's: one sign at most", "[study]") {
    // "+-1" was once taken for -1 by the sweep reader and refused by the scene reader.
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {linspace: [+-1, 10, 3]}\n"),
               Contains("axis 'material.gamma_n' linspace first: expected a number, got '+-1'"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: {linspace: [1, 10, +-3]}\n"),
               Contains("linspace count: expected an integer in [1, 1000000], got '+-3'"));
    CHECK_THAT(error_of("replicas: +-2\n"), Contains("key 'replicas'") && Contains("got '+-2'"));
    CHECK_THAT(error_of("vary:\n  material.gamma_n: [+-1]\n"),
               Contains("axis 'material.gamma_n' value '+-1': ") &&
                   Contains("key 'material.gamma_n': expected a number >= 0, got '+-1'"));
    const auto runs = runs_of("vary:\n  material.gamma_n: {linspace: [+10, +30, 3]}\n");
    REQUIRE(runs.size() == 3);
    CHECK(param(runs[0], "material.gamma_n") == "10");
    CHECK(param(runs[2], "material.gamma_n") == "30");
}

TEST_CASE("study: a scene error is attributed by its key, not by its message", "[study]") {
    const std::string f = data + "mem.yaml";
    try {
        runs_of("set:\n  material.mu: 0.2\nvary:\n  material.gamma_n: [100, -3]\n");
        FAIL("no error");
    } catch (const gs::text::SourceError& e) {
        CHECK(e.file() == f);
        CHECK(e.line() == 7);
        CHECK(e.key() == "material.gamma_n");
        CHECK_THAT(e.message(), Catch::StartsWith("axis 'material.gamma_n' value '-3': " + data +
                                                  "tiny_scene.yaml:21: key 'material.gamma_n'"));
    }
    // grains.radii.max below the scene's min: the error is about grains.radii.min (and mentions
    // grains.radii.max in its expectation), so it names the run rather than the axis's value.
    CHECK_THAT(error_of("vary:\n  grains.radii.max: [0.1]\n"),
               Contains(f + ":5: the run grains.radii.max=0.1: ") &&
                   Contains("key 'grains.radii.min': expected a number <= grains.radii.max"));
}

TEST_CASE("study: `set` fixes values for every run, values display in short form", "[study]") {
    const auto runs = runs_of("set:\n  integrator.dt: 4.0e-4\n  guard.max_overlap_fraction: 1\n"
                              "vary:\n  material.gamma_n: [1.0e2, 0.5e4]\n");
    REQUIRE(runs.size() == 2);
    for (const RunSpec& r : runs) {
        CHECK(r.scene.integrator.dt == 4.0e-4);
        CHECK(r.scene.guard.max_overlap_fraction == 1.0);
        CHECK(r.params.size() == 1); // fixed values are no columns
    }
    CHECK(runs[0].label() == "material.gamma_n=100 replica=0");
    CHECK(param(runs[1], "material.gamma_n") == "5000");
    // The same scene through `set` or the base file: the same run.
    const auto base = runs_of("vary:\n  material.gamma_n: [100]\n");
    const auto same = runs_of("set:\n  material.mu: 0.5\nvary:\n  material.gamma_n: [100]\n");
    CHECK(base[0].id == same[0].id);
    CHECK(base[0].seed == same[0].seed);
    CHECK(RunSpec::display("0.00040000000000000002") == "0.0004");
    CHECK(RunSpec::display("1.0000000000000001e-05") == "1e-05");
    char canonical[32];
    std::snprintf(canonical, sizeof canonical, "%.17g", 60.1846146447);
    CHECK(RunSpec::display(canonical) == "60.1846146447");
    CHECK(RunSpec::display("0") == "0");
    CHECK(RunSpec::display("10000") == "10000");
    CHECK(RunSpec::display("1e+20") == "1e+20");
    CHECK(RunSpec::display("verlet") == "verlet");
}

TEST_CASE("study: defaults, the analysis block and sweep detection", "[study]") {
    const Sweep sw =
        parse_sweep(sweep_text("analysis:\n  anything: [goes, here]\n"), data + "mem.yaml");
    CHECK(sw.output == "results/t");
    CHECK(sw.output_line == 0);
    CHECK(sw.replicas == 1);
    CHECK(sw.points() == 1);
    CHECK(expand(sw).size() == 1);
    CHECK(sw.text.find("anything: [goes, here]") != std::string::npos);
    const Sweep out = parse_sweep(sweep_text("output: elsewhere/x\n"), data + "mem.yaml");
    CHECK(out.output == "elsewhere/x");
    CHECK(out.output_line == 4);
    CHECK(is_sweep_file(data + "tiny.yaml"));
    CHECK(is_sweep_file(data + "bad/syntax.yaml"));
    CHECK_FALSE(is_sweep_file(data + "tiny_scene.yaml"));
    CHECK_FALSE(is_sweep_file(data + "no_such_file.yaml"));
    CHECK(is_sweep_file(std::string(GS_SOURCE_DIR) + "/studies/sweeps/damping.yaml"));
}

TEST_CASE("study: the shipped damping sweeps expand to 30 x 3 runs over [50, 10000]", "[study]") {
    for (const char* name : {"damping", "damping-small"}) {
        const Sweep sw =
            load_sweep(std::string(GS_SOURCE_DIR) + "/studies/sweeps/" + name + ".yaml");
        const auto runs = expand(sw);
        INFO(name);
        CHECK(sw.name == name);
        CHECK(sw.output == std::string("results/") + name);
        REQUIRE(runs.size() == 90);
        CHECK(runs.front().scene.material.gamma_n == 50.0);
        CHECK(runs.back().scene.material.gamma_n == 10000.0);
        CHECK(sw.keys() == std::vector<std::string>{"material.gamma_n"});
    }
}
