// What the neighbour list caches of the contact law without the parts' definitions: the
// per-pair coefficients of every listed pair and the per-contact spring constants the contact
// history keeps beside each slot. Each field is computed by the recipe of the part that reads it
// (engine/contact/recipe.hpp); the lists only store them, so that editing a part rebuilds the
// units that compute or use its coefficients, not every unit that holds a neighbour list.
#pragma once

#include "engine/core/box.hpp"

namespace gs::engine::contact {

/// Per-pair constants cached when the pair list is built (cached R_eff and m_eff, ARCHITECTURE.md).
/// Each field is computed by the recipe of the part that reads it (CoeffRecipe::pair).
struct PairCoeffs {
    double k_r;    // Hertz: (2/3) Y/(1-nu^2) sqrt(R_eff)    [dyn/cm^{3/2}]
    double g_r;    // Viscoelastic: gamma_n sqrt(R_eff)      [g/(cm^{1/2} s)]
    double gs_m;   // HaffWerner: gamma_s m_eff              [g/s]
    double xi_lim; // Hertz (the guard): largest allowed overlap [cm]
};

/// Spring constants of one contact (the Cundall-Strack part's per-contact recipe), cached with
/// its history slot.
struct SpringCoeffs {
    double k_t;  // dyn/cm
    double gt_m; // gamma_t m_eff, g/s
};

/// What the contact history stores for the law's tangential part (ContactLaw::history_layout):
/// the part's index in TangentialChoices (registry.hpp; -1: none) and the doubles per slot of its
/// State and of its per-contact constants. The widths of a law without history are those of
/// Cundall-Strack's (1, 2), so that the empty columns of its checkpoints keep their element sizes.
struct HistoryLayout {
    bool on = false;
    int part = -1;
    unsigned state_width = 1, coeff_width = 2;
};

/// The recipe of these coefficients (engine/contact/recipe.hpp), held behind a Box
/// (engine/core/box.hpp) by the neighbour list and the System; instantiated in
/// engine/neighbor/coeffs.cpp.
struct CoeffRecipe;
using RecipeBox = Box<CoeffRecipe>;
/// The recipe's Hertz constant k = (2/3) Y/(1-nu^2), dyn/cm^2 (for the guard's diagnosis).
double hertz_k(const CoeffRecipe& r);

} // namespace gs::engine::contact
