// Carrying the per-contact history across neighbour-list rebuilds (see contact_history.hpp).
#include "engine/neighbor/contact_history.hpp"

#include <algorithm>

#include "engine/neighbor/pair_list.hpp"

namespace gs::engine {

namespace {

/// Collect the old slots' non-zero zeta by key, then size the column for `n` new slots.
void take_old(HistoryColumn& h, std::size_t n) {
    h.carry.clear();
    for (std::size_t k = 0; k < h.zeta.size(); ++k) {
        if (h.zeta[k] != 0.0) h.carry.emplace_back(h.key[k], h.zeta[k]);
    }
    std::sort(h.carry.begin(), h.carry.end());
    h.zeta.resize(n);
    h.c.resize(n);
    h.key.resize(n);
}

double carried(const HistoryColumn& h, std::uint64_t key) {
    const auto it = std::lower_bound(h.carry.begin(), h.carry.end(), key,
                                     [](const auto& e, std::uint64_t k) { return e.first < k; });
    return it != h.carry.end() && it->first == key ? it->second : 0.0;
}

void remap_pairs(HistoryColumn& h, const Particles& p, const PairList& L, const CoeffRecipe& r,
                 bool wall) {
    take_old(h, L.size());
    for (std::size_t k = 0; k < L.size(); ++k) {
        const auto i = static_cast<std::size_t>(L.i[k]), j = static_cast<std::size_t>(L.j[k]);
        h.key[k] = pair_key(p, L.i[k], L.j[k]);
        h.zeta[k] = carried(h, h.key[k]);
        h.c[k] = r.spring(p.radius[i], p.radius[j], p.mass[i], p.mass[j], wall);
    }
}

void remap_plane(HistoryColumn& h, const Particles& p, const PlaneList& L, const CoeffRecipe& r) {
    take_old(h, L.i.size());
    for (std::size_t k = 0; k < L.i.size(); ++k) {
        const auto i = static_cast<std::size_t>(L.i[k]);
        h.key[k] = plane_key(p, L.i[k]);
        h.zeta[k] = carried(h, h.key[k]);
        h.c[k] = r.spring_plane(p.radius[i], p.mass[i]);
    }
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
    remap_pairs(h.gg, p, nl.grain_pairs(), r, false);
    remap_pairs(h.gw, p, nl.wall_pairs(), r, true);
    remap_plane(h.left, p, nl.left_plane(), r);
    remap_plane(h.right, p, nl.right_plane(), r);
}

} // namespace gs::engine
