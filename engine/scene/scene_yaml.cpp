// Scene file parsing, validation and canonical printing (scene_yaml.hpp). One schema table, in
// schema order, drives the parser, its messages, the canonical text and is_scene_key. The meaning
// of each key is in scene.hpp and physics.md (§1 model, §3 time step, §4 integrators).

#include "engine/scene/scene_yaml.hpp"

#include "engine/core/errors.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

namespace gs::engine {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

enum class Kind { map, text, flag, count, seed, real, choice, step, same_or_real };

/// The word a `same_or_real` key takes to inherit the grain-grain value.
constexpr std::string_view same_word = "same";

/// Accepted interval of a number; an open end excludes its bound.
struct Range {
    double lo = -inf;
    bool lo_open = false;
    double hi = inf;
    bool hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
};

constexpr Range above(double lo) {
    return {lo, true, inf, false};
}
constexpr Range at_least(double lo) {
    return {lo, false, inf, false};
}
constexpr Range left_open(double lo, double hi) {
    return {lo, true, hi, false};
}
constexpr Range closed(double lo, double hi) {
    return {lo, false, hi, false};
}
constexpr Range right_open(double lo, double hi) {
    return {lo, false, hi, true};
}

/// One accepted spelling of an enum key and the enum's value.
struct Choice {
    std::string_view name;
    int value;
};

constexpr Choice clamp_choices[] = {{"zero", int(ClampPolicy::zero)},
                                    {"none", int(ClampPolicy::none)}};
constexpr Choice tangential_choices[] = {
    {"haff_werner", int(TangentialLaw::haff_werner)},
    {"haff_werner_paper", int(TangentialLaw::haff_werner_paper)},
    {"cundall_strack", int(TangentialLaw::cundall_strack)},
    {"none", int(TangentialLaw::none)}};
constexpr Choice mass_choices[] = {{"sphere", int(MassModel::sphere)},
                                   {"disc", int(MassModel::disc)}};
constexpr Choice wall_meff_choices[] = {{"pair", int(WallMeff::pair)},
                                        {"grain", int(WallMeff::grain)}};
constexpr Choice probe_choices[] = {{"none", int(ProbeKind::none)},
                                    {"collision", int(ProbeKind::collision)}};
constexpr Choice scheme_choices[] = {{"gear6", int(IntegratorKind::gear6)},
                                     {"verlet", int(IntegratorKind::verlet)}};

/// A key of the schema. `required` means required whenever the enclosing map is present. Exactly
/// the accessor matching `kind` is set (none for maps; `real` for step, which also sets dt_auto).
struct Entry {
    std::string_view path;
    Kind kind;
    bool required = false;
    Range range{};
    std::span<const Choice> choices{};
    double& (*real)(Scene&) = nullptr;
    int& (*count)(Scene&) = nullptr;
    bool& (*flag)(Scene&) = nullptr;
    std::string& (*text)(Scene&) = nullptr;
    std::uint64_t& (*seed)(Scene&) = nullptr;
    int (*get_choice)(const Scene&) = nullptr;
    void (*set_choice)(Scene&, int) = nullptr;
    std::optional<double>& (*maybe)(Scene&) = nullptr;
    /// Left out of the canonical text while it holds its default (and a map while all of its
    /// keys are left out). Keys added to the schema after model version 1 carry it, so that the
    /// canonical text, and with it the id, of every scene that does not use them stays the same.
    bool omit_default = false;
};

Entry omitted_at_default(Entry e) {
    e.omit_default = true;
    return e;
}

constexpr bool required = true;
constexpr bool optional = false;

Entry map_key(std::string_view path, bool req) {
    return {.path = path, .kind = Kind::map, .required = req};
}

Entry real_key(std::string_view path, bool req, Range range, double& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::real, .required = req, .range = range, .real = ref};
}

Entry count_key(std::string_view path, bool req, Range range, int& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::count, .required = req, .range = range, .count = ref};
}

Entry text_key(std::string_view path, std::string& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::text, .text = ref};
}

Entry seed_key(std::string_view path, std::uint64_t& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::seed, .required = true, .seed = ref};
}

/// The time step: a number in `range`, or "auto" (sets dt_auto).
Entry step_key(std::string_view path, Range range, double& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::step, .required = true, .range = range, .real = ref};
}

/// A number in `range`, or "same" (empty optional: the grain-grain value applies).
Entry same_or_real_key(std::string_view path, Range range, std::optional<double>& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::same_or_real, .range = range, .maybe = ref};
}

Entry flag_key(std::string_view path, bool& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::flag, .flag = ref};
}

Entry choice_key(std::string_view path, bool req, std::span<const Choice> choices,
                 int (*get)(const Scene&), void (*set)(Scene&, int)) {
    return {.path = path,
            .kind = Kind::choice,
            .required = req,
            .choices = choices,
            .get_choice = get,
            .set_choice = set};
}

/// material.rolling: the names of contact::RollingParts, valued by their index.
constexpr auto rolling_choices = [] {
    std::array<Choice, contact::rolling_names.size()> c{};
    for (std::size_t k = 0; k < c.size(); ++k)
        c[k] = {contact::rolling_names[k], int(k)};
    return c;
}();

template <class Part, std::size_t K>
double& part_value(Scene& s) {
    return std::get<typename Part::Params>(s.material.parts).*(Part::keys[K].grain);
}

template <class Part, std::size_t K>
std::optional<double>& part_wall_value(Scene& s) {
    return std::get<typename Part::Params>(s.material.parts).*(Part::keys[K].wall);
}

/// The keys a part declares (Part::keys, engine/contact/part.hpp), left out at their defaults.
template <class Part, std::size_t... K>
void add_part_keys(std::vector<Entry>& e, std::index_sequence<K...>) {
    auto add = [&]<std::size_t k>(std::integral_constant<std::size_t, k>) {
        constexpr auto key = Part::keys[k];
        const Range r{key.lo, key.lo_open, inf, false};
        e.push_back(omitted_at_default(real_key(key.key, optional, r, part_value<Part, k>)));
        if constexpr (key.wall_key != nullptr)
            e.push_back(
                omitted_at_default(same_or_real_key(key.wall_key, r, part_wall_value<Part, k>)));
    };
    (add(std::integral_constant<std::size_t, K>{}), ...);
}

/// material.rolling and the keys of every part that declares keys (contact::KeyedParts).
void add_part_keys(std::vector<Entry>& e) {
    e.push_back(omitted_at_default(choice_key(
        "material.rolling", optional, rolling_choices,
        [](const Scene& s) { return s.material.rolling; },
        [](Scene& s, int v) { s.material.rolling = v; })));
    [&]<class... Part>(std::tuple<Part...>*) {
        (add_part_keys<Part>(e, std::make_index_sequence<std::size(Part::keys)>{}), ...);
    }(static_cast<contact::KeyedParts*>(nullptr));
}

/// The schema in its canonical order; a map precedes its keys.
std::vector<Entry> make_entries() {
    std::vector<Entry> e;
    e.push_back(text_key("name", [](Scene& s) -> std::string& { return s.name; }));
    e.push_back(seed_key("seed", [](Scene& s) -> std::uint64_t& { return s.seed; }));

    e.push_back(map_key("container", required));
    e.push_back(real_key("container.width", required, above(0),
                         [](Scene& s) -> double& { return s.container.width; }));
    e.push_back(real_key("container.wall_height", required, above(0),
                         [](Scene& s) -> double& { return s.container.wall_height; }));
    e.push_back(map_key("container.wall_radii", optional));
    e.push_back(real_key("container.wall_radii.min", required, above(0),
                         [](Scene& s) -> double& { return s.container.wall_radii.min; }));
    e.push_back(real_key("container.wall_radii.max", required, above(0),
                         [](Scene& s) -> double& { return s.container.wall_radii.max; }));
    e.push_back(flag_key("container.flat_backing",
                         [](Scene& s) -> bool& { return s.container.flat_backing; }));
    e.push_back(
        omitted_at_default(real_key("container.wall_gap", optional, Range{},
                                    [](Scene& s) -> double& { return s.container.wall_gap; })));
    e.push_back(omitted_at_default(map_key("container.material", optional)));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.mu", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.mu; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.gamma_n", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.gamma_n; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.gamma_s", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.gamma_s; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.gamma_t", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.gamma_t; })));

    e.push_back(map_key("grains", required));
    e.push_back(count_key("grains.count", required, closed(1, 1e7),
                          [](Scene& s) -> int& { return s.grains.count; }));
    e.push_back(map_key("grains.radii", required));
    e.push_back(real_key("grains.radii.min", required, above(0),
                         [](Scene& s) -> double& { return s.grains.radii.min; }));
    e.push_back(real_key("grains.radii.max", required, above(0),
                         [](Scene& s) -> double& { return s.grains.radii.max; }));
    e.push_back(real_key("grains.density", required, above(0),
                         [](Scene& s) -> double& { return s.grains.density; }));
    e.push_back(omitted_at_default(choice_key(
        "grains.mass", optional, mass_choices, [](const Scene& s) { return int(s.grains.mass); },
        [](Scene& s, int v) { s.grains.mass = MassModel(v); })));
    e.push_back(real_key("grains.inertia_factor", optional, left_open(0, 1),
                         [](Scene& s) -> double& { return s.grains.inertia_factor; }));
    e.push_back(
        omitted_at_default(real_key("grains.start_overlap", optional, Range{0, false, 1, true},
                                    [](Scene& s) -> double& { return s.grains.start_overlap; })));

    e.push_back(map_key("material", required));
    e.push_back(real_key("material.y_eff", required, above(0),
                         [](Scene& s) -> double& { return s.material.y_eff; }));
    e.push_back(real_key("material.gamma_n", required, at_least(0),
                         [](Scene& s) -> double& { return s.material.gamma_n; }));
    e.push_back(real_key("material.gamma_s", optional, at_least(0),
                         [](Scene& s) -> double& { return s.material.gamma_s; }));
    e.push_back(real_key("material.mu", optional, at_least(0),
                         [](Scene& s) -> double& { return s.material.mu; }));
    e.push_back(choice_key(
        "material.clamp", optional, clamp_choices,
        [](const Scene& s) { return int(s.material.clamp); },
        [](Scene& s, int v) { s.material.clamp = ClampPolicy(v); }));
    e.push_back(choice_key(
        "material.tangential", optional, tangential_choices,
        [](const Scene& s) { return int(s.material.tangential); },
        [](Scene& s, int v) { s.material.tangential = TangentialLaw(v); }));
    e.push_back(
        omitted_at_default(real_key("material.k_t_ratio", optional, above(0),
                                    [](Scene& s) -> double& { return s.material.k_t_ratio; })));
    e.push_back(
        omitted_at_default(real_key("material.gamma_t", optional, at_least(0),
                                    [](Scene& s) -> double& { return s.material.gamma_t; })));
    e.push_back(choice_key(
        "material.wall_meff", optional, wall_meff_choices,
        [](const Scene& s) { return int(s.material.wall_meff); },
        [](Scene& s, int v) { s.material.wall_meff = WallMeff(v); }));
    add_part_keys(e);

    e.push_back(
        real_key("gravity", optional, at_least(0), [](Scene& s) -> double& { return s.gravity; }));

    e.push_back(map_key("drive", required));
    e.push_back(real_key("drive.amplitude", required, at_least(0),
                         [](Scene& s) -> double& { return s.drive.amplitude; }));
    e.push_back(real_key("drive.frequency", required, above(0),
                         [](Scene& s) -> double& { return s.drive.frequency; }));

    e.push_back(map_key("integrator", required));
    e.push_back(choice_key(
        "integrator.scheme", required, scheme_choices,
        [](const Scene& s) { return int(s.integrator.kind); },
        [](Scene& s, int v) { s.integrator.kind = IntegratorKind(v); }));
    e.push_back(step_key("integrator.dt", left_open(0, 1e-2),
                         [](Scene& s) -> double& { return s.integrator.dt; }));
    e.push_back(real_key("integrator.dt_fraction", optional, left_open(0, 0.5),
                         [](Scene& s) -> double& { return s.integrator.dt_fraction; }));

    e.push_back(map_key("neighbor", optional));
    e.push_back(real_key("neighbor.skin", optional, above(0),
                         [](Scene& s) -> double& { return s.neighbor.skin; }));

    e.push_back(map_key("schedule", required));
    e.push_back(map_key("schedule.settle", optional));
    e.push_back(real_key("schedule.settle.gamma_n", optional, at_least(0),
                         [](Scene& s) -> double& { return s.schedule.settle.gamma_n; }));
    e.push_back(real_key("schedule.settle.v_rest", optional, above(0),
                         [](Scene& s) -> double& { return s.schedule.settle.v_rest; }));
    e.push_back(real_key("schedule.settle.check_interval", optional, above(0),
                         [](Scene& s) -> double& { return s.schedule.settle.check_interval; }));
    e.push_back(real_key("schedule.settle.max_time", optional, above(0),
                         [](Scene& s) -> double& { return s.schedule.settle.max_time; }));
    e.push_back(count_key("schedule.transient_cycles", required, at_least(0),
                          [](Scene& s) -> int& { return s.schedule.transient_cycles; }));
    e.push_back(count_key("schedule.averaged_cycles", required, at_least(0),
                          [](Scene& s) -> int& { return s.schedule.averaged_cycles; }));
    e.push_back(count_key("schedule.snapshots_per_cycle", optional, closed(1, 1000),
                          [](Scene& s) -> int& { return s.schedule.snapshots_per_cycle; }));
    e.push_back(omitted_at_default(
        real_key("schedule.snapshot_phase", optional, right_open(0, 1),
                 [](Scene& s) -> double& { return s.schedule.snapshot_phase; })));

    e.push_back(map_key("output", optional));
    e.push_back(real_key("output.field_cell", optional, above(0),
                         [](Scene& s) -> double& { return s.output.field_cell; }));
    e.push_back(real_key("output.field_height", optional, above(0),
                         [](Scene& s) -> double& { return s.output.field_height; }));
    e.push_back(count_key("output.block_cycles", optional, at_least(1),
                          [](Scene& s) -> int& { return s.output.block_cycles; }));
    e.push_back(flag_key("output.ledger", [](Scene& s) -> bool& { return s.output.ledger; }));
    e.push_back(count_key("output.snapshot_every", optional, at_least(0),
                          [](Scene& s) -> int& { return s.output.snapshot_every; }));

    e.push_back(map_key("guard", optional));
    e.push_back(real_key("guard.max_overlap_fraction", optional, left_open(0, 2),
                         [](Scene& s) -> double& { return s.guard.max_overlap_fraction; }));
    e.push_back(real_key("guard.max_height", optional, above(0),
                         [](Scene& s) -> double& { return s.guard.max_height; }));
    e.push_back(omitted_at_default(
        real_key("guard.max_ledger_residual", optional, above(0),
                 [](Scene& s) -> double& { return s.guard.max_ledger_residual; })));

    e.push_back(omitted_at_default(map_key("probe", optional)));
    e.push_back(omitted_at_default(choice_key(
        "probe.kind", optional, probe_choices, [](const Scene& s) { return int(s.probe.kind); },
        [](Scene& s, int v) { s.probe.kind = ProbeKind(v); })));
    e.push_back(omitted_at_default(
        real_key("probe.r1", optional, above(0), [](Scene& s) -> double& { return s.probe.r1; })));
    e.push_back(omitted_at_default(
        real_key("probe.r2", optional, above(0), [](Scene& s) -> double& { return s.probe.r2; })));
    e.push_back(
        omitted_at_default(flag_key("probe.wall", [](Scene& s) -> bool& { return s.probe.wall; })));
    e.push_back(omitted_at_default(real_key("probe.velocity", optional, above(0),
                                            [](Scene& s) -> double& { return s.probe.velocity; })));
    e.push_back(omitted_at_default(count_key("probe.repeat", optional, closed(1, 100000),
                                             [](Scene& s) -> int& { return s.probe.repeat; })));
    return e;
}

/// A map or key of the schema tree; nodes[0] is the top level, nodes[i + 1] is entries[i].
struct SchemaNode {
    const Entry* entry = nullptr;
    std::string_view name; // last component of the dotted path
    std::vector<std::size_t> children;
};

struct Schema {
    std::vector<Entry> entries;
    std::vector<SchemaNode> nodes;
};

const Schema& schema() {
    static const Schema instance = [] {
        Schema s;
        s.entries = make_entries();
        s.nodes.resize(s.entries.size() + 1);
        for (std::size_t i = 0; i < s.entries.size(); ++i) {
            const std::string_view path = s.entries[i].path;
            const std::size_t dot = path.rfind('.');
            const std::string_view parent =
                dot == std::string_view::npos ? "" : path.substr(0, dot);
            std::size_t parent_node = 0;
            for (std::size_t j = 0; j < i && !parent.empty(); ++j) {
                if (s.entries[j].path == parent) parent_node = j + 1;
            }
            s.nodes[i + 1].entry = &s.entries[i];
            s.nodes[i + 1].name = dot == std::string_view::npos ? path : path.substr(dot + 1);
            s.nodes[parent_node].children.push_back(i + 1);
        }
        return s;
    }();
    return instance;
}

/// Shortest text that reads back as `v`; integral values without an exponent.
std::string format_short(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
        return std::to_string(static_cast<long long>(v));
    }
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

/// "%.17g", independent of the C locale.
std::string format_canonical(double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    return std::string(buf, res.ptr);
}

std::string describe_range(const Range& r, std::string_view noun) {
    std::string out(noun);
    if (std::isfinite(r.lo) && std::isfinite(r.hi)) {
        out += " in ";
        out += r.lo_open ? "(" : "[";
        out += format_short(r.lo) + ", " + format_short(r.hi);
        out += r.hi_open ? ")" : "]";
    } else if (std::isfinite(r.lo)) {
        out += (r.lo_open ? " > " : " >= ") + format_short(r.lo);
    } else if (std::isfinite(r.hi)) {
        out += (r.hi_open ? " < " : " <= ") + format_short(r.hi);
    }
    return out;
}

std::string key_list(const SchemaNode& node) {
    std::string out;
    for (const std::size_t c : node.children) {
        if (!out.empty()) out += ", ";
        out += schema().nodes[c].name;
    }
    return out;
}

/// What a key accepts, as it appears after "expected".
std::string expectation(const SchemaNode& node) {
    const Entry& e = *node.entry;
    switch (e.kind) {
    case Kind::map:
        return "a map with keys " + key_list(node);
    case Kind::text:
        return "a non-empty string";
    case Kind::flag:
        return "true or false";
    case Kind::count:
        return describe_range(e.range, "an integer");
    case Kind::seed:
        return "a non-negative integer";
    case Kind::real:
        return describe_range(e.range, "a number");
    case Kind::step:
        return describe_range(e.range, "a number of seconds") + " or 'auto'";
    case Kind::same_or_real:
        return describe_range(e.range, "a number") + " or '" + std::string(same_word) + "'";
    case Kind::choice: {
        std::string out = "one of ";
        for (std::size_t i = 0; i < e.choices.size(); ++i) {
            out += (i == 0 ? "'" : ", '") + std::string(e.choices[i].name) + "'";
        }
        return out;
    }
    }
    return {};
}

/// The offending value, as it appears after "got".
std::string describe_node(const YAML::Node& n) {
    switch (n.Type()) {
    case YAML::NodeType::Null:
        return "null";
    case YAML::NodeType::Scalar:
        return n.Tag() == "!" ? "the quoted string '" + n.Scalar() + "'" : "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
        return "a sequence";
    case YAML::NodeType::Map:
        return "a map";
    case YAML::NodeType::Undefined:
        break;
    }
    return "nothing";
}

/// 1-based line of a node, or `fallback` for a node without a mark (built or edited in code).
int line_of(const YAML::Node& n, int fallback) {
    const YAML::Mark m = n.Mark();
    return m.is_null() ? fallback : m.line + 1;
}

/// A decimal number: [+-] digits [. digits] [(e|E) [+-] digits], or with the digits after the point
/// only. No inf/nan, hex or digit separators.
std::optional<double> to_number(std::string_view s) {
    std::size_t i = 0;
    const auto digits = [&] {
        const std::size_t start = i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9')
            ++i;
        return i - start;
    };
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t mantissa = digits();
    if (i < s.size() && s[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0) return std::nullopt;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (digits() == 0) return std::nullopt;
    }
    if (i != s.size()) return std::nullopt;
    if (s.front() == '+') s.remove_prefix(1);
    double v = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc{} || res.ptr != s.data() + s.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v == 0 ? 0.0 : v; // no -0: equal scenes must print equal
}

struct Integer {
    bool negative;
    std::uint64_t magnitude;
};

/// An integer literal, or a number with an integral value up to 2^53 (1e3, 1000.0).
std::optional<Integer> to_integer(std::string_view s) {
    std::string_view d = s;
    const bool negative = !d.empty() && d.front() == '-';
    if (!d.empty() && (d.front() == '+' || d.front() == '-')) d.remove_prefix(1);
    if (!d.empty() &&
        std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        std::uint64_t m = 0;
        const auto res = std::from_chars(d.data(), d.data() + d.size(), m);
        if (res.ec != std::errc{}) return std::nullopt;
        return Integer{negative && m != 0, m};
    }
    const std::optional<double> v = to_number(s);
    if (!v || *v != std::floor(*v) || std::fabs(*v) > 9007199254740992.0) return std::nullopt;
    return Integer{*v < 0, static_cast<std::uint64_t>(std::fabs(*v))};
}

/// Where and how a key was written: its line (0 if unknown) and, for scalars, its text.
struct Given {
    int line = 0;
    std::string text;
};

class SceneReader {
  public:
    explicit SceneReader(std::string source)
        : source_(std::move(source)) {}

    Scene read(const YAML::Node& root) {
        if (!root.IsDefined() || root.IsNull()) {
            fail(1, "expected a map of scene keys at the top level, got an empty document");
        }
        const int line = line_of(root, 0); // 0: built in code, no line
        if (!root.IsMap()) {
            fail(line, "expected a map of scene keys at the top level, got " + describe_node(root));
        }
        read_map(schema().nodes[0], root, line);
        check_cross_keys();
        scene_.source = source_;
        return scene_;
    }

  private:
    [[noreturn]] void fail(int line, const std::string& what) const {
        std::string where = source_;
        if (line > 0) where += ":" + std::to_string(line);
        throw InputError(where + ": " + what);
    }

    [[noreturn]] void fail_value(int line, const SchemaNode& node, const std::string& got) const {
        fail(line, "key '" + std::string(node.entry->path) + "': expected " + expectation(node) +
                       ", got " + got);
    }

    /// Read the keys of `map` in document order, then report the first missing required key.
    void read_map(const SchemaNode& node, const YAML::Node& map, int line) {
        const std::string prefix = node.entry ? std::string(node.entry->path) + "." : "";
        std::map<std::string, int, std::less<>> seen; // key -> line
        for (const auto& kv : map) {
            const int key_line = line_of(kv.first, line);
            if (!kv.first.IsScalar()) {
                fail(key_line, "expected a key name in " +
                                   (node.entry ? "'" + std::string(node.entry->path) + "'"
                                               : std::string("the top-level map")) +
                                   ", got " + describe_node(kv.first));
            }
            const std::string& name = kv.first.Scalar();
            const auto known =
                std::find_if(node.children.begin(), node.children.end(),
                             [&](std::size_t c) { return schema().nodes[c].name == name; });
            if (known == node.children.end()) {
                fail(key_line, "unknown key '" + prefix + name + "'; accepted keys " +
                                   (node.entry ? "of '" + std::string(node.entry->path) + "'"
                                               : std::string("at the top level")) +
                                   ": " + key_list(node));
            }
            const auto [it, inserted] = seen.try_emplace(name, key_line);
            if (!inserted) {
                fail(key_line, "duplicate key '" + prefix + name + "' (first given on line " +
                                   std::to_string(it->second) + ")");
            }
            const SchemaNode& child = schema().nodes[*known];
            const YAML::Node& value = kv.second;
            if (child.entry->kind == Kind::map) {
                if (!value.IsMap()) fail_value(key_line, child, describe_node(value));
                given_[std::string(child.entry->path)] = Given{key_line, {}};
                read_map(child, value, line_of(value, key_line));
            } else {
                read_value(child, value, value.IsScalar() ? line_of(value, key_line) : key_line);
            }
        }
        for (const std::size_t c : node.children) {
            const SchemaNode& child = schema().nodes[c];
            if (child.entry->required && !seen.contains(child.name)) {
                fail(line, "missing required key '" + std::string(child.entry->path) + "' (" +
                               expectation(child) + ")");
            }
        }
    }

    void read_value(const SchemaNode& node, const YAML::Node& value, int line) {
        const Entry& e = *node.entry;
        if (!value.IsScalar()) fail_value(line, node, describe_node(value));
        const std::string& text = value.Scalar();
        const bool quoted = value.Tag() == "!";
        const std::string got = describe_node(value);
        given_[std::string(e.path)] = Given{line, text};
        switch (e.kind) {
        case Kind::map:
            break;
        case Kind::text:
            if (text.empty()) fail_value(line, node, got);
            e.text(scene_) = text;
            break;
        case Kind::flag:
            if (quoted || (text != "true" && text != "false")) fail_value(line, node, got);
            e.flag(scene_) = text == "true";
            break;
        case Kind::count: {
            const std::optional<Integer> n = quoted ? std::nullopt : to_integer(text);
            if (!n || n->magnitude > static_cast<std::uint64_t>(INT_MAX)) {
                fail_value(line, node, got);
            }
            const double v = n->negative ? -double(n->magnitude) : double(n->magnitude);
            if (!e.range.contains(v)) fail_value(line, node, got);
            e.count(scene_) = static_cast<int>(n->negative ? -static_cast<long long>(n->magnitude)
                                                           : static_cast<long long>(n->magnitude));
            break;
        }
        case Kind::seed: {
            const std::optional<Integer> n = quoted ? std::nullopt : to_integer(text);
            if (!n || n->negative) fail_value(line, node, got);
            e.seed(scene_) = n->magnitude;
            break;
        }
        case Kind::real: {
            const std::optional<double> v = quoted ? std::nullopt : to_number(text);
            if (!v || !e.range.contains(*v)) fail_value(line, node, got);
            e.real(scene_) = *v;
            break;
        }
        case Kind::step: {
            if (text == "auto") {
                scene_.integrator.dt_auto = true;
                break;
            }
            const std::optional<double> v = quoted ? std::nullopt : to_number(text);
            if (!v || !e.range.contains(*v)) fail_value(line, node, got);
            scene_.integrator.dt_auto = false;
            e.real(scene_) = *v;
            break;
        }
        case Kind::choice: {
            const auto c = std::find_if(e.choices.begin(), e.choices.end(),
                                        [&](const Choice& ch) { return ch.name == text; });
            if (c == e.choices.end()) fail_value(line, node, got);
            e.set_choice(scene_, c->value);
            break;
        }
        case Kind::same_or_real: {
            if (!quoted && text == same_word) {
                e.maybe(scene_).reset();
                break;
            }
            const std::optional<double> v = quoted ? std::nullopt : to_number(text);
            if (!v || !e.range.contains(*v)) fail_value(line, node, got);
            e.maybe(scene_) = *v;
            break;
        }
        }
    }

    const Given* given(std::string_view path) const {
        const auto it = given_.find(path);
        return it == given_.end() ? nullptr : &it->second;
    }

    /// Report `path` (the key to change) at its line, with its text, or its value if defaulted.
    [[noreturn]] void fail_cross(std::string_view path, double value,
                                 const std::string& expected) const {
        const Given* g = given(path);
        const std::string got = g ? g->text : format_short(value) + " (the default)";
        fail(g ? g->line : 0,
             "key '" + std::string(path) + "': expected " + expected + ", got '" + got + "'");
    }

    void check_radii(const std::string& prefix, const RadiusRange& r) const {
        if (r.min <= r.max) return;
        fail_cross(prefix + ".min", r.min,
                   "a number <= " + prefix + ".max = " + format_short(r.max));
    }

    void check_cross_keys() const {
        const Scene& s = scene_;
        check_radii("grains.radii", s.grains.radii);
        check_radii("container.wall_radii", s.container.wall_radii);
        if (!(s.guard.max_height > s.container.wall_height)) {
            if (given("guard.max_height")) {
                fail_cross("guard.max_height", s.guard.max_height,
                           "a number > container.wall_height = " +
                               format_short(s.container.wall_height));
            }
            fail_cross("container.wall_height", s.container.wall_height,
                       "a number < guard.max_height = " + format_short(s.guard.max_height) +
                           " (the default)");
        }
        // Wall particles (centres on x = 0 and x = width) reach one radius inwards; grains must fit
        // between them.
        const bool grain_wider = s.grains.radii.max >= s.container.wall_radii.max;
        const double largest = std::max(s.grains.radii.max, s.container.wall_radii.max);
        // Overlapping by a wall radius or more would put a neighbour's centre inside a wall
        // particle. A grain whose centre passes between two wall particles a gap g apart overlaps
        // each by R - g/2; g < R_min/2 keeps that above 0.75 R_min, beyond the deepest wall
        // overlaps of the paper scene at 16 g (README, "Scene file").
        if (!(s.container.wall_gap > -s.container.wall_radii.min &&
              s.container.wall_gap < 0.5 * s.grains.radii.min)) {
            fail_cross(
                "container.wall_gap", s.container.wall_gap,
                "a number > -container.wall_radii.min = " +
                    format_short(-s.container.wall_radii.min) +
                    " and < grains.radii.min / 2 = " + format_short(0.5 * s.grains.radii.min));
        }
        if (!(s.container.width > 4 * largest)) {
            fail_cross("container.width", s.container.width,
                       std::string("a number > 4 * ") +
                           (grain_wider ? "grains.radii.max" : "container.wall_radii.max") + " = " +
                           format_short(4 * largest));
        }
    }

    std::string source_;
    Scene scene_;
    std::map<std::string, Given, std::less<>> given_;
};

/// YAML double-quoted scalar: reads back as exactly `s`.
std::string quote(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7f) {
            constexpr char hex[] = "0123456789abcdef";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 0xf];
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string canonical_value(const Entry& e, Scene& s) {
    switch (e.kind) {
    case Kind::map:
        break;
    case Kind::text:
        return quote(e.text(s));
    case Kind::flag:
        return e.flag(s) ? "true" : "false";
    case Kind::count:
        return std::to_string(e.count(s));
    case Kind::seed:
        return std::to_string(e.seed(s));
    case Kind::real:
        return format_canonical(e.real(s));
    case Kind::step:
        return s.integrator.dt_auto ? "auto" : format_canonical(e.real(s));
    case Kind::choice: {
        const int v = e.get_choice(s);
        for (const Choice& c : e.choices) {
            if (c.value == v) return std::string(c.name);
        }
        return "invalid";
    }
    case Kind::same_or_real: {
        const std::optional<double>& v = e.maybe(s);
        return v ? format_canonical(*v) : std::string(same_word);
    }
    }
    return {};
}

/// Whether an omit_default entry (or map) is left out of the canonical text of s.
bool omitted(const SchemaNode& node, Scene& s) {
    if (!node.entry->omit_default) return false;
    if (node.entry->kind == Kind::map) {
        for (const std::size_t c : node.children) {
            if (!omitted(schema().nodes[c], s)) return false;
        }
        return true;
    }
    static Scene defaults;
    return canonical_value(*node.entry, s) == canonical_value(*node.entry, defaults);
}

void emit_map(const SchemaNode& node, int depth, Scene& s, std::string& out,
              const std::vector<std::string>& skip = {}) {
    for (const std::size_t c : node.children) {
        const SchemaNode& child = schema().nodes[c];
        if (omitted(child, s)) continue;
        if (std::find(skip.begin(), skip.end(), child.entry->path) != skip.end()) continue;
        out.append(2 * static_cast<std::size_t>(depth), ' ');
        out += child.name;
        out += ':';
        if (child.entry->kind == Kind::map) {
            std::string inner;
            emit_map(child, depth + 1, s, inner, skip);
            if (inner.empty() && !skip.empty()) { // every key skipped: no empty map header
                out.resize(out.size() - child.name.size() - 1 -
                           2 * static_cast<std::size_t>(depth));
                continue;
            }
            out += '\n';
            out += inner;
        } else {
            out += ' ' + canonical_value(*child.entry, s) + '\n';
        }
    }
}

} // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& source) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::ParserException& e) {
        std::string where = source;
        if (!e.mark.is_null()) where += ":" + std::to_string(e.mark.line + 1);
        std::string what = where + ": YAML syntax error: " + e.msg;
        if (!e.mark.is_null()) what += " (column " + std::to_string(e.mark.column + 1) + ")";
        throw InputError(what);
    } catch (const YAML::Exception& e) {
        throw InputError(source + ": cannot read YAML: " + e.what());
    }
    return scene_from_node(root, source);
}

Scene load_scene(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path + ": cannot read scene file: it is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read scene file: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read scene file: read error");
    return parse_scene(text.str(), path);
}

Scene scene_from_node(const YAML::Node& root, const std::string& source) {
    try {
        return SceneReader(source).read(root);
    } catch (const YAML::Exception& e) {
        throw InputError(source + ": cannot read YAML: " + e.what());
    }
}

std::string to_canonical_yaml(const Scene& s) {
    Scene copy = s; // the accessors take a mutable Scene
    std::string out;
    emit_map(schema().nodes[0], 0, copy, out);
    return out;
}

std::string canonical_yaml_without(const Scene& s, const std::vector<std::string>& keys) {
    Scene copy = s;
    std::string out;
    emit_map(schema().nodes[0], 0, copy, out, keys);
    return out;
}

std::vector<std::string> scene_key_list() {
    std::vector<std::string> out;
    for (const Entry& e : schema().entries)
        if (e.kind != Kind::map) out.emplace_back(e.path);
    return out;
}

std::string canonical_value_of(const Scene& s, const std::string& dotted) {
    Scene copy = s;
    for (const Entry& e : schema().entries)
        if (e.kind != Kind::map && e.path == dotted) return canonical_value(e, copy);
    return {};
}

bool is_scene_key(const std::string& dotted) {
    const std::vector<Entry>& entries = schema().entries;
    return std::any_of(entries.begin(), entries.end(),
                       [&](const Entry& e) { return e.kind != Kind::map && e.path == dotted; });
}

} // namespace gs::engine
