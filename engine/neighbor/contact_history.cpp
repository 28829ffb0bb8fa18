// Carrying the per-contact history across neighbour-list rebuilds (see contact_history.hpp). The
// records are moved as doubles of the widths the part declares; only the constants of new slots
// need the part (fill_fresh, engine/neighbor/coeffs.cpp).
#include "engine/neighbor/contact_history.hpp"

#include <algorithm>

#include "engine/neighbor/pair_list.hpp"

namespace gs::engine {

namespace {

/// Group the old slots by the first id of their key (ids < n_ids), then size the column for `n`
/// new slots.
void take_old(HistoryColumn& h, std::size_t n_ids, std::size_t n) {
    h.start.assign(n_ids + 1, 0);
    for (const std::uint64_t k : h.key)
        ++h.start[static_cast<std::size_t>(k >> 32) + 1];
    for (std::size_t a = 0; a < n_ids; ++a)
        h.start[a + 1] += h.start[a];
    h.cursor.assign(h.start.begin(), h.start.end() - 1);
    h.old.resize(h.key.size());
    for (std::size_t s = 0; s < h.key.size(); ++s) {
        const auto a = static_cast<std::size_t>(h.key[s] >> 32);
        h.old[static_cast<std::size_t>(h.cursor[a]++)] = {
            static_cast<std::uint32_t>(h.key[s] & 0xffffffffu), static_cast<std::uint32_t>(s)};
    }
    h.old_state.swap(h.state);
    h.old_coeffs.swap(h.coeffs);
    h.state.resize(n * h.state_width);
    h.coeffs.resize(n * h.coeff_width);
    h.key.resize(n);
    h.fresh.clear();
}

/// The old slot of `key`, or nullptr.
const HistoryColumn::Old* carried(const HistoryColumn& h, std::uint64_t key) {
    const auto a = static_cast<std::size_t>(key >> 32);
    if (a + 1 >= h.start.size()) return nullptr;
    const auto b = static_cast<std::uint32_t>(key & 0xffffffffu);
    for (auto s = h.start[a]; s < h.start[a + 1]; ++s) {
        if (h.old[static_cast<std::size_t>(s)].partner == b)
            return &h.old[static_cast<std::size_t>(s)];
    }
    return nullptr;
}

/// Slot k of the new column: its pair's old State (zeros if none) and constants (if carried and
/// not stale; else k is marked fresh). WS, WC: the record widths when known at compile time (0:
/// the column's), so that the copies of the usual widths compile to moves, not memmove calls.
template <std::size_t WS, std::size_t WC>
[[gnu::always_inline]] inline void carry(HistoryColumn& h, std::size_t k, bool stale) {
    const HistoryColumn::Old* o = carried(h, h.key[k]);
    const std::size_t ws = WS ? WS : h.state_width, wc = WC ? WC : h.coeff_width;
    double* st = h.state.data() + k * ws;
    if (o)
        std::copy_n(h.old_state.data() + o->slot * ws, ws, st);
    else
        std::fill_n(st, ws, 0.0);
    if (o && !stale)
        std::copy_n(h.old_coeffs.data() + o->slot * wc, wc, h.coeffs.data() + k * wc);
    else
        h.fresh.push_back(k);
}

/// Keys and carried records of the n slots of the new column (key_of(k): slot k's pair key), the
/// widths dispatched once: Cundall-Strack's (1, 2), Mindlin's (2, 2), else any.
template <class KeyOf>
void carry_all(HistoryColumn& h, std::size_t n, bool stale, KeyOf key_of) {
    auto run = [&]<std::size_t WS, std::size_t WC>() {
        for (std::size_t k = 0; k < n; ++k) {
            h.key[k] = key_of(k);
            carry<WS, WC>(h, k, stale);
        }
    };
    if (h.state_width == 1 && h.coeff_width == 2)
        run.template operator()<1, 2>();
    else if (h.state_width == 2 && h.coeff_width == 2)
        run.template operator()<2, 2>();
    else
        run.template operator()<0, 0>();
}

void remap_pairs(HistoryColumn& h, const contact::HistoryLayout& layout, const Particles& p,
                 const PairList& L, const CoeffRecipe& r, bool wall, bool stale) {
    take_old(h, static_cast<std::size_t>(p.n), L.size());
    carry_all(h, L.size(), stale, [&](std::size_t k) { return pair_key(p, L.i[k], L.j[k]); });
    fill_fresh(h, layout, p, L, r, wall);
}

void remap_plane(HistoryColumn& h, const contact::HistoryLayout& layout, const Particles& p,
                 const PlaneList& L, const CoeffRecipe& r, bool stale) {
    take_old(h, static_cast<std::size_t>(p.n), L.i.size());
    carry_all(h, L.i.size(), stale, [&](std::size_t k) { return plane_key(p, L.i[k]); });
    fill_fresh(h, layout, p, L, r);
}

} // namespace

double HistoryColumn::find(std::uint64_t k) const {
    for (std::size_t s = 0; s < key.size(); ++s) {
        if (key[s] == k) return state[s * state_width];
    }
    return 0.0;
}

void remap(ContactHistory& h, const Particles& p, const NeighborList& nl) {
    const CoeffRecipe& r = nl.recipe();
    const bool stale = h.stale_coeffs;
    remap_pairs(h.gg, h.layout, p, nl.grain_pairs(), r, false, stale);
    remap_pairs(h.gw, h.layout, p, nl.wall_pairs(), r, true, stale);
    remap_plane(h.left, h.layout, p, nl.left_plane(), r, stale);
    remap_plane(h.right, h.layout, p, nl.right_plane(), r, stale);
    remap_plane(h.floor, h.layout, p, nl.floor_plane(), r, stale);
    h.stale_coeffs = false;
}

} // namespace gs::engine
