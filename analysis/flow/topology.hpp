// Roll regime from the topology of the cycle-averaged flow (docs/analysis.md, "Roll cells and
// regime"): the roll cells of the folded left half are the significant extrema of the stream
// function psi of the mass flux, each with the region it encloses: the points of its sign
// connected to it above the streamline at a tenth of its extremum (and more than one standard
// error from zero, so that noise does not extend it), or up to a saddle that separates it
// significantly from a stronger co-rotating extremum. Nothing here depends on the box's aspect
// ratio, cell count or on how psi was formed: the input is psi on a lattice of points with its
// standard error, the free surface per column, the bottom and the side wall.
//
// Sign convention (left half, x from the side wall towards the mirror plane, psi = int j_x dy so
// j_x = d psi/dy, j_y = -d psi/dx): a maximum of psi is a counter-clockwise cell, whose flow on
// its wall side (left edge) is downward: a bulk roll. A minimum is clockwise, wall-side flow
// upward: a surface roll when the cell reaches the free surface, otherwise a buried cell.
//
// Significance: a field-wide search over m points, two-sided (Bonferroni: valid for any
// correlation of the noise between points, conservative where it is positively correlated, as psi
// integrated along y is), with Student-t quantiles when the standard errors are estimated from nu
// degrees of freedom; by default each point's variance is pooled over its neighbours (the few
// blocks of a run give nu = 5, whose t quantile at the Bonferroni level is 12 against the normal
// 4), with the pool's degrees of freedom from the measured correlation of the variances. A cell is
// present when its |z| exceeds the critical value at family-wise rate alpha_present, absent when
// its |z| does not reach the one at alpha (>= alpha_present), and undetermined in between; so a
// field of pure noise comes out "none" with probability >= 1 - alpha and with a cell called present
// with probability <= alpha_present.
#pragma once

#include <string>
#include <vector>

namespace gs::analysis {

/// psi on a lattice of points: point (ix, iy) at (x0 + ix spacing, y0 + iy spacing), row-major
/// [iy][ix]; column 0 is nearest the side wall, the last column nearest the mirror plane.
struct TopologyInput {
    int nx = 0, ny = 0;
    double spacing = 0;          // cm
    double x0 = 0, y0 = 0;       // cm, position of point (0, 0)
    std::vector<double> psi;     // g per snapshot interval
    std::vector<double> se;      // its standard error; points without a finite se > 0 are skipped
    double dof = 0;              // degrees of freedom of se (<= 0: taken as exact)
    std::vector<double> surface; // cm, free surface per column (NaN: column has no bed)
    double bottom = 0;           // cm: points at y <= bottom are not searched
    double wall = 0;             // cm: points at x < wall are not searched (side wall)

    std::size_t at(int ix, int iy) const {
        return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
               static_cast<std::size_t>(ix);
    }
    double x(int ix) const { return x0 + ix * spacing; }
    double y(int iy) const { return y0 + iy * spacing; }
};

struct TopologySpec {
    double alpha = 0.05;         // family-wise rate of anything but "none" in pure noise
    double alpha_present = 0.01; // family-wise rate of a cell called present in pure noise
    double touch_band = 2.0;     // a region touches a boundary within this many spacings of it
    double region_z = 2.0;       // a cell's region: its points more than region_z se from 0
    double region_level = 0.2;   // and more than this fraction of its extremum
    /// Pooled variance (0: each point's own se with dof): each point's variance is the mean of
    /// se^2 over the searched points within this many spacings, with the degrees of freedom of
    /// that mean from the correlation of the variance estimates measured on the field itself
    /// (pooled_se).
    double pool_radius = 2.0;
};

/// The pooled variance of pool_radius: se per point, its degrees of freedom, the correlations
/// r_x, r_y of horizontally and vertically neighbouring points' variance estimates it used, the
/// median pool size k and its effective number of independent estimates k_eff.
struct PooledSe {
    std::vector<double> se; // NaN where the point has no finite se > 0
    double dof = 0, r_x = 0, r_y = 0, k_eff = 1;
    int k = 0;
};

/// The pooled standard errors of a field (in.se with in.dof > 0 degrees of freedom), over the
/// points of `mask` (nonzero: searched). r_x, r_y from the lattice neighbours: E (s_i^2 -
/// s_j^2)^2 = 2 Var(s^2) (1 - r) with Var(s^2) = 2 sigma^4 / dof for Gaussian block means. The
/// pool's points (dx, dy) apart are taken as correlated by r_x^|dx| r_y^|dy| (a correlation that
/// decays at least geometrically with distance), so a pool of k points counts as k_eff = k^2 /
/// sum_ij r_ij independent estimates and dof = in.dof k_eff.
PooledSe pooled_se(const TopologyInput& in, const std::vector<char>& mask, double radius);

/// One roll cell (a significant extremum and the region it encloses).
struct RollCell {
    int sense = 0;          // +1 counter-clockwise (psi maximum), -1 clockwise (minimum)
    std::string kind;       // "bulk", "surface", "buried" (clockwise, not at the surface)
    int wall_flow = 0;      // sign of u_y along the cell's wall-side edge: -sense
    double extremum = 0;    // psi at the extremum, g per interval (signed)
    double extremum_se = 0; // its standard error
    double z = 0;           // |extremum| / se
    double saddle = 0;      // |psi| of the highest saddle on its boundary (0: bounded by 0)
    double x = 0, y = 0;    // cm, the extremum
    double cx = 0, cy = 0;  // cm, centroid of the region
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0; // cm, extent of the region's points
    double area = 0;                                   // cm^2 (points x spacing^2)
    double circulation = 0; // g per interval: |extremum| = mass flux between it and psi = 0
    double depth = 0;       // cm, below the surface to the region's lowest point in the
                            // extremum's column
    bool touches_wall = false, touches_surface = false, touches_bottom = false;
    bool touches_centre = false; // reaches the mirror plane (last column)
    int points = 0;
};

/// The class and the continuous order parameters.
struct Topology {
    std::vector<RollCell> cells; // significant cells, strongest |z| first
    /// "bulk rolls only", "coexisting", "surface rolls only", "none", "undetermined"
    std::string regime;
    std::string reason;        // why undetermined (empty otherwise)
    std::string bulk, surface; // presence of each kind: "present", "absent", "undetermined"
    int tests = 0;             // m: points searched
    double dof = 0;            // degrees of freedom of the critical values (pooled: pooled_se)
    double pool_rx = 0, pool_ry = 0; // pooled: measured correlations of neighbouring variances
    double pool_k_eff = 0;           // pooled: independent estimates per pool (median pool)
    double z_detect = 0;             // critical |z| at alpha (at or below: absent)
    double z_present = 0;            // critical |z| at alpha_present (above: present)
    double bed_area = 0;             // cm^2 searched
    // Order parameters (regardless of significance, so they vary continuously): the strongest
    // counter-clockwise extremum and the strongest clockwise extremum whose region reaches the
    // surface, g per interval, >= 0, with their standard errors and |z|.
    double gamma_bulk = 0, gamma_bulk_se = 0, z_bulk = 0;
    double gamma_surface = 0, gamma_surface_se = 0, z_surface = 0;
    /// (gamma_surface - gamma_bulk) / (gamma_surface + gamma_bulk): -1 bulk only, +1 surface only.
    double dominance = 0;
    double area_bulk = 0, area_surface = 0; // cm^2, significant cells of each kind
    /// cm: how deep below the surface the significant surface cells reach (the boundary between
    /// them and the bulk below; 0 without a surface cell).
    double boundary_depth = 0;
};

/// Classifies the folded flow.
Topology classify_topology(const TopologyInput& in, const TopologySpec& spec);

/// Per-point standard error of the mean of several fields (seeds): sd / sqrt(n) over the fields
/// with a finite value (NaN with fewer than two). All fields must have the same size.
std::vector<double> scatter_se(const std::vector<const std::vector<double>*>& fields);

/// The critical |z| of a two-sided search over m points at family-wise rate alpha (Bonferroni):
/// normal quantile for dof <= 0, Student t with dof degrees of freedom otherwise.
double critical_z(int m, double alpha, double dof);

} // namespace gs::analysis
