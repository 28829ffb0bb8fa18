// DIR/analysis/report.md: the runs used and left out, the transitions found against the paper's
// gamma_n ~ 2000 and ~ 200 with eta there, the column/pattern cross-check, each run's regime,
// the figures (or why they were skipped), the options and the files.
#pragma once

#include "analysis/report/results.hpp"

namespace gs::analysis {

/// Writes r.out_dir/report.md (after write_tables and make_figures) and adds it to r.files.
void write_report(AnalysisResults& r);

} // namespace gs::analysis
