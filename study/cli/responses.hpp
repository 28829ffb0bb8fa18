// The refinement responses evaluated with the analysis (responses.cpp); part of the `study`
// binary, not of the study library.
#pragma once

namespace gs::study {

/// Registers W, S, D, D_raw, R, uy_wall (signs of seed means) and regime, regime_pattern
/// (majority classes) for sweep `refine:` blocks (study/sweep/refine.hpp).
void register_analysis_responses();

} // namespace gs::study
