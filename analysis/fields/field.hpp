// Cycle-averaged fields in the container frame (docs/model.md §5.1): the run file's binned
// /fields/displacement, or a kernel coarse-graining of particle frames (kernel.hpp), on one
// square-cell grid, with the run file's exact face fluxes when it has them. Re-binning merges
// k x k cells; seed averages pool runs at one gamma_n.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gs::analysis {

/// Square cells of edge `cell` over [0, nx cell] x [0, ny cell]; cell (ix, iy) is centred at
/// ((ix + 0.5) cell, (iy + 0.5) cell); data are row-major [iy][ix], iy = 0 at the bottom y = 0.
struct Grid {
    int nx = 0, ny = 0;
    double cell = 0; // cm

    std::size_t size() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
    std::size_t at(int ix, int iy) const {
        return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
               static_cast<std::size_t>(ix);
    }
    double x(int ix) const { return (ix + 0.5) * cell; } // cm, cell centre
    double y(int iy) const { return (iy + 0.5) * cell; } // cm, cell centre
    double width() const { return nx * cell; }
    double height() const { return ny * cell; }
};

/// The exact face fluxes of a run (engine/observe/field.hpp, docs/run-file.md): the mass per
/// snapshot interval crossing each grid line segment, counted along every grain's path between
/// consecutive snapshots. fx[iy * (nx + 1) + i] crosses x = i cell in +x (row iy), fy[j * nx + ix]
/// crosses y = j cell in +y (column ix). Every crossing is counted, so each cell's net outflow is
/// (mass_start - mass_end) / intervals exactly (up to round-off).
struct FaceFluxes {
    Grid grid;
    std::vector<double> fx, fy;                          // g per snapshot interval
    std::vector<double> mass_start, mass_end, mass_mean; // [ny][nx], g
    double intervals = 0;                                // snapshot intervals of the window
    // Per-block means ([blocks][...] flat, each block a copy of the layout above); empty when
    // the run file has none. block_ux, block_uy, block_samples: the binned cell means per block.
    std::size_t blocks = 0;
    double block_intervals = 0;
    std::vector<double> block_fx, block_fy, block_ux, block_uy, block_samples;

    std::size_t nfx() const { return static_cast<std::size_t>(grid.nx + 1) * grid.ny; }
    std::size_t nfy() const { return static_cast<std::size_t>(grid.nx) * (grid.ny + 1); }
    std::size_t at_x(int i, int iy) const {
        return static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid.nx + 1) +
               static_cast<std::size_t>(i);
    }
    std::size_t at_y(int ix, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) +
               static_cast<std::size_t>(ix);
    }
    /// Net outflow of cell (ix, iy) in g per interval: the discrete divergence.
    double divergence(int ix, int iy) const {
        return fx[at_x(ix + 1, iy)] - fx[at_x(ix, iy)] + fy[at_y(ix, iy + 1)] - fy[at_y(ix, iy)];
    }
    /// The storage term: (mass_start - mass_end) / intervals, g per interval.
    double storage(int ix, int iy) const {
        const std::size_t c = grid.at(ix, iy);
        return (mass_start[c] - mass_end[c]) / intervals;
    }
};

/// One averaged field. Means are displacements per snapshot interval (cm), NaN where a cell has
/// no samples; standard errors are NaN where fewer than two blocks contributed.
struct Field {
    Grid grid;
    std::vector<double> ux, uy;       // cm per snapshot interval
    std::vector<double> ux_se, uy_se; // cm, standard error of the mean (block means)
    std::vector<double> samples;      // displacement samples (kernel: summed weight x cell area)
    std::vector<double> blocks;       // blocks behind the standard errors
    std::vector<double> phi;          // time-averaged area (solid) fraction
    std::vector<double> jx, jy;       // mass flux sum m u / (cell area intervals), g/cm
    std::vector<double> jx_se;        // g/cm, standard error of jx (binning: from ux_se)
    std::string method = "binning";   // "binning", "binning x2" (re-binned), "kernel ..."
    /// The run file's exact face fluxes on this grid (null for kernel fields and for run files
    /// written before they existed); re-binning sums them, pooling averages them.
    std::shared_ptr<const FaceFluxes> faces;

    /// Allocates every column for grid g, means NaN, counts 0.
    void allocate(const Grid& g);
};

/// The cells a vertical column [x - width/2, x + width/2] overlaps, as (ix, overlap length in cm);
/// width <= 0 gives the cell holding x with weight 1. The column is clipped to [0, width of grid].
std::vector<std::pair<int, double>> column_weights(const Grid& g, double x, double width);

/// Merges factor x factor cells (sample-weighted means; standard errors combined as for
/// independent cells, over the cells that have one; area fraction and flux averaged over the area).
/// Face fluxes (and their block means) are summed along the coarse faces and masses over the
/// coarse cells, which keeps every coarse cell's flux balance exact; the binned block means are
/// dropped.
/// The grid must divide: nx % factor == 0; the top rows that do not fill a whole coarse row are
/// dropped. Throws gs::InputError otherwise or for factor < 1.
Field rebin(const Field& f, int factor);

/// Pools fields on the same grid (the seeds at one gamma_n): sample-weighted mean per cell,
/// standard error sqrt(sum (n_k se_k)^2) / sum n_k (over the fields with one), area fraction and
/// flux averaged with equal weights; face fluxes and masses averaged with equal weights when every
/// field has them (no block means: the seeds give the errors). Throws std::invalid_argument for an
/// empty list or differing grids.
Field pool(const std::vector<const Field*>& fields);

} // namespace gs::analysis
