// Cycle-averaged displacement field (docs/model.md §5.1): container-frame displacements of every
// grain between consecutive snapshots at fixed drive phases, binned into the cell that held the
// grain at the first of the two snapshots. Per cell: sample count, mean, and a standard error
// from the scatter of block means (blocks of whole cycles, which absorbs the correlation between
// successive samples). Also the time-averaged solid (area) fraction and the mass flux.
//
// Exact face fluxes: every displacement sample is also followed along the straight path from
// its start to its end, and its mass is added (signed) to every grid line segment the path
// crosses: vertical lines x = i cell (faces of [ny][nx + 1]) and horizontal lines y = j cell
// ([ny + 1][nx]). A cell's net outflow over the run is then exactly the mass it held at the first
// snapshot less the mass it holds at the last (both recorded), so a stream function built from
// these fluxes closes up to that storage term (docs/analysis.md#stream-function). Per-block means
// of the face fluxes and of the cell means are kept so that errors can be formed from any
// multiple of the block length (blocking analysis).
#pragma once

#include <vector>

#include "engine/core/particles.hpp"

namespace gs::engine {

class DisplacementField {
  public:
    /// Grid over [0, width] x [0, height] with square cells of edge width/round(width/cell)
    /// (so the grid is mirror-symmetric about the box centre). One block = `block_intervals`
    /// snapshot intervals. `max_intervals` (the intervals the run will record, if known) reserves
    /// the per-block storage so that snapshot() does not allocate after the first call.
    void setup(double width, double height, double cell, int block_intervals,
               long max_intervals = 0);

    /// Record a snapshot (container frame: x - x_box). From the second call on, the
    /// displacements since the previous snapshot are accumulated.
    void snapshot(const Particles& p, double x_box);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cell() const { return cell_; }
    long intervals() const { return intervals_; }
    long snapshots() const { return snapshots_; }
    long outside() const { return outside_; } // samples that started outside the grid
    int block_intervals() const { return block_intervals_; }
    /// Complete blocks so far (a trailing partial block enters the totals, not the blocks).
    long complete_blocks() const { return blocks_done_; }
    /// Per-block means, block-major: block b's values start at b * (size of one block's field).
    /// Face fluxes in g per snapshot interval ([ny][nx + 1] and [ny + 1][nx] per block); cell
    /// means of ux, uy in cm per interval (NaN without samples in the block) and the block's
    /// sample counts ([ny][nx] per block). The block mean of ux is exactly the value whose
    /// scatter gives Result::ux_se.
    const std::vector<double>& block_flux_x() const { return blk_fx_; }
    const std::vector<double>& block_flux_y() const { return blk_fy_; }
    const std::vector<double>& block_ux() const { return blk_ux_; }
    const std::vector<double>& block_uy() const { return blk_uy_; }
    const std::vector<double>& block_samples() const { return blk_n_; }

    /// Results (row-major [iy][ix], iy = 0 at the bottom). Cells without samples hold NaN for
    /// means, and NaN for standard errors with fewer than 2 blocks.
    struct Result {
        std::vector<double> ux, uy, ux_se, uy_se; // cm per snapshot interval
        std::vector<double> samples;              // displacement samples per cell
        std::vector<double> blocks;               // blocks that contributed to the s.e.
        std::vector<double> area_fraction;        // time-averaged sum pi R^2 / cell area
        std::vector<double> jx,
            jy; // mass flux: sum m u / (cell area * intervals), g/cm per interval
        // Face fluxes, g per interval: flux_x[iy * (nx + 1) + i] crosses x = i cell in +x,
        // flux_y[j * nx + ix] crosses y = j cell in +y; zero (not NaN) without crossings.
        std::vector<double> flux_x, flux_y;
        // Mass of the grains centred in the cell (g): time average over all snapshots, and at
        // the first and last snapshot (the storage term of the flux balance).
        std::vector<double> mass_mean, mass_start, mass_end;
    };
    Result result() const;

    // --- checkpoint (engine/observe/field_checkpoint.hpp) ---
    /// Visits every member with a(name, member), for StateWriter/StateReader
    /// (engine/io/checkpoint.hpp). Defined in field_checkpoint.hpp: a member added here is added
    /// there too (a size check in engine/run/simulation.cpp fails to compile until it is).
    template <class A>
    void checkpoint_state(A& a);
    // --- end checkpoint ---

  private:
    void close_block();
    int cell_index(double xc, double y) const;
    int mass_cell(double xc, double y) const; // floor convention of the face fluxes
    void add_path(double x0, double y0, double x1, double y1, double m);

    double width_ = 0, height_ = 0, cell_ = 0;
    int nx_ = 0, ny_ = 0, block_intervals_ = 1;
    long intervals_ = 0, snapshots_ = 0, outside_ = 0, in_block_ = 0;
    std::vector<double> px_, py_;                      // previous snapshot (container frame)
    std::vector<double> sx_, sy_, n_, mx_, my_, area_; // totals
    std::vector<double> bx_, by_, bn_;                 // current block
    std::vector<double> mbx_, mby_, mbx2_, mby2_, nb_; // block-mean statistics
    std::vector<double> fx_, fy_, bfx_, bfy_;          // face fluxes: totals, current block
    std::vector<double> mass_sum_, mass_start_, mass_now_;
    std::vector<double> blk_fx_, blk_fy_, blk_ux_, blk_uy_, blk_n_; // stored block means
    long blocks_done_ = 0;
};

} // namespace gs::engine
