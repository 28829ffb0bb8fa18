// The analysis of one study folder, end to end (ARCHITECTURE.md, "One study"): discover the
// complete runs, build each run's field (binning or kernel), surface, columns, indicators and
// stream pattern, average seeds per gamma_n, locate the transitions with bootstrap intervals,
// tabulate eta; then write the CSV/JSON files, the figures and report.md into the output folder.
#pragma once

#include <iosfwd>
#include <string>

#include "analysis/report/results.hpp"

namespace gs::analysis {

/// Computes everything (no files written). options must already hold the sweep-file block and
/// the flags; scene-dependent defaults are resolved here. Throws gs::InputError if the folder
/// has no usable run. Progress lines go to log if not null.
AnalysisResults analyse_study(const std::string& dir, AnalysisOptions options,
                              std::ostream* log = nullptr);

/// Runs everything and writes every output (tables, figures, report.md). Returns the results.
AnalysisResults run_analysis(const std::string& dir, const AnalysisOptions& options,
                             std::ostream* log = nullptr);

} // namespace gs::analysis
