// The study analysis `kind: sensitivity-global` (docs/analysis.md, "Global sensitivity of a
// study"): per-run responses of a sampled study folder into analysis/responses.csv, the indices
// of analysis/gsa/tables.hpp from DIR/design.csv and that file, class fractions of categorical
// responses, scatter figures and report.md.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/gsa/sequence.hpp"
#include "analysis/gsa/tables.hpp"
#include "analysis/options/options.hpp"

namespace gs::analysis::gsa {

/// A response named in the options: an indicator of the analysis (S, R, D, D_raw, uy_wall,
/// surface, regime, regime_pattern, regime_topology), a ledger rate (diss_normal, diss_tangential,
/// wall_power) or a run-file path: "/group@attribute" (an attribute), "/path/dataset" (a scalar
/// dataset) or
/// "/path/dataset[i]" (element i of a dataset, flattened; i < 0 counts from the end).
struct ResponseSpec {
    std::string name; // as written: the column name in responses.csv
    enum Kind { indicator, ledger, attr, dataset } kind = indicator;
    std::string object, attribute; // attr: the object path and attribute name
    std::string path;              // dataset: the dataset path
    bool indexed = false;
    long index = 0;
};

/// Parses one response name; throws gs::InputError naming it and the accepted forms.
ResponseSpec parse_response(const std::string& name);

/// The default responses: S, D, uy_wall, surface, regime.
const std::vector<std::string>& default_responses();

/// The response values of one run file as text cells (numbers in %.17g, "" when the run file
/// lacks the attribute or dataset, or the value is not finite); `rec` a complete run.
std::vector<std::string> run_responses(const RunRecord& rec, const std::vector<ResponseSpec>& r,
                                       const AnalysisOptions& o);

/// Quantile bins of one factor's values: with at most `bins` distinct values one bin per value,
/// else `bins` bins between the empirical quantiles j / bins (a value on an edge goes to the
/// lower bin). Numbers only; text factors are binned by value by the caller.
std::vector<int> quantile_bins(const std::vector<double>& v, int bins);

/// Class fractions of one categorical response in one bin of one factor at one grid point.
struct ClassRow {
    std::string grid, response, factor, bin; // bin: "v" (one value) or "[lo, hi]"
    double lo = 0, hi = 0;                   // the bin's observed values (NaN for text)
    int runs = 0;                            // runs with a class in the bin
    std::string cls;
    int count = 0;
    double fraction = 0;
};

/// The class map of one categorical response at one grid point over its two top factors.
struct ClassMap {
    std::string grid, response, ranked_by; // ranked_by: "<index> of <response>"
    std::string row_factor, col_factor;
    std::vector<std::string> row_bins, col_bins;
    std::vector<std::vector<std::string>> cells; // "class n/m" of the majority class, "" empty
    // The runs for the figure: factor values (text factors as the codes of their sorted
    // values, `row_ticks` / `col_ticks` then name them) and classes.
    std::vector<double> x, y; // row factor, column factor
    std::vector<std::string> cls;
    std::vector<std::string> row_ticks, col_ticks;
};

struct GlobalStudy {
    std::string dir, out_dir;
    std::vector<ResponseSpec> responses;
    Table design, table; // design.csv and responses.csv as read back
    TableOptions gsa;    // the options of gsa_tables (and of `study gsa`)
    TableResult result;
    std::string gsa_command; // the `study gsa` command reproducing gsa.csv
    int runs = 0, failed = 0, missing = 0;
    std::vector<std::string> failures; // "id: message" of failed and missing runs
    std::vector<LeftOut> left_out;
    std::vector<ClassRow> classes;
    std::vector<ClassMap> maps;
    bool has_sequence = false; // options.sequence_values given
    SequenceResult sequence;   // then: every sample point scored against the target
    std::vector<std::string> notes, files;
    std::string figures_note;
    AnalysisOptions options;
};

/// Reads dir/design.csv and the runs of dir/runs, writes out_dir/responses.csv (every design id
/// once, in design order; failed and missing runs with empty cells) and computes the indices and
/// the class fractions. Throws gs::InputError without design.csv, without a complete run, or
/// on inconsistent tables.
GlobalStudy analyse_global(const std::string& dir, AnalysisOptions options, std::ostream* log);

/// Writes gsa.csv, classes.csv, the scatter figures and report.md into s.out_dir.
void write_global(GlobalStudy& s, std::ostream* log);

} // namespace gs::analysis::gsa
