// Per-contact history for tangential laws with a spring (Cundall-Strack, docs/model.md §1.4b): the
// accumulated tangential displacement zeta of every slot of the candidate lists, kept parallel to
// the lists and carried across list rebuilds by pair identity (stable particle ids), plus the
// slot's spring constants. Laws without history never enable it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/contact/pair_coeffs.hpp"
#include "engine/core/particles.hpp"

namespace gs::engine {

class NeighborList;
struct PairList;
struct PlaneList;

/// Spring constants of one contact (the Cundall-Strack part's per-pair recipe).
using contact::SpringCoeffs;

/// History of one candidate list, slot k belonging to the list's pair k.
struct HistoryColumn {
    std::vector<double> zeta;       // cm; 0 = no contact (or one that has just formed)
    std::vector<SpringCoeffs> c;    // per slot
    std::vector<std::uint64_t> key; // pair identity: (id_i << 32) | id_j, i the lower id

    /// Scratch of the last remap: the old slots grouped by the first id of their key (CSR:
    /// old[start[a] .. start[a + 1]) are the slots whose key starts with id a).
    struct Old {
        std::uint32_t partner; // second id of the key
        double zeta;
        SpringCoeffs c;
    };
    std::vector<Old> old;
    std::vector<std::int32_t> start, cursor;
    std::vector<std::size_t> fresh; // slots of the last remap that took new constants

    std::size_t size() const { return zeta.size(); }
    /// Bytes held, scratch included.
    std::size_t bytes() const { return capacity_bytes(zeta, c, key, old, start, cursor, fresh); }
    void clear() {
        zeta.clear();
        c.clear();
        key.clear();
        old.clear();
        fresh.clear();
    }
    /// zeta of the pair with key `k` (0 if it has none), by a linear scan of the slots; for
    /// tests and diagnostics, not for the time loop.
    double find(std::uint64_t k) const;
};

/// The five lists' histories: grain-grain, grain-wall particle, left and right flat wall, floor.
struct ContactHistory {
    bool enabled = false;
    bool stale_coeffs = true; // recompute every slot's spring constants at the next remap
    HistoryColumn gg, gw, left, right, floor;
    std::size_t bytes() const {
        return gg.bytes() + gw.bytes() + left.bytes() + right.bytes() + floor.bytes();
    }
    void clear() {
        for (HistoryColumn* h : {&gg, &gw, &left, &right, &floor})
            h->clear();
    }
};

/// Identity of the contact between particles a and b (order-free for grain pairs: zeta and g_t
/// do not change sign when i and j swap, since n, t and u_i - u_j all flip).
inline std::uint64_t pair_key(const Particles& p, Index a, Index b) {
    auto id = [&](Index k) {
        return static_cast<std::uint64_t>(
            static_cast<std::uint32_t>(p.id[static_cast<std::size_t>(k)]));
    };
    const std::uint64_t x = id(a), y = id(b);
    return x < y ? (x << 32) | y : (y << 32) | x;
}
/// Identity of a grain's contact with a flat wall (one column per wall): (id << 32).
inline std::uint64_t plane_key(const Particles& p, Index a) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(p.id[static_cast<std::size_t>(a)]))
           << 32;
}

/// After NeighborList::build: give every slot of the new lists the zeta its pair had in the old
/// lists (0 for a pair that had none), and the slot's spring constants: carried with the pair,
/// from the list's recipe for new pairs (or all pairs when stale_coeffs). The old slots are
/// grouped by their first id (counting sort), and each new slot scans its id's few old entries:
/// O(pairs + particles), no allocation once the vectors have reached their working size.
/// Called by NeighborList::build when enabled.
void remap(ContactHistory& h, const Particles& p, const NeighborList& nl);

/// The spring constants of the slots `h.fresh` of a pair or plane list's history, from the
/// recipe (engine/neighbor/coeffs.cpp, the unit that sees the parts).
void fill_fresh(HistoryColumn& h, const Particles& p, const PairList& L,
                const contact::CoeffRecipe& r, bool wall);
void fill_fresh(HistoryColumn& h, const Particles& p, const PlaneList& L,
                const contact::CoeffRecipe& r);

} // namespace gs::engine
