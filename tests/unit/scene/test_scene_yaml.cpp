// Scene files (engine/scene/scene_yaml.hpp): the shipped scenes parse into the right fields,
// defaults fill the rest, the canonical text is a fixed point independent of formatting, and each
// kind of bad input names the file, line, dotted key and what was expected.

#include "engine/scene/scene_yaml.hpp"

#include "engine/core/errors.hpp"
#include "engine/scene/scene_schema.hpp"
#include "engine/text/source_error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>

using namespace gs::engine;
using Catch::Contains;

namespace {

// A valid scene with only the required keys (plus name and clamp); line numbers below refer to it.
const std::string base = R"(name: base
seed: 7
container:
  width: 30
  wall_height: 40
grains:
  count: 150
  radii: {min: 0.6, max: 1.4}
  density: 2.0
material:
  y_eff: 1.0e8
  gamma_n: 1.0e3
  clamp: zero
drive:
  amplitude: 4
  frequency: 10
integrator:
  scheme: verlet
  dt: 2.0e-5
schedule:
  transient_cycles: 3
  averaged_cycles: 6
)";

/// `text` with the single occurrence of `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    return text.replace(at, from.size(), to);
}

/// The InputError message of parsing `text` as "bad.yaml".
std::string error_of(const std::string& text) {
    try {
        parse_scene(text, "bad.yaml");
    } catch (const gs::InputError& e) {
        return e.what();
    }
    FAIL("no InputError for:\n" << text);
    return {};
}

const std::string scenes_dir = std::string(GS_SOURCE_DIR) + "/studies/scenes/";

} // namespace

TEST_CASE("scene_yaml: paper.yaml is the paper's system") {
    const Scene s = load_scene(scenes_dir + "paper.yaml");
    CHECK(s.source == scenes_dir + "paper.yaml");
    CHECK(s.name == "paper");
    CHECK(s.seed == 1);
    CHECK(s.container.width == 100.0);
    CHECK(s.container.wall_height == 120.0);
    CHECK(s.container.wall_radii.min == 0.6);
    CHECK(s.container.wall_radii.max == 1.4);
    CHECK(s.container.flat_backing);
    CHECK(s.grains.count == 1000);
    CHECK(s.grains.radii.min == 0.6);
    CHECK(s.grains.radii.max == 1.4);
    CHECK(s.grains.density == 2.0);
    CHECK(s.grains.inertia_factor == 0.4);
    CHECK(s.material.y_eff == 1.0e8);
    CHECK(s.material.gamma_n == 1.0e3);
    CHECK(s.material.gamma_s == 1.0e3);
    CHECK(s.material.mu == 0.5);
    CHECK(s.material.clamp == ClampPolicy::zero);
    CHECK(s.material.tangential == TangentialLaw::haff_werner);
    CHECK(s.material.wall_meff == WallMeff::pair);
    CHECK(s.gravity == 981.0);
    CHECK(s.drive.amplitude == 4.0);
    CHECK(s.drive.frequency == 10.0);
    CHECK(s.integrator.kind == IntegratorKind::verlet);
    CHECK_FALSE(s.integrator.dt_auto);
    CHECK(s.integrator.dt ==
          3.0e-5); // the accuracy study's choice (docs/validation.md, "Accuracy and cost")
    CHECK(s.schedule.settle.gamma_n == 1.0e4);
    CHECK(s.schedule.settle.v_rest == 1.0);
    CHECK(s.schedule.settle.check_interval == 0.01);
    CHECK(s.schedule.settle.max_time == 10.0);
    CHECK(s.schedule.transient_cycles == 50);
    CHECK(s.schedule.averaged_cycles == 200);
    CHECK(s.schedule.snapshots_per_cycle == 2);
    CHECK(s.output.field_cell == 2.0);
    CHECK(s.output.field_height == 100.0);
    CHECK(s.output.ledger);
    CHECK(s.output.snapshot_every == 0);
    CHECK(s.guard.max_height == 1.0e5);
}

TEST_CASE("scene_yaml: small.yaml is the small version") {
    const Scene s = load_scene(scenes_dir + "small.yaml");
    CHECK(s.name == "small");
    CHECK(s.grains.count == 150);
    CHECK(s.container.width == 30.0);
    CHECK(s.container.wall_height == 40.0);
    CHECK(s.output.field_height == 40.0);
    CHECK(s.output.field_cell == 2.0);
    CHECK(s.schedule.transient_cycles == 3);
    CHECK(s.schedule.averaged_cycles == 6);
    CHECK(s.integrator.kind == IntegratorKind::verlet);
    CHECK(s.integrator.dt == 2.0e-5);
    // Same physics as the paper's scene.
    const Scene paper = load_scene(scenes_dir + "paper.yaml");
    CHECK(s.material.y_eff == paper.material.y_eff);
    CHECK(s.material.gamma_n == paper.material.gamma_n);
    CHECK(s.material.gamma_s == paper.material.gamma_s);
    CHECK(s.material.mu == paper.material.mu);
    CHECK(s.grains.radii.min == paper.grains.radii.min);
    CHECK(s.grains.radii.max == paper.grains.radii.max);
    CHECK(s.grains.density == paper.grains.density);
    CHECK(s.drive.frequency == paper.drive.frequency);
    CHECK(s.gravity == paper.gravity);
    // Same dimensionless velocity A 2 pi f / sqrt(L g) as the paper's box (0.80), to 1 % (the
    // amplitude is given to 3 digits).
    auto velocity = [](const Scene& x) {
        return x.drive.amplitude * 2 * M_PI * x.drive.frequency /
               std::sqrt(x.container.width * x.gravity);
    };
    CHECK(velocity(s) == Approx(velocity(paper)).epsilon(0.01));
}

TEST_CASE("scene_yaml: given values land in their fields, the rest take the defaults") {
    const Scene s = parse_scene(base, "base.yaml");
    const Scene d;
    CHECK(s.source == "base.yaml");
    CHECK(s.name == "base");
    CHECK(s.seed == 7);
    CHECK(s.container.width == 30.0);
    CHECK(s.container.wall_height == 40.0);
    CHECK(s.grains.count == 150);
    CHECK(s.grains.radii.min == 0.6);
    CHECK(s.grains.radii.max == 1.4);
    CHECK(s.material.gamma_n == 1000.0);
    CHECK(s.integrator.kind == IntegratorKind::verlet);
    CHECK(s.schedule.transient_cycles == 3);
    CHECK(s.schedule.averaged_cycles == 6);

    CHECK(s.container.wall_radii.min == d.container.wall_radii.min);
    CHECK(s.container.wall_radii.max == d.container.wall_radii.max);
    CHECK(s.container.flat_backing == d.container.flat_backing);
    CHECK(s.grains.inertia_factor == d.grains.inertia_factor);
    CHECK(s.material.gamma_s == d.material.gamma_s);
    CHECK(s.material.mu == d.material.mu);
    CHECK(s.material.tangential == d.material.tangential);
    CHECK(s.material.wall_meff == d.material.wall_meff);
    CHECK(s.gravity == d.gravity);
    CHECK(s.integrator.dt_fraction == d.integrator.dt_fraction);
    CHECK(s.neighbor.skin == d.neighbor.skin);
    CHECK(s.schedule.settle.gamma_n == d.schedule.settle.gamma_n);
    CHECK(s.schedule.settle.max_time == d.schedule.settle.max_time);
    CHECK(s.schedule.snapshots_per_cycle == d.schedule.snapshots_per_cycle);
    CHECK(s.output.field_cell == d.output.field_cell);
    CHECK(s.output.block_cycles == d.output.block_cycles);
    CHECK(s.output.ledger == d.output.ledger);
    CHECK(s.guard.max_overlap_fraction == d.guard.max_overlap_fraction);
    CHECK(s.guard.max_height == d.guard.max_height);

    // Optional keys given explicitly, including partial nested maps.
    const Scene t = parse_scene(
        with(base, "  averaged_cycles: 6\n", "  averaged_cycles: 6\n  settle: {max_time: 3}\n") +
            "output: {ledger: false, snapshot_every: 5}\n",
        "t.yaml");
    CHECK(t.schedule.settle.max_time == 3.0);
    CHECK(t.schedule.settle.v_rest == d.schedule.settle.v_rest);
    CHECK_FALSE(t.output.ledger);
    CHECK(t.output.snapshot_every == 5);
    CHECK(t.output.field_cell == d.output.field_cell);
}

TEST_CASE("scene_yaml: dt auto sets dt_auto, a number clears it") {
    const Scene a = parse_scene(with(base, "dt: 2.0e-5", "dt: auto"), "a.yaml");
    CHECK(a.integrator.dt_auto);
    const Scene q = parse_scene(with(base, "dt: 2.0e-5", "dt: \"auto\""), "q.yaml");
    CHECK(q.integrator.dt_auto);
    const Scene n = parse_scene(with(base, "dt: 2.0e-5", "dt: 1e-5"), "n.yaml");
    CHECK_FALSE(n.integrator.dt_auto);
    CHECK(n.integrator.dt == 1e-5);
    CHECK_THAT(to_canonical_yaml(a), Contains("\n  dt: auto\n"));
    CHECK(parse_scene(to_canonical_yaml(a), "c.yaml").integrator.dt_auto);
}

TEST_CASE("scene_yaml: canonical text is complete, ordered and a fixed point") {
    for (const std::string file : {"paper.yaml", "small.yaml"}) {
        const Scene s = load_scene(scenes_dir + file);
        const std::string text = to_canonical_yaml(s);
        CHECK(to_canonical_yaml(parse_scene(text, "canonical.yaml")) == text);
    }
    const std::string text = to_canonical_yaml(parse_scene(base, "base.yaml"));
    CHECK(to_canonical_yaml(parse_scene(text, "canonical.yaml")) == text);
    // Every key, defaults filled in, in schema order, two-space indentation; the keys added after
    // model version 1 (probe, the model options) are left out at their defaults.
    std::string keys;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        keys += line.substr(0, line.find(':') + 1) + "\n";
    }
    CHECK(keys == "name:\nseed:\ncontainer:\n  width:\n  wall_height:\n  wall_radii:\n"
                  "    min:\n    max:\n  flat_backing:\ngrains:\n  count:\n  radii:\n"
                  "    min:\n    max:\n  density:\n  inertia_factor:\nmaterial:\n"
                  "  y_eff:\n  gamma_n:\n  gamma_s:\n  mu:\n  clamp:\n  tangential:\n"
                  "  wall_meff:\ngravity:\ndrive:\n"
                  "  amplitude:\n  frequency:\nintegrator:\n  scheme:\n  dt:\n  dt_fraction:\n"
                  "neighbor:\n  skin:\nschedule:\n  settle:\n    gamma_n:\n    v_rest:\n"
                  "    check_interval:\n    max_time:\n  transient_cycles:\n  averaged_cycles:\n"
                  "  snapshots_per_cycle:\noutput:\n  field_cell:\n  field_height:\n"
                  "  block_cycles:\n  ledger:\n  snapshot_every:\nguard:\n"
                  "  max_overlap_fraction:\n  max_height:\n");
    // Values as given, doubles as %.17g, strings quoted, enums by name.
    CHECK(
        text.starts_with("name: \"base\"\nseed: 7\ncontainer:\n  width: 30\n  wall_height: 40\n"));
    CHECK_THAT(text, Contains("\ngrains:\n  count: 150\n  radii:\n    min: 0.59999999999999998\n"
                              "    max: 1.3999999999999999\n  density: 2\n"));
    CHECK_THAT(text, Contains("\nmaterial:\n  y_eff: 100000000\n  gamma_n: 1000\n"));
    CHECK_THAT(text, Contains("\n  clamp: zero\n"));
    CHECK_THAT(text, Contains("\n  scheme: verlet\n  dt: 2.0000000000000002e-05\n"));
    // Defaults come from Scene's own values.
    const Scene d;
    char expected[64];
    std::snprintf(expected, sizeof expected, "\n  max_overlap_fraction: %.17g\n",
                  d.guard.max_overlap_fraction);
    CHECK_THAT(text, Contains(expected));
    std::snprintf(expected, sizeof expected, "\n  inertia_factor: %.17g\n",
                  d.grains.inertia_factor);
    CHECK_THAT(text, Contains(expected));
    CHECK(text.find("base.yaml") == std::string::npos);
    CHECK(text.find("source") == std::string::npos);
}

TEST_CASE("scene_yaml: reformatting a scene does not change its canonical text") {
    // The base scene in flow style, other key order, comments, other number spellings, and
    // some defaults spelled out.
    const std::string reformatted = R"(# same scene
schedule: {averaged_cycles: 6, transient_cycles: 3}
integrator: {dt: 0.00002, scheme: "verlet"}
drive: {frequency: 10.0, amplitude: 4.0e0}   # cm, Hz
material:
  clamp: 'zero'
  gamma_n: 1000.0
  mu: 0.5
  y_eff: 100000000
grains:
  density: 2
  radii:
    max: 1.4
    min: 6e-1
  count: 1.5e2
container: {wall_height: 40, width: +30.0}
seed: 7
name: 'base'
guard: {max_height: 1e5}
)";
    CHECK(to_canonical_yaml(parse_scene(reformatted, "r.yaml")) ==
          to_canonical_yaml(parse_scene(base, "base.yaml")));
    // A value that differs in the last bit gives a different text (and so a different run id).
    CHECK(to_canonical_yaml(
              parse_scene(with(base, "gamma_n: 1.0e3", "gamma_n: 1000.0000000000001"), "u.yaml")) !=
          to_canonical_yaml(parse_scene(base, "base.yaml")));
    // -0 prints as 0.
    CHECK(to_canonical_yaml(parse_scene(with(base, "gamma_n: 1.0e3", "gamma_n: -0.0"), "z.yaml")) ==
          to_canonical_yaml(parse_scene(with(base, "gamma_n: 1.0e3", "gamma_n: 0"), "z.yaml")));
}

TEST_CASE("scene_yaml: names with quotes and escapes survive the canonical text") {
    Scene s = parse_scene(base, "base.yaml");
    s.name = "a \"quoted\" name: with \\ backslash\tand tab # not a comment";
    const Scene back = parse_scene(to_canonical_yaml(s), "c.yaml");
    CHECK(back.name == s.name);
}

TEST_CASE("scene_yaml: large seeds and integral numbers as integers") {
    const Scene s = parse_scene(
        with(with(base, "seed: 7", "seed: 18446744073709551615"), "count: 150", "count: 1e3"),
        "s.yaml");
    CHECK(s.seed == 18446744073709551615ull);
    CHECK(s.grains.count == 1000);
    CHECK_THAT(to_canonical_yaml(s), Contains("seed: 18446744073709551615\n"));
}

TEST_CASE("scene_yaml: is_scene_key knows the scalar keys of the schema") {
    CHECK(is_scene_key("material.gamma_n"));
    CHECK(is_scene_key("seed"));
    CHECK(is_scene_key("name"));
    CHECK(is_scene_key("gravity"));
    CHECK(is_scene_key("grains.radii.max"));
    CHECK(is_scene_key("container.wall_radii.min"));
    CHECK(is_scene_key("schedule.settle.gamma_n"));
    CHECK(is_scene_key("integrator.dt"));
    CHECK(is_scene_key("guard.max_height"));
    CHECK_FALSE(is_scene_key("material"));
    CHECK_FALSE(is_scene_key("grains.radii"));
    CHECK_FALSE(is_scene_key("material.gamma"));
    CHECK_FALSE(is_scene_key("gamma_n"));
    CHECK_FALSE(is_scene_key("material.gamma_n.x"));
    CHECK_FALSE(is_scene_key(""));
    CHECK_FALSE(is_scene_key("source"));
}

TEST_CASE("scene_yaml: scene_from_node parses an edited node") {
    YAML::Node root = YAML::Load(base);
    root["material"]["gamma_n"] = 250.0;
    root["output"]["snapshot_every"] = 4;
    const Scene s = scene_from_node(root, "edited.yaml");
    CHECK(s.material.gamma_n == 250.0);
    CHECK(s.output.snapshot_every == 4);
    // An edited value has no mark: the error points at its key's line.
    root["material"]["gamma_n"] = -1.0;
    CHECK_THROWS_WITH(scene_from_node(root, "edited.yaml"),
                      Contains("edited.yaml:12: key 'material.gamma_n': expected a number >= 0, "
                               "got '-1'"));
    // A key added in code has no mark either: the error points at its map (first key, line 15).
    root["material"]["gamma_n"] = 1.0;
    root["drive"]["phase"] = 1.0;
    CHECK_THROWS_WITH(scene_from_node(root, "edited.yaml"),
                      Contains("edited.yaml:15: unknown key 'drive.phase'"));
    // A node built in code has no lines at all.
    YAML::Node built;
    built["seed"] = "x";
    CHECK_THROWS_WITH(scene_from_node(built, "built"),
                      Contains("built: key 'seed': expected a non-negative integer, got 'x'"));
}

TEST_CASE("scene_yaml: unreadable file") {
    const std::string missing = scenes_dir + "no-such-scene.yaml";
    CHECK_THROWS_AS(load_scene(missing), gs::InputError);
    CHECK_THROWS_WITH(load_scene(missing), Contains(missing) && Contains("cannot read"));
    CHECK_THROWS_WITH(load_scene(scenes_dir), Contains("directory"));
}

TEST_CASE("scene_yaml: YAML syntax errors name file and line") {
    CHECK_THAT(
        error_of(with(base, "  radii: {min: 0.6, max: 1.4}", "  radii: {min: 0.6, max: 1.4")),
        Contains("bad.yaml:9:") && Contains("YAML syntax error"));
    CHECK_THAT(error_of(with(base, "  count: 150\n", "  count: 150\n   bad: 1\n")),
               Contains("bad.yaml:8:") && Contains("YAML syntax error"));
}

TEST_CASE("scene_yaml: top level must be a map") {
    CHECK_THAT(error_of(""), Contains("bad.yaml:1:") && Contains("got an empty document"));
    CHECK_THAT(error_of("# nothing\n"), Contains("bad.yaml:1:") && Contains("empty document"));
    CHECK_THAT(error_of("\n- seed: 1\n"),
               Contains("bad.yaml:2:") &&
                   Contains("expected a map of scene keys at the top level, got a sequence"));
    CHECK_THAT(error_of("paper\n"), Contains("bad.yaml:1:") && Contains("got 'paper'"));
}

TEST_CASE("scene_yaml: unknown keys are named and the accepted keys listed") {
    CHECK_THAT(error_of(with(base, "  gamma_n: 1.0e3", "  gamma: 1.0e3")),
               Contains("bad.yaml:12: unknown key 'material.gamma'") &&
                   Contains("accepted keys of 'material': y_eff, gamma_n, gamma_s, mu, clamp, "
                            "tangential, k_t_ratio, gamma_t, wall_meff"));
    CHECK_THAT(error_of(base + "gravty: 981\n"),
               Contains("bad.yaml:23: unknown key 'gravty'") &&
                   Contains("accepted keys at the top level: name, seed, container, grains"));
    CHECK_THAT(error_of(with(base, "{min: 0.6, max: 1.4}", "{min: 0.6, mx: 1.4}")),
               Contains("bad.yaml:8: unknown key 'grains.radii.mx'") && Contains("min, max"));
    // Keys are checked in document order, before missing keys are reported.
    CHECK_THAT(error_of("seed: 1\nmaterial:\n  gamma: 1\n"),
               Contains("bad.yaml:3: unknown key 'material.gamma'"));
}

TEST_CASE("scene_yaml: an unknown key close to a known one gets a suggestion") {
    CHECK_THAT(
        error_of(with(base, "  gamma_n: 1.0e3", "  gama_n: 1.0e3")),
        Contains("bad.yaml:12: unknown key 'material.gama_n'; accepted keys of 'material'") &&
            Contains("(did you mean 'material.gamma_n'?)"));
    CHECK_THAT(error_of(base + "gravty: 981\n"), Contains("(did you mean 'gravity'?)"));
    // A leaf key at the wrong level: its full path.
    CHECK_THAT(error_of(base + "y_eff: 1\n"), Contains("(did you mean 'material.y_eff'?)"));
    CHECK_THAT(error_of(base + "colour: red\n"), !Contains("did you mean"));
}

TEST_CASE("scene_yaml: errors are SourceErrors carrying file, line and key") {
    try {
        parse_scene(with(base, "gamma_n: 1.0e3", "gamma_n: -3"), "bad.yaml");
        FAIL("no error");
    } catch (const gs::text::SourceError& e) {
        CHECK(e.file() == "bad.yaml");
        CHECK(e.line() == 12);
        CHECK(e.key() == "material.gamma_n");
        CHECK(e.message() == "key 'material.gamma_n': expected a number >= 0, got '-3'");
    }
    // A cross-key check names the key to change, which the message only mentions beside others.
    try {
        parse_scene(with(base, "{min: 0.6, max: 1.4}", "{min: 1.6, max: 1.4}"), "bad.yaml");
        FAIL("no error");
    } catch (const gs::text::SourceError& e) {
        CHECK(e.key() == "grains.radii.min");
        CHECK(e.line() == 8);
        CHECK_THAT(e.message(), Contains("grains.radii.max"));
    }
}

TEST_CASE("scene_yaml: numbers take one sign at most") {
    CHECK_THAT(error_of(with(base, "amplitude: 4", "amplitude: +-4")),
               Contains("bad.yaml:15: key 'drive.amplitude': expected a number >= 0, got '+-4'"));
    CHECK_THAT(error_of(with(base, "count: 150", "count: +-150")),
               Contains("key 'grains.count'") && Contains("got '+-150'"));
    CHECK(parse_scene(with(base, "amplitude: 4", "amplitude: +4"), "ok.yaml").drive.amplitude ==
          4.0);
}

TEST_CASE("scene_yaml: the key table lists every scalar key of the schema in order") {
    const std::vector<std::string> keys = scene_key_list();
    const std::string md = scene_keys_table(true);
    std::istringstream lines(md);
    std::string line;
    std::getline(lines, line);
    CHECK(line == "| key | type | unit | default | accepted | meaning |");
    std::getline(lines, line);
    std::size_t i = 0;
    while (std::getline(lines, line)) {
        REQUIRE(i < keys.size());
        CHECK_THAT(line, Catch::StartsWith("| `" + keys[i] + "` | "));
        ++i;
    }
    CHECK(i == keys.size());
    CHECK_THAT(md, Contains("| `material.gamma_n` | number | g/(cm s) | required | >= 0 | "));
    CHECK_THAT(md, Contains("| `integrator.dt` | number or `auto` | s | required | (0, 0.01] or "
                            "`auto` | "));
    CHECK_THAT(md, Contains("| `container.wall_radii.min` | number | cm | 0.6; required if "
                            "`container.wall_radii` is given | > 0 | "));
    CHECK_THAT(md, Contains("| `material.clamp` | enum |  | `zero` | `zero`, `none` | "));
    // The plain form: the same rows, aligned, without Markdown.
    const std::string plain = scene_keys_table(false);
    CHECK(plain.find('`') == std::string::npos);
    CHECK(plain.find('|') == std::string::npos);
    CHECK(std::count(plain.begin(), plain.end(), '\n') == static_cast<long>(keys.size()) + 1);
}

TEST_CASE("scene_yaml: duplicate keys") {
    CHECK_THAT(error_of(with(base, "  clamp: zero\n", "  clamp: zero\n  clamp: none\n")),
               Contains("bad.yaml:14: duplicate key 'material.clamp' (first given on line 13)"));
}

TEST_CASE("scene_yaml: missing required keys are reported at the enclosing map") {
    // The grains map starts (its first key) on line 7.
    CHECK_THAT(error_of(with(base, "  count: 150\n", "")),
               Contains("bad.yaml:7: missing required key 'grains.count'") &&
                   Contains("an integer in [1, 10000000]"));
    CHECK_THAT(error_of(with(base, "  gamma_n: 1.0e3\n", "")),
               Contains("bad.yaml:11: missing required key 'material.gamma_n'") &&
                   Contains("a number >= 0"));
    CHECK_THAT(error_of(with(base, "seed: 7\n", "")),
               Contains("bad.yaml:1: missing required key 'seed' (a non-negative integer)"));
    CHECK_THAT(error_of(with(base, "drive:\n  amplitude: 4\n  frequency: 10\n", "")),
               Contains("bad.yaml:1: missing required key 'drive'") &&
                   Contains("a map with keys amplitude, frequency"));
    CHECK_THAT(error_of(with(base, "{min: 0.6, max: 1.4}", "{min: 0.6}")),
               Contains("bad.yaml:8: missing required key 'grains.radii.max'"));
}

TEST_CASE("scene_yaml: values of the wrong type") {
    CHECK_THAT(error_of(with(base, "density: 2.0", "density: heavy")),
               Contains("bad.yaml:9: key 'grains.density': expected a number > 0, got 'heavy'"));
    CHECK_THAT(error_of(with(base, "density: 2.0", "density: \"2.0\"")),
               Contains("bad.yaml:9: key 'grains.density'") &&
                   Contains("got the quoted string '2.0'"));
    CHECK_THAT(error_of(with(base, "amplitude: 4", "amplitude: {cm: 4}")),
               Contains("bad.yaml:15: key 'drive.amplitude': expected a number >= 0, got a map"));
    CHECK_THAT(error_of(with(base, "amplitude: 4", "amplitude: [4]")),
               Contains("bad.yaml:15: key 'drive.amplitude'") && Contains("got a sequence"));
    CHECK_THAT(error_of(with(base, "amplitude: 4", "amplitude:")),
               Contains("bad.yaml:15: key 'drive.amplitude'") && Contains("got null"));
    CHECK_THAT(error_of(with(base, "count: 150", "count: 2.5")),
               Contains("bad.yaml:7: key 'grains.count': expected an integer in [1, 10000000], "
                        "got '2.5'"));
    CHECK_THAT(error_of(with(base, "  radii: {min: 0.6, max: 1.4}", "  radii: 1.0")),
               Contains("bad.yaml:8: key 'grains.radii': expected a map with keys min, max, "
                        "got '1.0'"));
    CHECK_THAT(error_of(base + "output: {ledger: yes}\n"),
               Contains("bad.yaml:23: key 'output.ledger': expected true or false, got 'yes'"));
    CHECK_THAT(error_of(with(base, "seed: 7", "seed: -1")),
               Contains("bad.yaml:2: key 'seed': expected a non-negative integer, got '-1'"));
    CHECK_THAT(error_of(with(base, "name: base", "name: ''")),
               Contains("bad.yaml:1: key 'name': expected a non-empty string"));
    CHECK_THAT(error_of(with(base, "gamma_n: 1.0e3", "gamma_n: .inf")),
               Contains("bad.yaml:12: key 'material.gamma_n'") && Contains("got '.inf'"));
}

TEST_CASE("scene_yaml: values out of range state the accepted range") {
    CHECK_THAT(error_of(with(base, "gamma_n: 1.0e3", "gamma_n: -3")),
               Contains("bad.yaml:12: key 'material.gamma_n': expected a number >= 0, got '-3'"));
    CHECK_THAT(error_of(with(base, "width: 30", "width: 0")),
               Contains("bad.yaml:4: key 'container.width': expected a number > 0, got '0'"));
    CHECK_THAT(error_of(with(base, "count: 150", "count: 0")),
               Contains("bad.yaml:7: key 'grains.count': expected an integer in [1, 10000000], "
                        "got '0'"));
    CHECK_THAT(error_of(with(base, "  density: 2.0\n", "  density: 2.0\n  inertia_factor: 1.5\n")),
               Contains("bad.yaml:10: key 'grains.inertia_factor': expected a number in (0, 1], "
                        "got '1.5'"));
    CHECK_THAT(error_of(with(base, "transient_cycles: 3", "transient_cycles: -1")),
               Contains("bad.yaml:21: key 'schedule.transient_cycles': expected an integer >= 0"));
    CHECK_THAT(
        error_of(
            with(base, "averaged_cycles: 6\n", "averaged_cycles: 6\n  snapshots_per_cycle: 0\n")),
        Contains(
            "bad.yaml:23: key 'schedule.snapshots_per_cycle': expected an integer in [1, 1000]"));
    CHECK_THAT(error_of(base + "output:\n  block_cycles: 0\n"),
               Contains("bad.yaml:24: key 'output.block_cycles': expected an integer >= 1"));
    // An integer a count cannot hold is out of range, and the message gives the range (INT_MAX
    // is the bound of every count key): beyond 2^64 as digits, beyond 2^31 - 1, and as a number.
    for (const char* big : {"99999999999999999999", "2147483648", "1e30"}) {
        const std::string err =
            error_of(with(base, "averaged_cycles: 6\n",
                          std::string("averaged_cycles: 6\n  checkpoint_every: ") + big + "\n"));
        INFO(err);
        CHECK_THAT(err,
                   Contains("bad.yaml:23: key 'schedule.checkpoint_every': '" + std::string(big) +
                            "' is out of range: expected an integer in [0, 2147483647]"));
    }
    CHECK_THAT(error_of(with(base, "count: 150", "count: 99999999999")),
               Contains("'99999999999' is out of range: expected an integer in [1, 10000000]"));
}

TEST_CASE("scene_yaml: the name is a name, not a path") {
    // The name names the default output folder results/<name>: '../x' or '/abs' would put the
    // run outside results/.
    for (const char* bad : {"../x", "/abs/dir", "a/b", "..", "."}) {
        const std::string err =
            error_of(with(base, "name: base", std::string("name: '") + bad + "'"));
        INFO(err);
        CHECK_THAT(err, Contains("bad.yaml:1: key 'name': '" + std::string(bad) + "'") &&
                            Contains("plain name"));
    }
    CHECK_THAT(error_of(with(base, "name: base", "name: ''")),
               Contains("bad.yaml:1: key 'name': expected a non-empty string"));
    CHECK_NOTHROW(parse_scene(with(base, "name: base", "name: small_cs.2"), "ok.yaml"));
    CHECK_NOTHROW(parse_scene(with(base, "name: base", "name: '..x'"), "ok.yaml"));
}

TEST_CASE("scene_yaml: a part's own keys carry the part's documentation") {
    const std::string md = scene_keys_table(true);
    CHECK_THAT(md, Contains("| `material.omega_roll` | number | rad/s | 10 | > 0 | "
                            "`constant_torque`: relative rolling rate below which"));
    CHECK_THAT(md, Contains("| `container.material.mu_roll` | number or `same` |  |"));
    CHECK_THAT(md, Contains("mu_r at grain-wall contacts; `same`: `material.mu_roll`"));
}

TEST_CASE("scene_yaml: bad enum values list the accepted values") {
    CHECK_THAT(error_of(with(base, "clamp: zero", "clamp: clip")),
               Contains("bad.yaml:13: key 'material.clamp': expected one of 'zero', 'none', "
                        "got 'clip'"));
    CHECK_THAT(error_of(with(base, "scheme: verlet", "scheme: rk4")),
               Contains("bad.yaml:18: key 'integrator.scheme': expected one of 'gear6', 'verlet', "
                        "got 'rk4'"));
}

TEST_CASE("scene_yaml: dt is a positive number up to 0.01 or auto") {
    const std::string expected =
        "key 'integrator.dt': expected a number of seconds in (0, 0.01] or 'auto'";
    CHECK_THAT(error_of(with(base, "dt: 2.0e-5", "dt: fast")),
               Contains("bad.yaml:19: " + expected + ", got 'fast'"));
    CHECK_THAT(error_of(with(base, "dt: 2.0e-5", "dt: -1e-5")),
               Contains("bad.yaml:19: " + expected + ", got '-1e-5'"));
    CHECK_THAT(error_of(with(base, "dt: 2.0e-5", "dt: 0.1")),
               Contains("bad.yaml:19: " + expected + ", got '0.1'"));
    CHECK_THAT(error_of(with(base, "dt: 2.0e-5", "dt: 0")),
               Contains("bad.yaml:19: " + expected + ", got '0'"));
}

TEST_CASE("scene_yaml: cross-key checks") {
    CHECK_THAT(error_of(with(base, "{min: 0.6, max: 1.4}", "{min: 1.5, max: 1.4}")),
               Contains("bad.yaml:8: key 'grains.radii.min': expected a number <= "
                        "grains.radii.max = 1.4, got '1.5'"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n",
                             "  wall_height: 40\n  wall_radii:\n    min: 1.0\n    max: 0.5\n")),
               Contains("bad.yaml:7: key 'container.wall_radii.min': expected a number <= "
                        "container.wall_radii.max = 0.5, got '1.0'"));
    CHECK_THAT(error_of(base + "guard:\n  max_height: 40\n"),
               Contains("bad.yaml:24: key 'guard.max_height': expected a number > "
                        "container.wall_height = 40, got '40'"));
    CHECK_THAT(error_of(with(base, "wall_height: 40", "wall_height: 2e5")),
               Contains("bad.yaml:5: key 'container.wall_height': expected a number < "
                        "guard.max_height = 100000"));
    CHECK_THAT(error_of(with(base, "width: 30", "width: 5.6")),
               Contains("bad.yaml:4: key 'container.width': expected a number > 4 * "
                        "grains.radii.max = 5.6, got '5.6'"));
    CHECK_THAT(error_of(with(with(base, "width: 30", "width: 7"), "  wall_height: 40\n",
                             "  wall_height: 40\n  wall_radii: {min: 1, max: 2}\n")),
               Contains("bad.yaml:4: key 'container.width': expected a number > 4 * "
                        "container.wall_radii.max = 8, got '7'"));
}

TEST_CASE("scene_yaml: keys added after model version 1 leave the canonical text at defaults") {
    // The probe block is left out while it holds its defaults (so the ids of scenes that do not
    // use it are those of model version 1), appears in full once any of its keys differs, and
    // reads back to the same scene.
    const Scene plain = parse_scene(base, "base.yaml");
    CHECK(to_canonical_yaml(plain).find("probe") == std::string::npos);
    const Scene probe =
        parse_scene(base + "probe: {kind: collision, r1: 0.6, wall: true}\n", "probe.yaml");
    CHECK(probe.probe.kind == ProbeKind::collision);
    CHECK(probe.probe.r1 == 0.6);
    CHECK(probe.probe.wall);
    const std::string text = to_canonical_yaml(probe);
    CHECK_THAT(text, Contains("\nprobe:\n  kind: collision\n  r1: 0.59999999999999998\n"
                              "  wall: true\n"));
    CHECK(text.find("  r2:") == std::string::npos); // r2 at its default
    CHECK(to_canonical_yaml(parse_scene(text, "again.yaml")) == text);
    const Scene other = parse_scene(base + "probe: {r2: 2.0}\n", "r2.yaml");
    CHECK_THAT(to_canonical_yaml(other), Contains("\nprobe:\n  r2: 2\n"));
    CHECK_THROWS_WITH(parse_scene(base + "probe: {kind: bed}\n", "bad.yaml"),
                      Contains("key 'probe.kind': expected one of 'none', 'collision'"));
}

TEST_CASE("scene_yaml: the canonical text without chosen keys") {
    Scene a = parse_scene(base, "a.yaml");
    Scene b = a;
    b.material.gamma_n = 50;
    b.integrator.dt = 1e-6;
    b.seed = 99;
    CHECK(to_canonical_yaml(a) != to_canonical_yaml(b));
    const std::vector<std::string> free = {"material.gamma_n", "integrator.dt", "seed"};
    CHECK(canonical_yaml_without(a, free) == canonical_yaml_without(b, free));
    CHECK(canonical_yaml_without(a, free).find("gamma_n: ") != std::string::npos); // settle's
    CHECK(canonical_yaml_without(a, {"material.gamma_n"}) !=
          canonical_yaml_without(b, {"material.gamma_n"}));
}

TEST_CASE("scene_yaml: model options: tangential laws, wall material, mass model, wall gap") {
    const Scene d = parse_scene(base, "base.yaml");
    CHECK(d.material.tangential == TangentialLaw::haff_werner);
    CHECK(d.material.k_t_ratio == 2.0 / 7.0);
    CHECK(d.material.gamma_t == 1000.0);
    CHECK_FALSE(d.container.material.mu.has_value());
    CHECK_FALSE(d.container.material.gamma_n.has_value());
    CHECK_FALSE(d.container.material.gamma_s.has_value());
    CHECK_FALSE(d.container.material.gamma_t.has_value());
    CHECK(d.grains.mass == MassModel::sphere);
    CHECK(d.container.wall_gap == 0.0);
    const std::string dc = to_canonical_yaml(d);
    // At their defaults the options stay out of the canonical text (ids of model version 1).
    for (const char* key : {"wall_gap", "  material:", "mass:", "k_t_ratio", "gamma_t"})
        CHECK(dc.find(key) == std::string::npos);
    CHECK_THAT(dc, Contains("\n  flat_backing: true\ngrains:\n"));
    CHECK_THAT(dc, Contains("\n  tangential: haff_werner\n  wall_meff: pair\n"));

    const std::string given =
        with(with(with(base, "  clamp: zero\n",
                       "  clamp: zero\n  tangential: cundall_strack\n  k_t_ratio: 0.5\n"
                       "  gamma_t: 250\n"),
                  "  density: 2.0\n", "  density: 2.0\n  mass: disc\n"),
             "  wall_height: 40\n",
             "  wall_height: 40\n  wall_gap: -0.1\n  material: {mu: 0.2, gamma_t: same, "
             "gamma_n: 0}\n");
    const Scene g = parse_scene(given, "g.yaml");
    CHECK(g.material.tangential == TangentialLaw::cundall_strack);
    CHECK(g.material.k_t_ratio == 0.5);
    CHECK(g.material.gamma_t == 250.0);
    CHECK(g.grains.mass == MassModel::disc);
    CHECK(g.container.wall_gap == -0.1);
    CHECK(g.container.material.mu == 0.2);
    CHECK(g.container.material.gamma_n == 0.0);
    CHECK_FALSE(g.container.material.gamma_s.has_value());
    CHECK_FALSE(g.container.material.gamma_t.has_value());
    const std::string gc = to_canonical_yaml(g);
    CHECK(to_canonical_yaml(parse_scene(gc, "c.yaml")) == gc);
    CHECK_THAT(gc,
               Contains("\n  material:\n    mu: 0.20000000000000001\n    gamma_n: 0\ngrains:\n"));
    CHECK(parse_scene(with(base, "clamp: zero", "clamp: zero\n  tangential: haff_werner_paper"),
                      "p.yaml")
              .material.tangential == TangentialLaw::haff_werner_paper);
    CHECK(is_scene_key("container.material.mu"));
    CHECK(is_scene_key("material.k_t_ratio"));
    CHECK(is_scene_key("grains.mass"));
    CHECK(is_scene_key("container.wall_gap"));
    CHECK_FALSE(is_scene_key("container.material"));

    // The snapshot phase: left out at 0, kept when given, in [0, 1).
    CHECK(d.schedule.snapshot_phase == 0.0);
    CHECK(dc.find("snapshot_phase") == std::string::npos);
    const Scene ph = parse_scene(
        with(base, "averaged_cycles: 6\n", "averaged_cycles: 6\n  snapshot_phase: 0.25\n"),
        "p.yaml");
    CHECK(ph.schedule.snapshot_phase == 0.25);
    CHECK_THAT(to_canonical_yaml(ph), Contains("\n  snapshot_phase: 0.25\n"));
    CHECK_THAT(
        error_of(with(base, "averaged_cycles: 6\n", "averaged_cycles: 6\n  snapshot_phase: 1\n")),
        Contains("bad.yaml:23: key 'schedule.snapshot_phase': expected a number in [0, 1), "
                 "got '1'"));

    // Bad values name the key, the line and what is accepted.
    CHECK_THAT(
        error_of(with(base, "clamp: zero", "clamp: zero\n  tangential: spring")),
        Contains("bad.yaml:14: key 'material.tangential': expected one of 'haff_werner', "
                 "'haff_werner_paper', 'cundall_strack', 'haff_werner_paper_slip', 'mindlin', "
                 "'none', got "
                 "'spring'"));
    CHECK_THAT(error_of(with(base, "clamp: zero", "clamp: zero\n  k_t_ratio: 0")),
               Contains("bad.yaml:14: key 'material.k_t_ratio': expected a number > 0, got '0'"));
    CHECK_THAT(error_of(with(base, "clamp: zero", "clamp: zero\n  gamma_t: -1")),
               Contains("bad.yaml:14: key 'material.gamma_t': expected a number >= 0, got '-1'"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n",
                             "  wall_height: 40\n  material:\n"
                             "    mu: lots\n")),
               Contains("bad.yaml:7: key 'container.material.mu': expected a number >= 0 or "
                        "'same', got 'lots'"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n",
                             "  wall_height: 40\n  material:\n"
                             "    gamma_s: \"same\"\n")),
               Contains("bad.yaml:7: key 'container.material.gamma_s'") &&
                   Contains("got the quoted string 'same'"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n",
                             "  wall_height: 40\n  material:\n"
                             "    friction: 1\n")),
               Contains("bad.yaml:7: unknown key 'container.material.friction'"));
    CHECK_THAT(error_of(with(base, "  density: 2.0\n", "  density: 2.0\n  mass: cube\n")),
               Contains("bad.yaml:10: key 'grains.mass': expected one of 'sphere', 'disc', got "
                        "'cube'"));
    // Wall gap: half the smallest grain's radius or more could let grains through; overlapping
    // by a wall radius puts centres inside neighbours.
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n", "  wall_height: 40\n  wall_gap: 0.3\n")),
               Contains("bad.yaml:6: key 'container.wall_gap': expected a number > "
                        "-container.wall_radii.min = -0.6 and < grains.radii.min / 2 = 0.3, got "
                        "'0.3'"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n", "  wall_height: 40\n  wall_gap: -0.6\n")),
               Contains("key 'container.wall_gap'") && Contains("got '-0.6'"));
    CHECK(parse_scene(with(base, "  wall_height: 40\n", "  wall_height: 40\n  wall_gap: 0.29\n"),
                      "ok.yaml")
              .container.wall_gap == 0.29);
}

TEST_CASE("scene_yaml: without all of its keys a map leaves no header") {
    // A scene with a wall override and one without differ only in container.material.mu: without
    // that key their texts are equal (no empty "material:" header is left behind).
    const Scene a = parse_scene(base, "a.yaml");
    Scene b = a;
    b.container.material.mu = 0.2;
    CHECK(to_canonical_yaml(a) != to_canonical_yaml(b));
    CHECK(canonical_yaml_without(a, {"container.material.mu"}) ==
          canonical_yaml_without(b, {"container.material.mu"}));
    CHECK(canonical_yaml_without(b, {"container.material.mu"}).find("  material:") ==
          std::string::npos);
}

TEST_CASE("scene_yaml: grains.start_overlap is at least 0 and below 1, left out of the canonical "
          "text at 0") {
    const Scene d = parse_scene(base, "base.yaml");
    CHECK(d.grains.start_overlap == 0.0);
    CHECK(to_canonical_yaml(d).find("start_overlap") == std::string::npos); // ids unchanged
    const Scene g =
        parse_scene(with(base, "  density: 2.0\n", "  density: 2.0\n  start_overlap: 0.5\n"), "g");
    CHECK(g.grains.start_overlap == 0.5);
    const std::string gc = to_canonical_yaml(g);
    CHECK_THAT(gc, Contains("\n  inertia_factor: 0.40000000000000002\n  start_overlap: 0.5\n"));
    CHECK(to_canonical_yaml(parse_scene(gc, "c.yaml")) == gc);
    CHECK(is_scene_key("grains.start_overlap"));
    CHECK_THAT(error_of(with(base, "  density: 2.0\n", "  density: 2.0\n  start_overlap: 1\n")),
               Contains("bad.yaml:10: key 'grains.start_overlap': expected a number in [0, 1), got "
                        "'1'"));
    CHECK_THAT(error_of(with(base, "  density: 2.0\n", "  density: 2.0\n  start_overlap: -0.1\n")),
               Contains("key 'grains.start_overlap'") && Contains("got '-0.1'"));
}

TEST_CASE("scene_yaml: the bottom boundary: container.bottom, bottom_radii, bottom_gap") {
    const Scene d = parse_scene(base, "base.yaml");
    CHECK(d.container.bottom == BottomKind::particles);
    CHECK(d.container.bottom_radii().min == d.container.wall_radii.min);
    CHECK(d.container.bottom_radii().max == d.container.wall_radii.max);
    CHECK(d.container.bottom_spacing() == d.container.wall_gap);
    const std::string dc = to_canonical_yaml(d);
    CHECK(dc.find("bottom") == std::string::npos); // left out at the default (ids unchanged)

    const Scene f = parse_scene(
        with(base, "  wall_height: 40\n", "  wall_height: 40\n  bottom: flat\n"), "f.yaml");
    CHECK(f.container.bottom == BottomKind::flat);
    CHECK(f.container.floor_height() == 1.0);
    CHECK_THAT(to_canonical_yaml(f), Contains("\n  bottom: flat\n"));

    const Scene o = parse_scene(
        with(base, "  wall_height: 40\n",
             "  wall_height: 40\n  bottom_radii: {min: 1.5, max: 2.0}\n  bottom_gap: 0.2\n"),
        "o.yaml");
    CHECK(o.container.bottom_radii().min == 1.5);
    CHECK(o.container.bottom_radii().max == 2.0);
    CHECK(o.container.bottom_spacing() == 0.2);
    CHECK(o.container.max_wall_radius() == 2.0);
    CHECK(o.container.min_wall_radius() == 0.6);
    const std::string oc = to_canonical_yaml(o);
    CHECK(to_canonical_yaml(parse_scene(oc, "c.yaml")) == oc);
    CHECK(canonical_yaml_without(o, {}) != canonical_yaml_without(d, {}));

    CHECK_THAT(error_of(with(base, "  wall_height: 40\n",
                             "  wall_height: 40\n  bottom: flat\n  bottom_gap: 0.1\n")),
               Contains("bad.yaml:7: container.bottom_gap: a flat bottom (container.bottom: "
                        "flat) has no particles"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n",
                             "  wall_height: 40\n  bottom_radii: {min: 2.5, max: 2.0}\n")),
               Contains("key 'container.bottom_radii.min': expected a number <= "
                        "container.bottom_radii.max = 2"));
    CHECK_THAT(
        error_of(with(base, "  wall_height: 40\n", "  wall_height: 40\n  bottom_gap: 0.4\n")),
        Contains("bad.yaml:6: key 'container.bottom_gap': expected a number > -(smallest "
                 "bottom radius) = -0.6 and < grains.radii.min / 2 = 0.3, got '0.4'"));
    CHECK_THAT(error_of(with(base, "  wall_height: 40\n", "  wall_height: 40\n  bottom: round\n")),
               Contains("bad.yaml:6: key 'container.bottom': expected one of 'particles', 'flat', "
                        "got 'round'"));
    CHECK(is_scene_key("container.bottom"));
    CHECK(is_scene_key("container.bottom_radii.min"));
    CHECK(is_scene_key("container.bottom_gap"));
}
