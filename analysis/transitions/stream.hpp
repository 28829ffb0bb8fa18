// Pattern cross-check independent of the two columns (docs/model.md §5.3): the stream function of
// the averaged mass flux, psi(x, y) = integral_0^y j_x dy' (j_x = d psi/dy, j_y ~ -d psi/dx), is
// folded onto the left half (psi_f(x) = (psi(x) - psi(width - x)) / 2, the mirror image of a
// counter-rotating right half), and its significant cells are counted: connected regions inside
// the bed (bottom < y < surface) where |psi_f| exceeds both k standard errors and a fraction of
// the largest |psi_f|. A maximum is a counter-clockwise cell (the bulk roll of the left half,
// down along the wall), a minimum a clockwise one (the surface-type roll).
#pragma once

#include <string>
#include <vector>

#include "analysis/fields/field.hpp"

namespace gs::analysis {

struct PatternSpec {
    double bottom = 6.0;        // cm: cells below are not searched
    double significance = 3.0;  // k: |psi_f| > k se(psi_f) (a field-wide search: stricter
                                // than the 2 s.e. of one pre-chosen band, docs/analysis.md)
    double rel_threshold = 0.2; // and |psi_f| > rel_threshold max |psi_f|
    int min_cells = 3;          // smaller regions are ignored
    bool smooth = true;         // 3 x 3 binomial smoothing of psi_f before the search
};

/// One significant circulation cell of the folded left half.
struct Roll {
    int sign = 0;        // +1 counter-clockwise (psi_f maximum), -1 clockwise (minimum)
    double psi = 0;      // g per snapshot interval, the extremum
    double x = 0, y = 0; // cm, position of the extremum
    int cells = 0;
};

struct Pattern {
    Grid half;                       // the folded left half (nx / 2 columns)
    std::vector<double> psi;         // full grid, g per interval
    std::vector<double> psi_fold;    // half grid
    std::vector<double> psi_fold_se; // half grid
    std::vector<Roll> rolls;         // strongest first
    double threshold = 0;            // relative threshold in g per interval
    bool ccw = false, cw = false;    // significant cells of either sign
    double ccw_max = 0, cw_max = 0;  // largest |psi_f| of either sign inside the bed
    /// "bulk rolls only" (counter-clockwise cells only), "coexisting" (a clockwise cell above a
    /// counter-clockwise one), "surface rolls only" (clockwise only), "none", "unclear"
    /// (clockwise below counter-clockwise).
    std::string regime;
};

/// psi at cell centres: sum of j_x dy over the rows below plus half the own row (NaN flux as 0).
std::vector<double> stream_function(const Field& f);

/// The folded pattern inside the bed (bottom < y < surface; surface in cm).
Pattern stream_pattern(const Field& f, double surface, const PatternSpec& spec);

} // namespace gs::analysis
