// CSV as RFC 4180 writes it: fields with a comma, a quote, CR or LF are quoted, quotes doubled;
// rows end in "\n". Used for index.csv and design.csv of a results folder and for the
// tables `study gsa` reads.
#pragma once

#include <string>
#include <vector>

namespace gs::text {

/// One field, quoted when needed.
std::string csv_field(const std::string& value);

/// One row including its "\n".
std::string csv_row(const std::vector<std::string>& fields);

/// Where the rows of a parsed CSV text start: the 1-based line of each row, and of the quote
/// left open when the text ends inside a quoted field.
struct CsvLines {
    std::vector<std::size_t> rows;
    std::size_t open_quote = 0;
};

/// All rows of a CSV text (quoted fields may span lines; CRLF accepted). Throws
/// std::runtime_error on an unterminated quote. With lines, also where each row starts.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, CsvLines* lines = nullptr);

} // namespace gs::text
