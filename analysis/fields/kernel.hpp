// Kernel coarse-graining of particle frames (alternative to the paper's binning, §5.1): at grid
// node r, mass density rho(r) = <sum_i m_i W(r - r_i)>, momentum-like flux j(r) = <sum_i m_i d_i
// W(r - r_i)> with d_i the displacement per snapshot interval between consecutive frames
// (attributed to the start position, as the binning does), velocity u = j / rho, and the area
// fraction <sum_i pi R_i^2 W(r - r_i)>. Needs stored frames (scene output.snapshot_every >= 1).
#pragma once

#include <string>

#include "analysis/fields/field.hpp"
#include "analysis/fields/runs.hpp"

namespace gs::analysis {

enum class KernelType { none, gaussian, lucy };

/// none: binning. gaussian: W = exp(-r^2 / (2 width^2)) / norm, truncated at r = cutoff and
/// normalised over the truncated disc. lucy: W = 5/(pi h^2) (1 + 3 r/h)(1 - r/h)^3 for r < h,
/// h = width = cutoff (compact support; normalised in 2D).
struct KernelSpec {
    KernelType type = KernelType::none;
    double width = 1.0;  // cm: Gaussian standard deviation, or Lucy support radius h
    double cutoff = 3.0; // cm: Gaussian truncation radius (Lucy: equals width)

    /// "binning", "gaussian width 1 cm cutoff 3 cm", "lucy width 3 cm cutoff 3 cm".
    std::string describe() const;
};

/// "none"/"binning", "gaussian", "lucy"; throws gs::InputError otherwise.
KernelType parse_kernel_type(const std::string& name);
const char* kernel_type_name(KernelType t);

/// Normalised 2D kernel value at distance r (1/cm^2); 0 beyond the cutoff.
double kernel_weight(const KernelSpec& k, double r);

/// Coarse-grained field of the frames on grid g (cell centres as nodes). Standard errors from
/// blocks of frames.block_pairs consecutive frame pairs (u_b = j_b / rho_b per block); samples
/// is the summed weight times the cell area (an effective sample count); cells where it is below
/// 1e-6 hold NaN means.
Field coarse_grain(const Frames& frames, const Grid& g, const KernelSpec& k);

} // namespace gs::analysis
