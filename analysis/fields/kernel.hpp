// Kernel coarse-graining of particle frames (alternative to the paper's binning, §5.1): at grid
// node r, mass density rho(r) = <sum_i m_i W(r - r_i)>, momentum-like flux j(r) = <sum_i m_i d_i
// W(r - r_i)> with d_i the displacement per snapshot interval between consecutive frames
// (attributed to the start position, as the binning does), velocity u = j / rho, and the area
// fraction <sum_i pi R_i^2 W(r - r_i)>. Needs stored frames (scene output.snapshot_every >= 1).
// u is mass-weighted (sum m d W / sum m W); the binning's u is number-weighted (the mean over
// the grains in a cell): the two agree for equal masses and differ by the covariance of mass
// and displacement otherwise; the method string says so.
// Coverage: a position farther than the support radius from every node adds nothing; inside
// the grid the farthest point from any node is a cell corner, c / sqrt 2 away, so the support
// must exceed c / sqrt 2 (coarse_grain refuses less). The defaults derive the width from the
// cell: Lucy h = 1.5 c, where the node sum c^2 sum_n W(r - n) is within 2.5 % of 1 everywhere
// (every position weighted alike; tested), Gaussian sigma = c / 2 with the cutoff 3 sigma (the
// former defaults on the 2 cm grid; node sum within 5 % of 1).
#pragma once

#include <string>
#include <utility>

#include "analysis/fields/field.hpp"
#include "analysis/fields/runs.hpp"

namespace gs::analysis {

enum class KernelType { none, gaussian, lucy };

/// none: binning. gaussian: W = exp(-r^2 / (2 width^2)) / norm, truncated at r = cutoff and
/// normalised over the truncated disc. lucy: W = 5/(pi h^2) (1 + 3 r/h)(1 - r/h)^3 for r < h,
/// h = width = cutoff (compact support; normalised in 2D).
struct KernelSpec {
    KernelType type = KernelType::none;
    double width = 0;  // cm: Gaussian standard deviation, or Lucy support radius h; 0: auto
    double cutoff = 0; // cm: Gaussian truncation radius (Lucy: equals width); 0: auto (3 sigma)

    /// "binning", "gaussian width 1 cm cutoff 3 cm (mass-weighted; ...)", "lucy width auto ...".
    std::string describe() const;
};

/// Lucy h / cell and Gaussian sigma / cell of the automatic widths.
constexpr double kLucyAutoCells = 1.5, kGaussAutoCells = 0.5, kGaussAutoCutoff = 3.0;

/// The spec with automatic widths resolved for grid cells of edge `cell`.
KernelSpec resolve_kernel(const KernelSpec& k, double cell);

/// How the kernel covers the positions of the frames on grid g.
struct KernelCoverage {
    double uncovered = 0; // fraction of grain positions (all frames) beyond every node's reach
    double node_sum_min = 0, node_sum_max = 0; // c^2 sum_n W(r - n) over a cell's interior
    double min_support = 0;                    // cm: c / sqrt 2
};
KernelCoverage kernel_coverage(const Frames& frames, const Grid& g, const KernelSpec& k);

/// c^2 sum over nodes of W(r - n) at points spread over one interior cell: its range.
std::pair<double, double> node_sum_range(const KernelSpec& k, double cell);

/// "none"/"binning", "gaussian", "lucy"; throws gs::InputError otherwise.
KernelType parse_kernel_type(const std::string& name);
const char* kernel_type_name(KernelType t);

/// Normalised 2D kernel value at distance r (1/cm^2); 0 beyond the cutoff.
double kernel_weight(const KernelSpec& k, double r);

/// Coarse-grained field of the frames on grid g (cell centres as nodes). Standard errors from
/// blocks of frames.block_pairs consecutive frame pairs (u_b = j_b / rho_b per block); samples
/// is the summed weight times the cell area (an effective sample count); cells where it is below
/// 1e-6 hold NaN means. Automatic widths are resolved for g.cell; a support radius of at most
/// c / sqrt 2 throws gs::InputError (naming kernel.width or kernel.cutoff and the minimum). The
/// method string gives the kernel, the weighting and, when any, the uncovered fraction.
Field coarse_grain(const Frames& frames, const Grid& g, const KernelSpec& k);

} // namespace gs::analysis
