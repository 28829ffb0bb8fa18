// Checkpoint of the displacement field (engine/io/checkpoint.hpp): DisplacementField's
// checkpoint_state, kept apart from field.hpp so that the list of members is one place to extend.
// Every member is listed, the set-up constants too (they are cheap and make a checkpoint of
// another field grid fail loudly rather than mix).
#pragma once

#include "engine/observe/field.hpp"

namespace gs::engine {

template <class A>
void DisplacementField::checkpoint_state(A& a) {
    a("field.width", width_);
    a("field.height", height_);
    a("field.cell", cell_);
    a("field.nx", nx_);
    a("field.ny", ny_);
    a("field.block_intervals", block_intervals_);
    a("field.intervals", intervals_);
    a("field.snapshots", snapshots_);
    a("field.outside", outside_);
    a("field.in_block", in_block_);
    a("field.px", px_);
    a("field.py", py_);
    a("field.sx", sx_);
    a("field.sy", sy_);
    a("field.n", n_);
    a("field.mx", mx_);
    a("field.my", my_);
    a("field.area", area_);
    a("field.bx", bx_);
    a("field.by", by_);
    a("field.bn", bn_);
    a("field.mbx", mbx_);
    a("field.mby", mby_);
    a("field.mbx2", mbx2_);
    a("field.mby2", mby2_);
    a("field.nb", nb_);
    a("field.fx", fx_);
    a("field.fy", fy_);
    a("field.bfx", bfx_);
    a("field.bfy", bfy_);
    a("field.mass_sum", mass_sum_);
    a("field.mass_start", mass_start_);
    a("field.mass_now", mass_now_);
    a("field.blk_fx", blk_fx_);
    a("field.blk_fy", blk_fy_);
    a("field.blk_ux", blk_ux_);
    a("field.blk_uy", blk_uy_);
    a("field.blk_n", blk_n_);
    a("field.blocks_done", blocks_done_);
}

} // namespace gs::engine
