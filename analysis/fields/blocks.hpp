// The field of a shorter run read from a longer one (docs/analysis.md, "Convergence"): the run
// file keeps the means of every averaging block (10 cycles by default) of its binned field and of
// its face fluxes, and the observers never act on the dynamics, so the first K blocks of a run are
// exactly what a run averaged over K blocks alone would have binned. leading_blocks rebuilds the
// field from those blocks, so 100, 200 and 400 averaged cycles are read from one 400-cycle run.
#pragma once

#include <cstddef>

#include "analysis/fields/field.hpp"

namespace gs::analysis {

/// The field of the first `k` averaging blocks of `f` (a binned field whose faces hold block
/// means). Exact, as a run averaged over those blocks alone would store it: the cell means and
/// sample counts (sums over the blocks), the blocks behind each standard error and the standard
/// errors of the mean from the block means (the engine's formula), the face fluxes (block means
/// averaged), mass_start, and mass_end = mass_start - intervals x divergence (so every cell's
/// flux balance stays exact), the blocks themselves. Not stored per block, so approximations:
/// the area fraction phi and the time-mean cell mass stay those of the whole window (the bed's
/// packing, not its flow; the free surface is read from phi), and the mass flux jx, jy is the
/// mean grain mass x samples x u / (cell area x intervals) (the engine sums each grain's own
/// mass). k equal to the stored blocks with no partial block left returns f unchanged.
/// Throws gs::InputError (naming `what`, e.g. the run file) for a field without block means,
/// k < 1 or k above the stored count.
Field leading_blocks(const Field& f, std::size_t k, double mean_grain_mass, const char* what);

} // namespace gs::analysis
