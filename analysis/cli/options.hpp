// The `analysis:` block of a study's sweep.yaml (docs/analysis.md, "Options"), read into the
// AnalysisOptions of analysis/options/options.hpp (which this header brings along).
#pragma once

#include <string>

#include "analysis/options/options.hpp"

namespace gs::analysis {

/// Applies the `analysis:` block of a sweep file's text (nothing if there is none). Keys:
/// cell, columns.{bulk_x, surface_x, width}, bottom, surface.{band, fraction}, significance,
/// bootstrap.{count, seed}, kernel.{type, width, cutoff}, pattern.{threshold, min_cells,
/// significance}, figures, particles.{colour, run}, fig1.{base, count}, kind (damping |
/// accuracy | sensitivity | stability | sensitivity-global), collisions (a folder, relative to
/// the working directory), responses (a list or comma-separated), gsa.{method, confidence,
/// levels}, classes.{bins, rank_by}, sequence.{axis, response, values, classes}
/// (sensitivity-global: a target sequence), axes (phase-map: two scene keys), level (phase-map).
/// Throws gs::InputError naming the file, line and key for unknown keys, wrong types and YAML
/// syntax errors.
void apply_analysis_block(AnalysisOptions& o, const std::string& yaml_text,
                          const std::string& source);

} // namespace gs::analysis
