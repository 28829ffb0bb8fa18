// The canonical text of a scene (scene_yaml.hpp, to_canonical_yaml): every schema key in schema
// order, two-space block indentation, doubles as "%.17g". It enters run ids and seeds, so its bytes
// must never change for a scene that does not use a newer key. to_scene_text is the same text with
// the shortest decimal that reads back as each double (0.6, not 0.59999999999999998): the form run
// files and the run folders' scene.yaml hold; it parses to the same scene, hence the same id.

#include "engine/scene/scene_schema.hpp"
#include "engine/scene/scene_yaml.hpp"

#include "engine/text/number.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace gs::engine {
namespace {

using schema::Choice;
using schema::Entry;
using schema::Kind;
using schema::schema;
using schema::SchemaNode;
using text::format_canonical;

/// Doubles as "%.17g" (the id form) or as the shortest round-trip decimal (the readable form).
enum class Numbers { id, shortest };

std::string number(double v, Numbers n) {
    return n == Numbers::id ? format_canonical(v) : text::format_short(v);
}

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

std::string canonical_value(const Entry& e, Scene& s, Numbers n = Numbers::id) {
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
        return number(e.real(s), n);
    case Kind::step:
        return s.integrator.dt_auto ? "auto" : number(e.real(s), n);
    case Kind::choice: {
        const int v = e.get_choice(s);
        for (const Choice& c : e.choices) {
            if (c.value == v) return std::string(c.name);
        }
        return "invalid";
    }
    case Kind::same_or_real: {
        const std::optional<double>& v = e.maybe(s);
        return v ? number(*v, n) : std::string(schema::same_word);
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

/// Returns whether a key of `skip` was left out below node.
bool emit_map(const SchemaNode& node, int depth, Scene& s, std::string& out,
              const std::vector<std::string>& skip = {}, Numbers numbers = Numbers::id) {
    bool skipped = false;
    for (const std::size_t c : node.children) {
        const SchemaNode& child = schema().nodes[c];
        if (omitted(child, s)) continue;
        if (std::find(skip.begin(), skip.end(), child.entry->path) != skip.end()) {
            skipped = true;
            continue;
        }
        out.append(2 * static_cast<std::size_t>(depth), ' ');
        out += child.name;
        out += ':';
        if (child.entry->kind == Kind::map) {
            std::string inner;
            const bool inner_skipped = emit_map(child, depth + 1, s, inner, skip, numbers);
            skipped |= inner_skipped;
            if (inner.empty() && inner_skipped) { // every key skipped: no empty map header
                out.resize(out.size() - child.name.size() - 1 -
                           2 * static_cast<std::size_t>(depth));
                continue;
            }
            out += '\n';
            out += inner;
        } else {
            out += ' ' + canonical_value(*child.entry, s, numbers) + '\n';
        }
    }
    return skipped;
}

/// Keys that change how a run is carried out, never its results: left out of the id form (run
/// ids, seeds), kept in the readable form.
const std::vector<std::string>& not_in_id() {
    static const std::vector<std::string> keys = {"schedule.checkpoint_every"};
    return keys;
}

} // namespace

std::string to_canonical_yaml(const Scene& s) {
    Scene copy = s; // the accessors take a mutable Scene
    std::string out;
    emit_map(schema::schema().nodes[0], 0, copy, out, not_in_id());
    return out;
}

std::string to_scene_text(const Scene& s) {
    Scene copy = s;
    std::string out;
    emit_map(schema::schema().nodes[0], 0, copy, out, {}, Numbers::shortest);
    return out;
}

std::string canonical_yaml_without(const Scene& s, const std::vector<std::string>& keys) {
    Scene copy = s;
    std::string out;
    std::vector<std::string> skip = keys;
    skip.insert(skip.end(), not_in_id().begin(), not_in_id().end());
    emit_map(schema::schema().nodes[0], 0, copy, out, skip);
    return out;
}

std::string canonical_value_of(const Scene& s, const std::string& dotted) {
    Scene copy = s;
    for (const schema::Entry& e : schema::schema().entries)
        if (e.kind != schema::Kind::map && e.path == dotted) return canonical_value(e, copy);
    return {};
}

} // namespace gs::engine
