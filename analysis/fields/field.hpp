// Cycle-averaged fields in the container frame (docs/model.md §5.1): the run file's binned
// /fields/displacement, or a kernel coarse-graining of particle frames (kernel.hpp), on one
// square-cell grid. Re-binning merges k x k cells; seed averages pool runs at one gamma_n.
#pragma once

#include <cstddef>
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

    /// Allocates every column for grid g, means NaN, counts 0.
    void allocate(const Grid& g);
};

/// The cells a vertical column [x - width/2, x + width/2] overlaps, as (ix, overlap length in cm);
/// width <= 0 gives the cell holding x with weight 1. The column is clipped to [0, width of grid].
std::vector<std::pair<int, double>> column_weights(const Grid& g, double x, double width);

/// Merges factor x factor cells (sample-weighted means; standard errors combined as for
/// independent cells, over the cells that have one; area fraction and flux averaged over the area).
/// The grid must divide: nx % factor == 0; the top rows that do not fill a whole coarse row are
/// dropped. Throws gs::InputError otherwise or for factor < 1.
Field rebin(const Field& f, int factor);

/// Pools fields on the same grid (the seeds at one gamma_n): sample-weighted mean per cell,
/// standard error sqrt(sum (n_k se_k)^2) / sum n_k (over the fields with one), area fraction and
/// flux averaged with equal weights. Throws std::invalid_argument for an empty list or differing
/// grids.
Field pool(const std::vector<const Field*>& fields);

} // namespace gs::analysis
