// Depth profiles (docs/model.md §5.1-5.3): the field's column through x (vertical displacement at
// x = 10, horizontal at x = 30 in the paper's box) as a function of height, with the mirrored
// column x' = width - x folded in (horizontal sign flipped), per-cell standard errors, and the
// average over seeds at one gamma_n.
#pragma once

#include <vector>

#include "analysis/fields/field.hpp"

namespace gs::analysis {

enum class Component { ux, uy };

/// One column's values per row iy of the grid (NaN where the column has no samples).
struct Profile {
    std::vector<double> y;       // cm, cell centres
    std::vector<double> u;       // cm per snapshot interval (sign as stored, or flipped)
    std::vector<double> se;      // cm
    std::vector<double> samples; // samples in the column's cells (overlap-weighted)
    std::vector<double> phi;     // area fraction
};

/// The column [x - width/2, x + width/2]: per row, the overlap- and sample-weighted mean of the
/// component over the cells it covers, multiplied by sign; se = sqrt(sum (a_c n_c se_c)^2) /
/// sum a_c n_c (cells treated as independent), the sums running over the cells that have a
/// standard error (a cell sampled in fewer than two blocks has none); NaN if none has.
Profile column_profile(const Field& f, double x, double width, Component c, double sign = 1.0);

/// A column and its mirror image folded together (sample-weighted pooling per row).
struct FoldedColumn {
    double x = 0, x_mirror = 0;            // cm
    Profile left;                          // at x
    Profile right;                         // at width - x, horizontal sign flipped
    Profile folded;                        // both pooled
    double h_left = 0, h_right = 0, h = 0; // cm: column surfaces and their mean
};

/// Folds x with width - x; h is the surface per column (surface_heights). A column on the centre
/// line is not doubled.
FoldedColumn folded_column(const Field& f, const std::vector<double>& surface, double x,
                           double width, Component c);

/// Seed average at one gamma_n (equal weight per seed).
struct MeanProfile {
    std::vector<double> y;
    std::vector<double> mean;      // mean over seeds of the per-seed values
    std::vector<double> se_seeds;  // standard deviation over seeds / sqrt(n), NaN for n < 2
    std::vector<double> se_within; // sqrt(sum se_k^2) / n over the seeds that have one
    std::vector<int> n;            // seeds with a value at this height
};
MeanProfile mean_profile(const std::vector<const Profile*>& seeds);

} // namespace gs::analysis
