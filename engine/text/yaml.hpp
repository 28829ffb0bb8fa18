// YAML documents for the scene, sweep and analysis-option readers: loading with line-numbered
// syntax errors, the line of a node, how a refused value is described after "got", and setting a
// value at a dotted key path.
#pragma once

#include <string>

namespace YAML {
class Node;
}

namespace gs::text {

/// Deepest nesting of maps and sequences that yaml-cpp 0.7 parses (its DepthGuard limit on the
/// recursion over nodes); deeper text is refused by load_yaml.
inline constexpr int kMaxYamlDepth = 498;

/// Parse `text`; a syntax error is a SourceError "<file>:<line>: YAML syntax error: <what>
/// (column <c>)", nesting deeper than kMaxYamlDepth "<file>:<line>: YAML nested too deep: ...".
YAML::Node load_yaml(const std::string& text, const std::string& file);

/// 1-based line of a node, or `fallback` for a node without a mark (built or edited in code).
int line_of(const YAML::Node& n, int fallback = 0);

/// The value as it appears after "got": "null", "'text'", "the quoted string 'text'", "an empty
/// sequence", "a sequence of <n>", "an empty map", "a map".
std::string describe(const YAML::Node& n);

/// True for a plain (unquoted) scalar: only those can be numbers, booleans or words like "auto".
bool is_plain_scalar(const YAML::Node& n);

/// Set the scalar at a dotted key path ("material.gamma_n") in a tree of maps, creating missing
/// maps (and replacing a scalar in the way); `quoted` keeps the value a string.
void set_at_path(YAML::Node& root, const std::string& key, const std::string& value, bool quoted);

} // namespace gs::text
