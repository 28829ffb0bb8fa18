// The responses of the sensitivity-global kind (docs/analysis.md, "Global sensitivity of a
// study"): what a response name means, and one run's values as responses.csv cells.
#pragma once

#include <string>
#include <vector>

#include "analysis/fields/runs.hpp"
#include "analysis/options/options.hpp"

namespace gs::analysis::gsa {

/// A response named in the options: a named observable of the run analysis
/// (analysis/run/observables.hpp: indicator for those from the field, ledger for the ledger
/// rates) or a run-file path: "/group@attribute" (an attribute), "/path/dataset" (a scalar
/// dataset) or "/path/dataset[i]" (element i of a dataset, flattened; i < 0 counts from the end).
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

} // namespace gs::analysis::gsa
