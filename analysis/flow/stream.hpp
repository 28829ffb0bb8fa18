// Pattern cross-check independent of the two columns (docs/model.md §5.3): the stream function of
// the averaged mass flux, psi(x, y) = integral_0^y j_x dy' (j_x = d psi/dy, j_y ~ -d psi/dx), is
// folded onto the left half (psi_f(x) = (psi(x) - psi(width - x)) / 2, the mirror image of a
// counter-rotating right half), and its significant cells are counted: connected regions inside
// the bed (bottom < y < surface) where |psi_f| exceeds both k standard errors and a fraction of
// the largest |psi_f|. A maximum is a counter-clockwise cell (the bulk roll of the left half,
// down along the wall), a minimum a clockwise one (the surface-type roll). That psi does not
// close; the closing one, from exact face fluxes (else a divergence-free projection), is
// StreamFunction / stream_of below, for the classifiers built on it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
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

/// The stream function of the cycle-averaged mass flux at the grid nodes (docs/analysis.md,
/// "Stream function"): node (i, j) at (i cell, j cell), i = 0..nx, j = 0..ny, g per snapshot
/// interval, with j_x = d psi / dy and j_y = -d psi / dx, i.e. the flux across a vertical face
/// is psi(upper node) - psi(lower node) and across a horizontal face psi(left) - psi(right).
struct StreamFunction {
    Grid grid;                  // the cells; psi lives on their corners
    std::vector<double> psi;    // [(ny + 1)][(nx + 1)]
    std::vector<double> psi_se; // standard error from the block means; NaN without blocks
    /// Standard error of the folded psi, 0.5 (psi(i, j) - psi(nx - i, j)), from the blocks' folded
    /// values (the two mirror nodes' block fluctuations are correlated: a flicker of one cell
    /// spanning the box moves both the same way and leaves the fold). Same layout and rule.
    std::vector<double> psi_fold_se;
    std::size_t se_blocks = 0; // blocks behind psi_se (0: none)
    bool exact = false;        // from exact face fluxes (else the approximate projection)
    std::string method;        // "face fluxes" or "projection of the binned flux (approximate)"
    // Closure (exact face fluxes only; psi = 0 at node (0, 0) by construction). The walls, the
    // bottom and the top of the grid should carry no flux, so psi should vanish on the whole
    // boundary; what the right wall and the top hold instead is
    //   residual      max |psi| over the nodes of the right wall (i = nx) and the top (j = ny);
    //   boundary_flux max |psi| those nodes get from the fluxes across the grid's boundary alone
    //                 (along the bottom and up the right wall; up the left wall and along the top);
    //   storage       max over the top nodes of |sum of (mass_start - mass_end) / intervals over
    //                 the cells of the columns left of the node|: the mass the bed moved between
    //                 the window's first and last snapshot, which a time average of a finite
    //                 window cannot close;
    //   defect        max |psi - (boundary part + storage part)| on those nodes: round-off only.
    // So residual <= boundary_flux + storage + defect, and with no flux across the boundary the
    // residual is the storage term.
    double residual = 0, boundary_flux = 0, storage = 0, defect = 0;
    std::size_t at(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx + 1) +
               static_cast<std::size_t>(i);
    }
};

/// How the block means give psi's standard error (psi_block_se).
///   plain: the scatter of the blocks' psi, se = sd / sqrt(groups);
///   storage_telescoped (default): each block's face fluxes split into their divergence-free part
///   and the gradient part that carries the block's storage (the mass its cells gained or lost
///   between the block's first and last snapshot). The storage of consecutive blocks telescopes
///   in their mean (a mass that left a cell in one block and returned in the next cancels), so
///   its share of the mean's error is sd_b(storage psi) / groups, not / sqrt(groups): se =
///   sd_b(divergence-free psi) / sqrt(groups) + sd_b(storage psi) / groups (the sum of the two
///   standard deviations bounds that of their sum whatever their correlation).
enum class BlockError { plain, storage_telescoped };

/// psi from exact face fluxes: psi(0, 0) = 0, along the bottom line with the horizontal faces
/// (psi(i + 1, 0) = psi(i, 0) - fy(i, 0)), then up each vertical line with the vertical faces
/// (psi(i, j + 1) = psi(i, j) + fx(i, j)); the closure as described above; psi_se from the
/// block means (merge_blocks consecutive stored blocks per block; see psi_block_se).
StreamFunction stream_from_faces(const FaceFluxes& f, int merge_blocks = 1,
                                 BlockError rule = BlockError::storage_telescoped);

/// Fallback for fields without face fluxes (older run files, kernel fields): the divergence-free
/// projection of the binned mass flux. Face fluxes are estimated from the cell-centred jx, jy
/// (the mean of the two cells beside an interior face, times the face length; zero across the
/// walls, the bottom and the top) and psi at the interior nodes minimises the squared mismatch
/// with them, psi = 0 on the whole boundary: a discrete Poisson problem (5-point Laplacian, the
/// curl of the estimated fluxes as source), solved by sparse Cholesky (Eigen). Approximate: the
/// binned flux credits each displacement to its start cell, so it is not the flux through the
/// faces, and the projection hides any storage term. NaN fluxes count as 0. No psi_se.
StreamFunction stream_projection(const Field& f);

/// stream_from_faces(*f.faces) when the field has face fluxes, else stream_projection(f).
StreamFunction stream_of(const Field& f);

/// Standard error of psi at every node from the stored block means: psi of each block (the same
/// integration), grouped `merge` consecutive blocks at a time (a trailing incomplete group is
/// left out), se = sd(group psi) / sqrt(groups) (BlockError::plain) or with the groups' storage
/// telescoped (BlockError::storage_telescoped, above). NaN everywhere with fewer than two groups.
/// Comparing merge = 1, 2, 4, ... is a blocking analysis: while the groups are shorter than the
/// flow's correlation time the se grows with merge, and it levels off once they are independent.
/// fold_se (when given): the same for the folded psi at every node (psi_fold_se).
std::vector<double> psi_block_se(const FaceFluxes& f, int merge, std::size_t* groups = nullptr,
                                 BlockError rule = BlockError::storage_telescoped,
                                 std::vector<double>* fold_se = nullptr);

/// The divergence-free part of one layout of face fluxes on grid g (fx [ny][nx + 1], fy
/// [ny + 1][nx], g per interval): F - grad phi with the cells' 5-point Laplacian of phi equal to
/// F's divergence (no gradient flux through the grid's boundary faces; phi = 0 at cell 0, which
/// takes any net outflow of the whole grid). Written to fx_out, fy_out (same layouts).
class DivergenceFree {
  public:
    explicit DivergenceFree(const Grid& g);
    ~DivergenceFree();
    DivergenceFree(const DivergenceFree&) = delete;
    DivergenceFree& operator=(const DivergenceFree&) = delete;
    void apply(const double* fx, const double* fy, double* fx_out, double* fy_out) const;

  private:
    struct Impl;
    Grid g_;
    std::unique_ptr<Impl> impl_;
};

/// Standard error of the mean of a series of block values, blocks merged `merge` at a time; NaN
/// with fewer than two merged blocks. blocking_curve() gives it for merge = 1, 2, 4, ... while at
/// least `min_groups` merged blocks remain.
double block_se(const std::vector<double>& blocks, int merge);
std::vector<std::pair<int, double>> blocking_curve(const std::vector<double>& blocks,
                                                   int min_groups = 4);

/// psi of several runs (the seeds at one point) on one grid: the mean per node, the standard
/// error of that mean from the seed scatter (sd / sqrt(seeds), NaN with one seed) and the seed
/// count, so that callers can take a t-quantile with seeds - 1 degrees of freedom. Throws
/// std::invalid_argument for no fields or differing grids.
struct SeedPsi {
    Grid grid;
    std::vector<double> mean, se; // [(ny + 1)][(nx + 1)]
    int seeds = 0;
    std::size_t at(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx + 1) +
               static_cast<std::size_t>(i);
    }
};
SeedPsi pool_seed_psi(const std::vector<const StreamFunction*>& runs);

/// Node values averaged onto the cell centres (mean of each cell's four corners), [ny][nx].
std::vector<double> cell_centred(const Grid& g, const std::vector<double>& node_values);

/// Wall-gap cells: cells of the two wall columns that the bed leaves during part of a cycle.
/// Flagged where the cell's time-averaged area fraction is below `ratio` times that of the cell
/// `ref_offset` columns further in on the same row, and that cell is inside the bed (area
/// fraction >= min_phi). The binned field's u there is biased (each displacement is credited to
/// the cell where it starts, and only grains in the gap at the snapshot phase start there);
/// face fluxes are not. [ny][nx], 1 for a flagged cell.
std::vector<int> wall_gap_cells(const Field& f, double ratio = 0.8, int ref_offset = 2,
                                double min_phi = 0.3);

/// Cell u_x from the face fluxes: the mean of the cell's two vertical faces' flux per unit length
/// divided by the time-averaged mass per unit area, cm per interval (NaN without mass), to set
/// beside the binned ux. [ny][nx].
std::vector<double> face_ux(const FaceFluxes& f);

/// The former psi at cell centres: the sum of j_x dy over the rows below plus half the own row
/// (NaN flux as 0). It does not close (the binned wall columns' bias accumulates up every column:
/// docs/analysis.md "Stream function"); the pattern below and its CI bands still use it until a
/// classifier on stream_of() replaces them.
std::vector<double> stream_function(const Field& f);

/// The folded pattern inside the bed (bottom < y < surface; surface in cm).
Pattern stream_pattern(const Field& f, double surface, const PatternSpec& spec);

} // namespace gs::analysis
