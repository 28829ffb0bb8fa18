// The design of a sweep as a table (`study design`, <output>/design.csv): one row per design row
// with the columns id,seed,replica,block, then the sweep's varied keys (docs/studies.md,
// "Sampled designs").
#pragma once

#include <string>

#include "study/sweep/sweep.hpp"

namespace gs::study {

/// The design as CSV text: id,seed,replica,block, then Sweep::keys(), one row per design row.
std::string design_csv(const Sweep& sweep, const Expansion& e);

} // namespace gs::study
