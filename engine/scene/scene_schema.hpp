// The scene schema: one table of keys (dotted path, kind, required, accepted range or names,
// accessor into Scene) in canonical order, with each key's unit and meaning. The reader
// (scene_yaml.cpp), the canonical printer (scene_canonical.cpp) and the key table of
// docs/scene-file.md (`study scene-keys`) all walk it.
#pragma once

#include "engine/scene/scene.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gs::engine {

/// The table of scene keys, one row per scalar key in canonical order: key, type, unit, default,
/// accepted values and meaning. `markdown`: a Markdown table (docs/scene-file.md); otherwise
/// aligned plain text.
std::string scene_keys_table(bool markdown);

namespace schema {

enum class Kind { map, text, flag, count, seed, real, choice, step, same_or_real };

/// The word a `same_or_real` key takes to inherit the grain-grain value.
constexpr std::string_view same_word = "same";

/// Accepted interval of a number; an open end excludes its bound.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    bool lo_open = false;
    double hi = std::numeric_limits<double>::infinity();
    bool hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
};

/// One accepted spelling of an enum key and the enum's value.
struct Choice {
    std::string_view name;
    int value;
};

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
    /// Unit and meaning of a key documented where it is declared (a contact part's ParamKey;
    /// material.tangential, from the registry's choices); null: the schema's own table
    /// (key_docs, scene_schema.cpp).
    const char* unit = nullptr;
    const char* doc = nullptr;
};

/// What a scalar key means, for the key table: its unit ("" for none) and a sentence.
struct KeyDoc {
    std::string_view path;
    std::string_view unit;
    std::string_view meaning;
};

/// A map or key of the schema tree; nodes[0] is the top level, nodes[i + 1] is entries[i].
struct SchemaNode {
    const Entry* entry = nullptr;
    std::string_view name; // last component of the dotted path
    std::vector<std::size_t> children;
};

struct Schema {
    std::vector<Entry> entries;
    std::vector<SchemaNode> nodes;
    std::vector<KeyDoc> docs; // one per scalar entry, in the same order
};

const Schema& schema();

/// The names of a map's keys, ", "-separated.
std::string key_list(const SchemaNode& node);

/// What a key accepts, as it appears after "expected".
std::string expectation(const SchemaNode& node);

/// Every dotted path of the schema, maps included (the did-you-mean candidates).
const std::vector<std::string>& all_paths();

} // namespace schema
} // namespace gs::engine
