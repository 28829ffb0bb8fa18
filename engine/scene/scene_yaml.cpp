// Scene files: YAML text -> validated Scene (scene_yaml.hpp). The reader walks the schema table
// (scene_schema.hpp) and the document together; every refusal is a text::SourceError naming the
// file, line and dotted key. The canonical printer is scene_canonical.cpp.

#include "engine/scene/scene_yaml.hpp"

#include "engine/scene/scene_schema.hpp"
#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

namespace gs::engine {
namespace {

using schema::Choice;
using schema::Entry;
using schema::expectation;
using schema::key_list;
using schema::Kind;
using schema::schema;
using schema::SchemaNode;
using text::describe;
using text::format_short;
using text::line_of;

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
            fail(1, "", "expected a map of scene keys at the top level, got an empty document");
        }
        const int line = line_of(root, 0); // 0: built in code, no line
        if (!root.IsMap()) {
            fail(line, "", "expected a map of scene keys at the top level, got " + describe(root));
        }
        read_map(schema().nodes[0], root, line);
        check_cross_keys();
        scene_.source = source_;
        return scene_;
    }

  private:
    [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
        throw text::SourceError(source_, line, key, what);
    }

    [[noreturn]] void fail_value(int line, const SchemaNode& node, const std::string& got) const {
        const std::string key(node.entry->path);
        fail(line, key, text::expected_got(key, expectation(node), got));
    }

    /// The scene's name labels the run and names its default output folder (results/<name>): a
    /// name, not a path, so no '/' (nor a NUL, which would end the path early), and not '.' or
    /// '..'.
    void check_name(int line, const std::string& name) const {
        const bool slash = name.find('/') != std::string::npos;
        const bool nul = name.find('\0') != std::string::npos;
        if (!slash && !nul && name != "." && name != "..") return;
        const std::string why = slash ? "holds a path separator"
                                : nul ? "holds a NUL character"
                                      : "is a relative path";
        fail(line, "name",
             "key 'name': '" + name + "' " + why +
                 ": the scene's name labels the run and names its output folder under results/, "
                 "so it must be a plain name (no '/', not '.' or '..'), e.g. small_cs");
    }

    /// An integral value too large for parse_integer (beyond 2^64 - 1 digits, or beyond 2^53
    /// written as a number): the value is an integer, only out of range.
    static bool is_huge_integer(const std::string& scalar) {
        const std::optional<double> v = text::parse_number(scalar);
        return v && std::isfinite(*v) && *v == std::floor(*v);
    }

    /// A count key's integer is beyond what a count can hold (INT_MAX): say so, with the range.
    [[noreturn]] void fail_out_of_range(int line, const SchemaNode& node,
                                        const std::string& got) const {
        const std::string key(node.entry->path);
        const schema::Range& r = node.entry->range;
        const double hi = std::isfinite(r.hi) ? r.hi : double(INT_MAX);
        const std::string allowed = "an integer in " + std::string(r.lo_open ? "(" : "[") +
                                    format_short(std::isfinite(r.lo) ? r.lo : double(INT_MIN)) +
                                    ", " + format_short(hi) + (r.hi_open ? ")" : "]");
        fail(line, key, "key '" + key + "': " + got + " is out of range: expected " + allowed);
    }

    /// Read the keys of `map` in document order, then report the first missing required key.
    void read_map(const SchemaNode& node, const YAML::Node& map, int line) {
        const std::string prefix = node.entry ? std::string(node.entry->path) + "." : "";
        std::map<std::string, int, std::less<>> seen; // key -> line
        for (const auto& kv : map) {
            const int key_line = line_of(kv.first, line);
            if (!kv.first.IsScalar()) {
                fail(key_line, "",
                     "expected a key name in " +
                         (node.entry ? "'" + std::string(node.entry->path) + "'"
                                     : std::string("the top-level map")) +
                         ", got " + describe(kv.first));
            }
            const std::string& name = kv.first.Scalar();
            const auto known =
                std::find_if(node.children.begin(), node.children.end(),
                             [&](std::size_t c) { return schema().nodes[c].name == name; });
            if (known == node.children.end()) {
                const std::string key = prefix + name;
                fail(key_line, key,
                     "unknown key '" + key + "'; accepted keys " +
                         (node.entry ? "of '" + std::string(node.entry->path) + "'"
                                     : std::string("at the top level")) +
                         ": " + key_list(node) + text::did_you_mean(key, schema::all_paths()));
            }
            const auto [it, inserted] = seen.try_emplace(name, key_line);
            if (!inserted) {
                fail(key_line, prefix + name,
                     "duplicate key '" + prefix + name + "' (first given on line " +
                         std::to_string(it->second) + ")");
            }
            const SchemaNode& child = schema().nodes[*known];
            const YAML::Node& value = kv.second;
            if (child.entry->kind == Kind::map) {
                if (!value.IsMap()) fail_value(key_line, child, describe(value));
                given_[std::string(child.entry->path)] = Given{key_line, {}};
                read_map(child, value, line_of(value, key_line));
            } else {
                read_value(child, value, value.IsScalar() ? line_of(value, key_line) : key_line);
            }
        }
        for (const std::size_t c : node.children) {
            const SchemaNode& child = schema().nodes[c];
            if (child.entry->required && !seen.contains(child.name)) {
                fail(line, std::string(child.entry->path),
                     "missing required key '" + std::string(child.entry->path) + "' (" +
                         expectation(child) + ")");
            }
        }
    }

    void read_value(const SchemaNode& node, const YAML::Node& value, int line) {
        const Entry& e = *node.entry;
        if (!value.IsScalar()) fail_value(line, node, describe(value));
        const std::string& scalar = value.Scalar();
        const bool quoted = value.Tag() == "!";
        const std::string got = describe(value);
        given_[std::string(e.path)] = Given{line, scalar};
        switch (e.kind) {
        case Kind::map:
            break;
        case Kind::text:
            if (scalar.empty()) fail_value(line, node, got);
            if (e.path == "name") check_name(line, scalar);
            e.text(scene_) = scalar;
            break;
        case Kind::flag:
            if (quoted || (scalar != "true" && scalar != "false")) fail_value(line, node, got);
            e.flag(scene_) = scalar == "true";
            break;
        case Kind::count: {
            const std::optional<text::Integer> n =
                quoted ? std::nullopt : text::parse_integer(scalar);
            if (!quoted && (n ? n->magnitude > static_cast<std::uint64_t>(INT_MAX)
                              : is_huge_integer(scalar))) {
                fail_out_of_range(line, node, got);
            }
            if (!n) fail_value(line, node, got);
            const double v = n->negative ? -double(n->magnitude) : double(n->magnitude);
            if (!e.range.contains(v)) fail_value(line, node, got);
            e.count(scene_) = static_cast<int>(n->negative ? -static_cast<long long>(n->magnitude)
                                                           : static_cast<long long>(n->magnitude));
            break;
        }
        case Kind::seed: {
            const std::optional<text::Integer> n =
                quoted ? std::nullopt : text::parse_integer(scalar);
            if (!n || n->negative) fail_value(line, node, got);
            e.seed(scene_) = n->magnitude;
            break;
        }
        case Kind::real: {
            const std::optional<double> v = quoted ? std::nullopt : text::parse_number(scalar);
            if (!v || !e.range.contains(*v)) fail_value(line, node, got);
            e.real(scene_) = *v;
            break;
        }
        case Kind::step: {
            if (scalar == "auto") {
                scene_.integrator.dt_auto = true;
                break;
            }
            const std::optional<double> v = quoted ? std::nullopt : text::parse_number(scalar);
            if (!v || !e.range.contains(*v)) fail_value(line, node, got);
            scene_.integrator.dt_auto = false;
            e.real(scene_) = *v;
            break;
        }
        case Kind::choice: {
            const auto c = std::find_if(e.choices.begin(), e.choices.end(),
                                        [&](const Choice& ch) { return ch.name == scalar; });
            if (c == e.choices.end()) fail_value(line, node, got);
            e.set_choice(scene_, c->value);
            break;
        }
        case Kind::same_or_real: {
            if (!quoted && scalar == schema::same_word) {
                e.maybe(scene_).reset();
                break;
            }
            const std::optional<double> v = quoted ? std::nullopt : text::parse_number(scalar);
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
        const std::string key(path);
        fail(g ? g->line : 0, key, text::expected_got(key, expected, "'" + got + "'"));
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
        const bool grain_wider = s.grains.radii.max >= s.container.max_wall_radius();
        const double largest = std::max(s.grains.radii.max, s.container.max_wall_radius());
        // Overlapping by a wall radius or more would put a neighbour's centre inside a wall
        // particle. A grain whose centre passes between two wall particles a gap g apart overlaps
        // each by R - g/2; g < R_min/2 keeps that above 0.75 R_min, beyond the deepest wall
        // overlaps of the paper scene at 16 g (docs/scene-file.md).
        if (!(s.container.wall_gap > -s.container.wall_radii.min &&
              s.container.wall_gap < 0.5 * s.grains.radii.min)) {
            fail_cross(
                "container.wall_gap", s.container.wall_gap,
                "a number > -container.wall_radii.min = " +
                    format_short(-s.container.wall_radii.min) +
                    " and < grains.radii.min / 2 = " + format_short(0.5 * s.grains.radii.min));
        }
        check_bottom();
        if (!(s.container.width > 4 * largest)) {
            fail_cross("container.width", s.container.width,
                       std::string("a number > 4 * ") +
                           (grain_wider ? "grains.radii.max" : "container.wall_radii.max") + " = " +
                           format_short(4 * largest));
        }
        check_stop();
    }

    /// schedule.stop (engine/run/stopping.hpp): a region inside the left half of the field with
    /// cells in it, and at least two blocks before the first look.
    void check_stop() const {
        const Scene& s = scene_;
        const StopSpec& st = s.schedule.stop;
        if (st.rule == StopRule::none) return;
        const double half = 0.5 * s.container.width;
        if (!(st.x_max > st.x_min))
            fail_cross("schedule.stop.x_max", st.x_max,
                       "a number > schedule.stop.x_min = " + format_short(st.x_min));
        if (!(st.x_max <= half))
            fail_cross("schedule.stop.x_max", st.x_max,
                       "a number <= container.width / 2 = " + format_short(half) +
                           " (the region is folded about the centre)");
        if (!(st.y_max > st.y_min))
            fail_cross("schedule.stop.y_max", st.y_max,
                       "a number > schedule.stop.y_min = " + format_short(st.y_min));
        if (!(st.y_min < s.output.field_height))
            fail_cross("schedule.stop.y_min", st.y_min,
                       "a number < output.field_height = " + format_short(s.output.field_height));
        const int blocks = s.schedule.averaged_cycles / s.output.block_cycles;
        if (blocks < 2)
            fail_cross("schedule.averaged_cycles", s.schedule.averaged_cycles,
                       "at least two blocks of output.block_cycles = " +
                           std::to_string(s.output.block_cycles) +
                           " cycles with schedule.stop.rule set");
        if (!(st.min_cycles <= s.schedule.averaged_cycles))
            fail_cross("schedule.stop.min_cycles", st.min_cycles,
                       "a number <= schedule.averaged_cycles = " +
                           std::to_string(s.schedule.averaged_cycles));
        // The stopping rule's block series is not part of a checkpoint, so a resumed run would
        // look at a wrong first block: refused rather than resumed wrongly.
        if (s.schedule.checkpoint_every > 0)
            fail_cross("schedule.checkpoint_every", s.schedule.checkpoint_every,
                       "0 while schedule.stop.rule is set (a checkpoint does not hold the "
                       "stopping rule's block series)");
    }

    /// The bottom row's own radii and gap (container.bottom_radii, container.bottom_gap).
    void check_bottom() const {
        const ContainerSpec& c = scene_.container;
        const bool own = c.bottom_radii_min || c.bottom_radii_max || c.bottom_gap;
        if (c.bottom == BottomKind::flat && own) {
            const char* key = c.bottom_radii_min   ? "container.bottom_radii.min"
                              : c.bottom_radii_max ? "container.bottom_radii.max"
                                                   : "container.bottom_gap";
            const Given* g = given(key);
            if (!g) g = given("container.bottom_radii");
            fail(g ? g->line : 0, key,
                 std::string(key) + ": a flat bottom (container.bottom: flat) has no particles; "
                                    "remove this key or set container.bottom: particles");
        }
        const RadiusRange r = c.bottom_radii();
        if (!(r.min <= r.max)) {
            fail_cross(c.bottom_radii_min ? "container.bottom_radii.min"
                                          : "container.bottom_radii.max",
                       c.bottom_radii_min ? r.min : r.max,
                       c.bottom_radii_min
                           ? "a number <= container.bottom_radii.max = " + format_short(r.max)
                           : "a number >= container.bottom_radii.min = " + format_short(r.min));
        }
        const double gap = c.bottom_spacing();
        if (c.bottom_gap && !(gap > -r.min && gap < 0.5 * scene_.grains.radii.min)) {
            fail_cross(
                "container.bottom_gap", gap,
                "a number > -(smallest bottom radius) = " + format_short(-r.min) +
                    " and < grains.radii.min / 2 = " + format_short(0.5 * scene_.grains.radii.min));
        }
    }

    std::string source_;
    Scene scene_;
    std::map<std::string, Given, std::less<>> given_;
};

} // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& source) {
    return scene_from_node(text::load_yaml(yaml_text, source), source);
}

Scene load_scene(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path + ": cannot read scene file: it is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read scene file: " + std::strerror(errno));
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read scene file: read error");
    return parse_scene(content.str(), path);
}

Scene scene_from_node(const YAML::Node& root, const std::string& source) {
    try {
        return SceneReader(source).read(root);
    } catch (const YAML::Exception& e) {
        throw text::SourceError(source, 0, "", std::string("cannot read YAML: ") + e.what());
    }
}

} // namespace gs::engine
