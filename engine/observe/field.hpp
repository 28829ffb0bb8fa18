// Cycle-averaged displacement field (docs/model.md §5.1): container-frame displacements of every
// grain between consecutive snapshots at fixed drive phases, binned into the cell that held the
// grain at the first of the two snapshots. Per cell: sample count, mean, and a standard error
// from the scatter of block means (blocks of whole cycles, which absorbs the correlation between
// successive samples). Also the time-averaged solid (area) fraction and the mass flux.
#pragma once

#include <vector>

#include "engine/core/particles.hpp"

namespace gs::engine {

class DisplacementField {
  public:
    /// Grid over [0, width] x [0, height] with square cells of edge width/round(width/cell)
    /// (so the grid is mirror-symmetric about the box centre). One block = `block_intervals`
    /// snapshot intervals.
    void setup(double width, double height, double cell, int block_intervals);

    /// Record a snapshot (container frame: x - x_box). From the second call on, the
    /// displacements since the previous snapshot are accumulated.
    void snapshot(const Particles& p, double x_box);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cell() const { return cell_; }
    long intervals() const { return intervals_; }
    long snapshots() const { return snapshots_; }
    long outside() const { return outside_; } // samples that started outside the grid

    /// Results (row-major [iy][ix], iy = 0 at the bottom). Cells without samples hold NaN for
    /// means, and NaN for standard errors with fewer than 2 blocks.
    struct Result {
        std::vector<double> ux, uy, ux_se, uy_se; // cm per snapshot interval
        std::vector<double> samples;              // displacement samples per cell
        std::vector<double> blocks;               // blocks that contributed to the s.e.
        std::vector<double> area_fraction;        // time-averaged sum pi R^2 / cell area
        std::vector<double> jx,
            jy; // mass flux: sum m u / (cell area * intervals), g/cm per interval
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

    double width_ = 0, height_ = 0, cell_ = 0;
    int nx_ = 0, ny_ = 0, block_intervals_ = 1;
    long intervals_ = 0, snapshots_ = 0, outside_ = 0, in_block_ = 0;
    std::vector<double> px_, py_;                      // previous snapshot (container frame)
    std::vector<double> sx_, sy_, n_, mx_, my_, area_; // totals
    std::vector<double> bx_, by_, bn_;                 // current block
    std::vector<double> mbx_, mby_, mbx2_, mby2_, nb_; // block-mean statistics
};

} // namespace gs::engine
