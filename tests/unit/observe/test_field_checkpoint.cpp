// The displacement field across a checkpoint (engine/observe/field_checkpoint.hpp,
// engine/io/checkpoint.hpp): restored into a field set up as run_scene sets it up before it reads
// a checkpoint, the per-block storage keeps the capacity setup() reserved for the whole run, so
// the snapshots after a resume do not allocate (the engine's time loop allocates nothing); and the
// resumed field's blocks equal, bit for bit, those of a field that was never interrupted.
#include "engine/io/checkpoint.hpp"
#include "engine/observe/field.hpp"
#include "engine/observe/field_checkpoint.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

using namespace gs::engine;

namespace {

// A 10 x 6 cm grid of 2 cm cells (5 x 3), blocks of 2 intervals, 8 intervals: 4 blocks.
constexpr double width = 10, height = 6, cell = 2;
constexpr int block_len = 2, intervals = 8;

Particles grains() {
    Particles p;
    p.resize(4, 4);
    for (std::size_t i = 0; i < 4; ++i) {
        p.radius[i] = 0.5;
        p.mass[i] = 1.0;
    }
    return p;
}

/// Snapshot k: the four grains at positions that move from cell to cell.
void move_to(Particles& p, int k) {
    for (std::size_t i = 0; i < 4; ++i) {
        const double t = static_cast<double>(k) + static_cast<double>(i);
        p.x[i] = 5.0 + 4.0 * std::sin(0.7 * t);
        p.y[i] = 3.0 + 2.5 * std::cos(0.9 * t);
    }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

} // namespace

TEST_CASE("field: restored from a checkpoint, the block storage stays reserved",
          "[field][observe][checkpoint]") {
    DisplacementField ref, a;
    ref.setup(width, height, cell, block_len, intervals);
    a.setup(width, height, cell, block_len, intervals);
    Particles p = grains();
    // Snapshots 0..3: 3 intervals, one block complete and one open, then the checkpoint.
    for (int k = 0; k <= 3; ++k) {
        move_to(p, k);
        ref.snapshot(p, 0.1 * k);
        a.snapshot(p, 0.1 * k);
    }
    REQUIRE(a.complete_blocks() == 1);
    io::StateWriter w;
    a.checkpoint_state(w);

    DisplacementField b;
    b.setup(width, height, cell, block_len, intervals); // as run_scene does before reading
    io::StateReader r(w.bytes());
    b.checkpoint_state(r);
    r.finish();
    const std::size_t nc = static_cast<std::size_t>(b.nx() * b.ny());
    const std::size_t blocks = intervals / block_len;
    const std::vector<const std::vector<double>*> store = {
        &b.block_flux_x(), &b.block_flux_y(), &b.block_ux(), &b.block_uy(), &b.block_samples()};
    std::vector<const double*> data;
    for (const auto* v : store)
        data.push_back(v->data());
    CHECK(b.block_ux().capacity() >= blocks * nc);
    CHECK(b.block_samples().capacity() >= blocks * nc);
    CHECK(b.block_flux_x().capacity() >= blocks * static_cast<std::size_t>((b.nx() + 1) * b.ny()));
    CHECK(b.block_flux_y().capacity() >= blocks * static_cast<std::size_t>(b.nx() * (b.ny() + 1)));
    // The rest of the run: 5 more intervals, 3 more blocks, no reallocation of the storage.
    for (int k = 4; k <= intervals; ++k) {
        move_to(p, k);
        ref.snapshot(p, 0.1 * k);
        b.snapshot(p, 0.1 * k);
    }
    REQUIRE(b.complete_blocks() == static_cast<long>(blocks));
    for (std::size_t i = 0; i < store.size(); ++i) {
        INFO("block column " << i);
        CHECK(store[i]->data() == data[i]);
    }
    CHECK(same_bits(b.block_ux(), ref.block_ux()));
    CHECK(same_bits(b.block_uy(), ref.block_uy()));
    CHECK(same_bits(b.block_flux_x(), ref.block_flux_x()));
    CHECK(same_bits(b.block_samples(), ref.block_samples()));
}
