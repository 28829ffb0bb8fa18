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

/// A table of text cells: header, then rows of the same width.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
};

struct TableOptions {
    std::string method;               // "morris", "saltelli", "rank" or "" (from the blocks)
    std::vector<std::string> factors; // sampled factor columns; empty: deduced (see gsa_tables)
    int bootstrap = 1000;
    double confidence = 0.95;
    std::uint64_t seed = 1;
    int levels = 4; // morris: grid levels p, for Delta = p / (2 (p - 1))
};

/// One index: `index` is S1, ST, S2:<other factor>, mu, mu_star, sigma, spearman or prcc.
struct IndexRow {
    std::string grid; // "key=value, ..." of the grid point ("" without grid axes)
    std::string response, factor, index;
    double estimate = 0, lo = 0, hi = 0;
};

struct TableResult {
    std::string method;
    std::vector<std::string> factors, grid_keys, responses;
    std::vector<std::string> grid_points; // labels, in first-appearance order
    std::vector<IndexRow> rows;
    std::vector<std::string> notes; // what was left out and why, what the design cannot tell
    int runs = 0;                   // design rows
    int missing = 0;                // design rows without a (numeric) response
    TableOptions options;
};

/// Indices for every numeric response column. Factors, when not given: the last k columns of
/// the design, k from the blocks (saltelli: the largest AB index; morris: the largest step);
/// for rank designs every column after `block`. Runs of one design point in several replicas
/// are averaged. Throws gs::InputError (naming the table, row and column) on inconsistent
/// tables: unknown ids, incomplete Saltelli groups or Morris trajectories, missing columns.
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
