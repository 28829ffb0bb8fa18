// Dotted key paths ("material.gamma_n"): their parts, and the did-you-mean suggestion for a key
// that is not known, shared by the scene, sweep and analysis-option readers.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace gs::text {

/// "a.b" + "c" -> "a.b.c"; an empty prefix gives the name alone.
std::string join_key(std::string_view prefix, std::string_view name);

/// The last component ("gamma_n" of "material.gamma_n"; the whole key without a dot).
std::string_view leaf_key(std::string_view key);

/// Everything before the last dot ("" without a dot).
std::string_view parent_key(std::string_view key);

/// True if `key` lies strictly below the map `prefix` ("material.mu" below "material").
bool is_below(std::string_view key, std::string_view prefix);

/// Levenshtein distance (insertions, deletions and substitutions of one character each).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `key`, or "" if none is within 3 edits. A candidate whose last
/// component equals `key` (a leaf key given without its map) counts as distance 0; of equal
/// distances the shorter candidate, then the first, wins.
std::string closest_key(std::string_view key, std::span<const std::string> candidates);

/// " (did you mean '<closest>'?)", or "" when closest_key finds none.
std::string did_you_mean(std::string_view key, std::span<const std::string> candidates);

} // namespace gs::text
