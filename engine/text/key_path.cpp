// Dotted key paths and did-you-mean (key_path.hpp): Levenshtein distance over the candidates,
// with a leaf key given without its map matching at distance 0.
#include "engine/text/key_path.hpp"

#include <algorithm>
#include <vector>

namespace gs::text {

std::string join_key(std::string_view prefix, std::string_view name) {
    std::string out(prefix);
    if (!out.empty()) out += '.';
    out += name;
    return out;
}

std::string_view leaf_key(std::string_view key) {
    const std::size_t dot = key.rfind('.');
    return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::string_view parent_key(std::string_view key) {
    const std::size_t dot = key.rfind('.');
    return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

bool is_below(std::string_view key, std::string_view prefix) {
    return key.size() > prefix.size() + 1 && key.starts_with(prefix) && key[prefix.size()] == '.';
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string closest_key(std::string_view key, std::span<const std::string> candidates) {
    constexpr std::size_t max_edits = 3;
    const std::string* best = nullptr;
    std::size_t best_d = max_edits + 1;
    for (const std::string& c : candidates) {
        const bool same_leaf = c.find('.') != std::string::npos && leaf_key(c) == key;
        const std::size_t d = same_leaf ? 0 : edit_distance(key, c);
        if (d < best_d || (best && d == best_d && c.size() < best->size())) {
            best_d = d;
            best = &c;
        }
    }
    return best ? *best : std::string();
}

std::string did_you_mean(std::string_view key, std::span<const std::string> candidates) {
    const std::string best = closest_key(key, candidates);
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

} // namespace gs::text
