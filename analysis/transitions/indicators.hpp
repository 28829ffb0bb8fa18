// Per-run roll indicators from the two folded columns (docs/model.md §5.2-5.3, with the changes
// documented in docs/analysis.md):
//   S  surface-roll indicator: mean u_x at the surface column over the top band (h - band, h);
//      > 0 is flow away from the wall along the surface (surface roll), < 0 the return flow of a
//      bulk roll. Surface rolls are present iff S > k se(S) and the return flow R < -k se(R),
//      R = mean u_x over the band of equal thickness below the positive top layer (so a deep
//      surface roll is recognised as well as a thin one).
//   D  bulk-roll indicator: (1/H) integral over (bottom, h - band) of min(u_y, 0) dy at the bulk
//      column, plus the noise floor (1/H) sum se_c dy / sqrt(2 pi) that min() adds for u = 0, so
//      D has zero mean without a downward region and changes sign where it disappears. Bulk rolls
//      are present iff D < -k se(D).
#pragma once

#include <string>

#include "analysis/profiles/profiles.hpp"

namespace gs::analysis {

struct IndicatorSpec {
    double bottom = 6.0;       // cm: boundary layer excluded below (docs/model.md §5.1)
    double surface_band = 4.0; // cm: depth of the top band
    double significance = 2.0; // k: presence needs k standard errors
};

enum class Presence { present, absent, unclear };
const char* presence_name(Presence p);

/// Regime from the two presences: "bulk rolls only", "coexisting", "surface rolls only",
/// "none" (neither present), "unclear" (either undetermined).
std::string regime_name(Presence bulk, Presence surface);

struct ColumnIndicators {
    double h_surface_col = 0, h_bulk_col = 0;   // cm, column surfaces (folded)
    double S = 0, S_se = 0;                     // cm per interval
    double R = 0, R_se = 0, R_lo = 0, R_hi = 0; // return flow and its band (cm); NaN if none
    double D_raw = 0;                           // (1/H) int min(u_y, 0) dy, docs/model.md's D
    double D = 0, D_se = 0;                     // debiased D and its standard error
    double D_lo = 0, D_hi = 0;                  // band of D (cm)
    Presence surface = Presence::unclear, bulk = Presence::unclear;
    std::string regime;
};

/// surface_col: folded u_x column (x = 30 and 70); bulk_col: folded u_y column (x = 10 and 90).
ColumnIndicators column_indicators(const FoldedColumn& surface_col, const FoldedColumn& bulk_col,
                                   double cell, const IndicatorSpec& spec);

/// Overlap-weighted mean of p.u over [lo, hi] (rows are cells of edge `cell` centred at p.y):
/// {mean, se, covered length}; NaN mean when nothing is covered.
struct BandMean {
    double mean, se, length;
};
BandMean band_mean(const Profile& p, double cell, double lo, double hi);

} // namespace gs::analysis
