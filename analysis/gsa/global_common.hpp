// What the three parts of the sensitivity-global kind share (global_study.cpp, responses.cpp,
// global_writer.cpp): reading a CSV table back, the text of a grid point, a column by name, and
// the numbers of a table cell (engine/text's one definition: no inf, nan or hex).
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/gsa/tables.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/csv.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis::gsa::detail {

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A CSV file as a Table: its first row the header. Throws gs::InputError naming the file.
inline Table read_table(const std::filesystem::path& p, const std::string& what) {
    if (!std::filesystem::exists(p)) throw InputError(p.string() + ": no " + what + " file");
    std::vector<std::vector<std::string>> rows;
    try {
        rows = text::parse_csv(read_text(p));
    } catch (const std::exception& e) {
        throw InputError(p.string() + ": " + e.what());
    }
    if (rows.empty()) throw InputError(p.string() + ": the " + what + " file is empty");
    Table t;
    t.header = rows.front();
    t.rows.assign(rows.begin() + 1, rows.end());
    return t;
}

/// A table cell as a number (text::parse_number: a finite decimal number, nothing else).
inline bool parse_number(const std::string& s, double& v) {
    const std::optional<double> x = text::parse_number(s);
    if (x) v = *x;
    return x.has_value();
}

inline std::string grid_label(const Table& d, const std::vector<std::size_t>& gcol,
                              std::size_t row) {
    std::string label;
    for (const std::size_t c : gcol)
        label += (label.empty() ? "" : ", ") + d.header[c] + "=" + d.rows[row][c];
    return label;
}

inline std::size_t column(const Table& t, const std::string& name) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end()) throw InputError("gsa: no column '" + name + "'");
    return static_cast<std::size_t>(it - t.header.begin());
}

} // namespace gs::analysis::gsa::detail
