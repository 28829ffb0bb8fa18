// Free surface from the time-averaged area fraction (docs/model.md §5.3, "Preliminaries"): per
// column, the highest height where the area fraction exceeds `fraction` times the column's bulk
// value, interpolated linearly between cell centres. The bulk value is the largest 3-cell running
// mean of the column's area fraction above the bottom boundary layer (y > bottom).
#pragma once

#include <vector>

#include "analysis/fields/field.hpp"

namespace gs::analysis {

struct SurfaceSpec {
    double fraction = 0.5; // surface where phi falls below fraction * bulk value
    double bottom = 6.0;   // cm: the boundary layer below is not used for the bulk value
};

/// Surface height h[ix] per column (cm); NaN for a column without grains above `bottom`.
std::vector<double> surface_heights(const Field& f, const SurfaceSpec& spec);

/// The median of the finite column heights (NaN if none): the bed's surface.
double median_surface(const std::vector<double>& h);

/// Overlap-weighted mean of h over the cells covering [x - width/2, x + width/2].
double column_surface(const Grid& g, const std::vector<double>& h, double x, double width);

} // namespace gs::analysis
