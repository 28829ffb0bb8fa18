// Carrying the per-contact history across neighbour-list rebuilds (see contact_history.hpp).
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
            static_cast<std::uint32_t>(h.key[s] & 0xffffffffu), h.zeta[s], h.c[s]};
    }
    h.zeta.resize(n);
    h.c.resize(n);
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

void remap_pairs(HistoryColumn& h, const Particles& p, const PairList& L, const CoeffRecipe& r,
                 bool wall, bool stale) {
    take_old(h, static_cast<std::size_t>(p.n), L.size());
    for (std::size_t k = 0; k < L.size(); ++k) {
        h.key[k] = pair_key(p, L.i[k], L.j[k]);
        const HistoryColumn::Old* o = carried(h, h.key[k]);
        h.zeta[k] = o ? o->zeta : 0.0;
        if (o && !stale)
            h.c[k] = o->c;
        else
            h.fresh.push_back(k);
    }
    fill_fresh(h, p, L, r, wall);
}

void remap_plane(HistoryColumn& h, const Particles& p, const PlaneList& L, const CoeffRecipe& r,
                 bool stale) {
    take_old(h, static_cast<std::size_t>(p.n), L.i.size());
    for (std::size_t k = 0; k < L.i.size(); ++k) {
        h.key[k] = plane_key(p, L.i[k]);
        const HistoryColumn::Old* o = carried(h, h.key[k]);
        h.zeta[k] = o ? o->zeta : 0.0;
        if (o && !stale)
            h.c[k] = o->c;
        else
            h.fresh.push_back(k);
    }
    fill_fresh(h, p, L, r);
}

} // namespace

double HistoryColumn::find(std::uint64_t k) const {
    for (std::size_t s = 0; s < key.size(); ++s) {
        if (key[s] == k) return zeta[s];
    }
    return 0.0;
}

void remap(ContactHistory& h, const Particles& p, const NeighborList& nl) {
    const CoeffRecipe& r = nl.recipe();
    const bool stale = h.stale_coeffs;
    remap_pairs(h.gg, p, nl.grain_pairs(), r, false, stale);
    remap_pairs(h.gw, p, nl.wall_pairs(), r, true, stale);
    remap_plane(h.left, p, nl.left_plane(), r, stale);
    remap_plane(h.right, p, nl.right_plane(), r, stale);
    remap_plane(h.floor, p, nl.floor_plane(), r, stale);
    h.stale_coeffs = false;
}

} // namespace gs::engine
