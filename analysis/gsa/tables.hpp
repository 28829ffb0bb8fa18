// Global sensitivity from tables (docs/analysis.md, "Global sensitivity"): a design table as
// `study design` writes it (id, seed, replica, block, then the grid keys, then the sampled
// factors) and a response table (id, then one column per response) give Morris, Saltelli or
// rank-correlation indices per grid point. The same code serves `study gsa` on CSV files and the
// study analysis, so both give the same numbers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs::analysis::gsa {

/// A table of text cells: header, then rows of the same width. `source` (a file name) and
/// `lines` (the line of the header, then of each row) let errors say file:line:column; without
/// them errors name the table and the row number.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::string source;
    std::vector<std::size_t> lines;
};

/// A CSV text as a Table (text::parse_csv's dialect: RFC 4180 quoting, CRLF, blank lines
/// skipped), with a leading UTF-8 byte-order mark dropped and the line of every row kept.
/// Throws gs::InputError naming `source` and the line on an unterminated quote or an empty text.
Table parse_table(const std::string& text, const std::string& source);

struct TableOptions {
    std::string method;               // "morris", "saltelli", "rank" or "" (from the blocks)
    std::vector<std::string> factors; // sampled factor columns; empty: deduced (see gsa_tables)
    int bootstrap = 1000;
    double confidence = 0.95;
    std::uint64_t seed = 1;
    int levels = 4; // morris: grid levels p, for Delta = p / (2 (p - 1))
};

/// One index: `index` is S1, ST, S2:<other factor>, mu, mu_star, sigma, spearman, prcc or eta2
/// (a nominal factor's rank correlation ratio).
struct IndexRow {
    std::string grid; // "key=value, ..." of the grid point ("" without grid axes)
    std::string response, factor, index;
    double estimate = 0, lo = 0, hi = 0;
    bool interval = true; // false: no interval computed (a bootstrap one with bootstrap = 0)
};

struct TableResult {
    std::string method;
    std::vector<std::string> factors, grid_keys, responses;
    std::vector<std::string> nominal;     // factors with text levels (no rank, no sign)
    std::vector<std::string> grid_points; // labels, in first-appearance order
    std::vector<IndexRow> rows;
    std::vector<std::string> notes; // what was left out and why, what the design cannot tell
    int runs = 0;                   // design rows
    int missing = 0;                // design rows without a (numeric) response
    TableOptions options;
};

/// Indices for every numeric response column. Factors, when not given: the last k columns of
/// the design, k from the blocks (saltelli: the largest AB index; morris: the largest step);
/// for rank designs every column after `block`. A factor column is numeric (every cell a
/// finite number, text::parse_number) or nominal (no cell a number); a mix is refused. A
/// response column with a number is numeric: its empty and nan cells are missing, any other
/// text is refused; a column without numbers is categorical (left out, noted). Duplicate
/// response ids must agree (identical rows are merged, noted); ids not in the design are
/// counted in the notes. Runs of one design point in several replicas are averaged. Throws
/// gs::InputError (file:line:column, or the table and row) on inconsistent tables: duplicate
/// columns, mixed or empty factor cells, conflicting duplicates, no design id with a response,
/// incomplete Saltelli groups or Morris trajectories, missing columns.
TableResult gsa_tables(const Table& design, const Table& responses, const TableOptions& o);

/// The text of gsa.csv: response,factor,index,estimate,lo,hi, then grid when there are grid axes.
std::string gsa_csv(const TableResult& r);

/// The text of report.md: factors ranked per response and grid point, with intervals and notes;
/// `command` is recorded.
std::string gsa_report(const TableResult& r, const std::string& command);

/// Writes dir/gsa.csv (response,factor,index,estimate,lo,hi, then grid when there are grid
/// axes) and dir/report.md (factors ranked per response and grid point, with intervals).
/// `command` is recorded in the report.
void write_gsa(const TableResult& r, const std::string& dir, const std::string& command);

} // namespace gs::analysis::gsa
