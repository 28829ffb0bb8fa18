// The study analysis's tables: runs.csv, left_out.csv, surface.csv, profiles.csv,
// profiles_mean.csv, fields_mean.csv, rolls.csv, eta.csv and transitions.json (formats in
// docs/analysis.md).
#pragma once

#include <string>

#include "analysis/report/results.hpp"

namespace gs::analysis {

/// Writes the tables into r.out_dir (created if needed) and adds their names to r.files.
void write_tables(AnalysisResults& r);

/// The comment lines (each starting with "# ") that open every CSV: what the file is, the study,
/// the method and the options.
std::string csv_preamble(const AnalysisResults& r, const std::string& what);

/// A number as the tables write it (8 significant digits, "nan" when not finite): the figures
/// whose data must be the tables' own numbers (order_parameters.dat) write them with it.
std::string table_number(double v);

} // namespace gs::analysis
