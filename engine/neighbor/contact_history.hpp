// Per-contact history of a tangential part that declares a non-empty State (Cundall-Strack's
// zeta, docs/model.md §1.4b; any part's, engine/contact/parts/tangential.hpp): the part's State
// of every slot of the candidate lists, kept parallel to the lists and carried across list
// rebuilds by pair identity (stable particle ids), with the part's per-contact constants
// (Coeffs) beside it. The history stores both as records of doubles whose widths the part
// declares (contact::HistoryLayout); the law loads and stores them (engine/contact/law.hpp).
// Laws without history never enable it.
#pragma once

#include <cstdint>
#include <cstring>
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

/// History of one candidate list, slot k belonging to the list's pair k: the doubles
/// [k w, (k + 1) w) of `state` (w = state_width) and of `coeffs` (w = coeff_width).
struct HistoryColumn {
    std::vector<double> state;      // the part's State per slot; all 0 = no contact (or new)
    std::vector<double> coeffs;     // the part's per-contact constants per slot
    std::vector<std::uint64_t> key; // pair identity: (id_i << 32) | id_j, i the lower id
    std::size_t state_width = 1, coeff_width = 2; // doubles per slot (set by set_history)

    /// Scratch of the last remap: the old slots grouped by the first id of their key (CSR:
    /// old[start[a] .. start[a + 1]) are the slots whose key starts with id a), their records in
    /// old_state and old_coeffs.
    struct Old {
        std::uint32_t partner; // second id of the key
        std::uint32_t slot;    // the old slot
    };
    std::vector<Old> old;
    std::vector<double> old_state, old_coeffs;
    std::vector<std::int32_t> start, cursor;
    std::vector<std::size_t> fresh; // slots of the last remap that took new constants

    std::size_t size() const { return key.size(); }
    /// Bytes held, scratch included.
    std::size_t bytes() const {
        return capacity_bytes(state, coeffs, key, old, old_state, old_coeffs, start, cursor, fresh);
    }
    void clear() {
        state.clear();
        coeffs.clear();
        key.clear();
        old.clear();
        fresh.clear();
    }
    /// The State and the constants of slot k as the part's types (tests, diagnostics).
    template <class T>
    T state_as(std::size_t k) const {
        T v;
        std::memcpy(&v, state.data() + k * state_width, sizeof v);
        return v;
    }
    template <class T>
    T coeffs_as(std::size_t k) const {
        T v;
        std::memcpy(&v, coeffs.data() + k * coeff_width, sizeof v);
        return v;
    }
    /// The first double of the State of the pair with key `k` (0 if it has none; Cundall-Strack's
    /// zeta), by a linear scan of the slots; for tests and diagnostics, not for the time loop.
    double find(std::uint64_t k) const;
};

/// The five lists' histories: grain-grain, grain-wall particle, left and right flat wall, floor.
struct ContactHistory {
    bool enabled = false;
    contact::HistoryLayout layout; // the law's tangential part and its record widths
    bool stale_coeffs = true;      // recompute every slot's spring constants at the next remap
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

/// After NeighborList::build: give every slot of the new lists the State its pair had in the old
/// lists (zeros for a pair that had none), and the slot's constants: carried with the pair,
/// from the list's recipe for new pairs (or all pairs when stale_coeffs). The old slots are
/// grouped by their first id (counting sort), and each new slot scans its id's few old entries:
/// O(pairs + particles), no allocation once the vectors have reached their working size.
/// Called by NeighborList::build when enabled.
void remap(ContactHistory& h, const Particles& p, const NeighborList& nl);

/// The constants of the slots `h.fresh` of a pair or plane list's history, from the recipe of the
/// tangential part `layout.part` (engine/neighbor/coeffs.cpp, the unit that sees the parts).
void fill_fresh(HistoryColumn& h, const contact::HistoryLayout& layout, const Particles& p,
                const PairList& L, const contact::CoeffRecipe& r, bool wall);
void fill_fresh(HistoryColumn& h, const contact::HistoryLayout& layout, const Particles& p,
                const PlaneList& L, const contact::CoeffRecipe& r);

} // namespace gs::engine
