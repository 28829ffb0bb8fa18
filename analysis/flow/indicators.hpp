// Per-run roll indicators from the two folded columns (docs/model.md §5.2-5.3, with the changes
// documented in docs/analysis.md):
//   S     surface-roll indicator: mean u_x at the surface column over the top band (h - band, h);
//         > 0 is flow away from the wall along the surface (surface roll), < 0 the return flow of
//         a bulk roll. A fixed band: S is a linear, unbiased estimate of the band's mean flow.
//   R     return flow of a surface roll: the mean u_x over the return-flow lobe below the positive
//         top layer (the contiguous rows where the smoothed u_x < 0 with the largest integral, so
//         a shallow dip does not stop it), the lobe chosen on the mirror column and evaluated on
//         this one, both ways (cross-fitting: the region is independent of the values averaged).
//   D_ho  bulk-roll indicator (the one the presences and gamma_2 use): (1/H) times the integral
//         of u_y over the downward region of the bulk column within (bottom, h - band), the
//         region chosen on the mirror column and evaluated on this one, both ways; no downward
//         row in the selecting column: its most downward row. Given the region, its expectation
//         is the true (1/H) integral over that region: exactly zero bias for a fixed region, and
//         never negative in expectation when no true flow is downward.
//   D     the former indicator, kept for comparison (and the CI bands): (1/H) integral of
//         min(u_y, 0) plus the noise floor (1/H) sum se dy / sqrt(2 pi); exact only where the
//         true flow is zero, biased by +0.40 se per row of clear downward flow (towards
//         "absent"). No unbiased estimator of min(mu, 0) exists (see indicators.cpp).
// Presences from one-sided tests at the level alpha = Phi(-significance): S > 0 and R < 0 for
// surface rolls, D_ho < 0 for bulk rolls. Per run the tests use the run's block standard errors
// (what they mean: docs/analysis.md, "Errors"); over a study, control_presences adjusts them
// for multiplicity (Benjamini-Hochberg).
#pragma once

#include <string>
#include <vector>

#include "analysis/profiles/profiles.hpp"

namespace gs::analysis {

struct IndicatorSpec {
    double bottom = 6.0;       // cm: boundary layer excluded below (docs/model.md §5.1)
    double surface_band = 4.0; // cm: depth of the top band
    double significance = 2.0; // k: one-sided level alpha = Phi(-k) (0.0228 for k = 2)
};

enum class Presence { present, absent, unclear };
const char* presence_name(Presence p);

/// Regime from the two presences: "bulk rolls only", "coexisting", "surface rolls only",
/// "none" (neither present), "unclear" (either undetermined).
std::string regime_name(Presence bulk, Presence surface);

struct ColumnIndicators {
    double h_surface_col = 0, h_bulk_col = 0;   // cm, column surfaces (folded)
    double S = 0, S_se = 0;                     // cm per interval
    double R = 0, R_se = 0, R_lo = 0, R_hi = 0; // return flow and its lobe (cm); NaN if none
    double D_raw = 0;                           // (1/H) int min(u_y, 0) dy, docs/model.md's D
    double D = 0, D_se = 0;                     // noise-floor D (former) and its standard error
    double D_lo = 0, D_hi = 0;                  // band of D (cm)
    double D_ho = 0, D_ho_se = 0;               // cross-fitted signed D (see above)
    double D_ho_length = 0;                     // cm: mean length of the two selected regions
    bool cross_fitted = true; // false: the column is on the centre line (own-profile regions)
    // One-sided p-values of the presence tests (normal, block standard errors): P(S >= s | 0),
    // P(R <= r | 0), P(D_ho <= d | 0). NaN without a standard error.
    double p_S = 0, p_R = 0, p_D = 0;
    Presence surface = Presence::unclear, bulk = Presence::unclear;
    std::string regime;
};

/// surface_col: folded u_x column (x = 30 and 70); bulk_col: folded u_y column (x = 10 and 90).
/// Presences from single tests at alpha = Phi(-spec.significance).
ColumnIndicators column_indicators(const FoldedColumn& surface_col, const FoldedColumn& bulk_col,
                                   double cell, const IndicatorSpec& spec);

/// Presences from the p-values with a multiplicity control over all the tests of a study (three
/// per run: S, R, D_ho): Benjamini-Hochberg at level alpha (false discovery rate; valid for
/// independent or positively dependent tests). A rejected test marks its feature present; S not
/// rejected: surface absent; S rejected but R not: unclear. Returns the adjusted p-value
/// threshold (0 when nothing is rejected).
double control_presences(const std::vector<ColumnIndicators*>& runs, double alpha);

/// Benjamini-Hochberg step-up: which of the p-values (NaN: never rejected) are rejected at
/// false discovery rate q.
std::vector<bool> benjamini_hochberg(const std::vector<double>& p, double q);

/// One-sided level of k standard errors: Phi(-k).
double one_sided_level(double k);

/// Overlap-weighted mean of p.u over [lo, hi] (rows are cells of edge `cell` centred at p.y):
/// {mean, se, covered length}; NaN mean when nothing is covered.
struct BandMean {
    double mean, se, length;
};
BandMean band_mean(const Profile& p, double cell, double lo, double hi);

/// The return-flow lobe of a u_x profile below `top` (the top band's lower edge) and above
/// `bottom`: first the positive top layer is followed down (3-row running mean > 0), then among
/// the contiguous runs of rows with running mean < 0 the one with the most negative integral is
/// taken. {lo, hi} in cm; NaN when there is none.
std::pair<double, double> return_lobe(const Profile& p, double cell, double bottom, double top);

} // namespace gs::analysis
