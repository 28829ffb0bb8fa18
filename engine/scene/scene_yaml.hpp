// Scene files: YAML text -> validated Scene, and the canonical YAML form of a resolved Scene
// (provenance, run-id hashing). The schema is one table in scene_schema.cpp (docs/scene-file.md).
// Every error is a text::SourceError (engine/text/source_error.hpp) carrying file, line and key:
// "<file>:<line>: key '<dotted.key>': expected ..., got '...'".
#pragma once

#include "engine/scene/scene.hpp"

#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace gs::engine {

/// Parse a scene from YAML text; `source` names the file in error messages and is stored in
/// Scene::source. Throws text::SourceError (a gs::InputError) on a syntax error, an unknown,
/// duplicate or missing key, a value of the wrong type or out of range, or a failed cross-key
/// check.
Scene parse_scene(const std::string& yaml_text, const std::string& source);

/// Read and parse a scene file; an unreadable file is a gs::InputError naming the path.
Scene load_scene(const std::string& path);

/// Parse from an already-loaded node (the sweep runner edits keys by dotted path before parsing).
/// Lines come from the nodes' marks; an edited node without a mark is reported at the line of its
/// key or enclosing map, or without a line if none is known.
Scene scene_from_node(const YAML::Node& root, const std::string& source);

/// Canonical YAML text of a resolved scene: every schema key present (except keys added after
/// model version 1, e.g. `probe`, while they hold their defaults), in schema order, two-space
/// block indentation, doubles as "%.17g", `dt: auto` when dt_auto. parse -> text -> parse -> text
/// is a fixed point, and scenes equal in every schema field give the same text. Excludes `source`.
std::string to_canonical_yaml(const Scene& s);

/// The canonical text with every double as the shortest decimal that reads back as it (0.6, not
/// 0.59999999999999998), as run files (/parameters/scene) and run folders' scene.yaml store it.
/// It parses to the same Scene, so to_canonical_yaml (the form run ids hash) of what it parses to
/// is to_canonical_yaml(s): ids computed from a stored scene do not depend on the form.
std::string to_scene_text(const Scene& s);

/// The canonical text without the given dotted leaf keys (e.g. {"material.gamma_n", "seed"}):
/// scenes that differ only in those keys give equal texts. Unknown keys are ignored.
std::string canonical_yaml_without(const Scene& s, const std::vector<std::string>& keys);

/// Every scalar key of the schema, dotted ("material.gamma_n"), in canonical order, including
/// the keys the canonical text leaves out at their defaults.
std::vector<std::string> scene_key_list();

/// The canonical text of the value of one scalar key in s (as to_canonical_yaml would print it,
/// also when it is left out at its default); "" for a key that is not a scalar key.
std::string canonical_value_of(const Scene& s, const std::string& dotted);

/// True if `dotted` (e.g. "material.gamma_n") is a scalar-valued key of the schema. Map keys
/// ("material", "grains.radii") are not: a sweep axis must name a single value.
bool is_scene_key(const std::string& dotted);

} // namespace gs::engine
