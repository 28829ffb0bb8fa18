// `study gsa`: global sensitivity indices from plain CSV files (a design as `study design`
// writes it, and responses by run id), so that indices can be computed for the outputs of any
// code and compared with other tools (docs/analysis.md, "Global sensitivity").
#pragma once

namespace gs::analysis {

/// argv[0] is "gsa". Exit status 0, or 2 on a usage or input error.
int gsa_command(int argc, char** argv);

} // namespace gs::analysis
