// The neighbour list's one unit that sees the contact parts: the cached per-pair constants of the
// pair and plane lists (NeighborList::fill_coeffs), the history's per-contact constants of new
// slots from the recipe of the law's tangential part (fill_fresh, contact_history.hpp), and the
// recipe's Box (engine/contact/pair_coeffs.hpp).
// The rest of engine/neighbor/ only stores what these compute, so that editing a part rebuilds
// this unit and not every unit that holds a neighbour list.
#include <cstring>
#include <type_traits>

#include "engine/contact/recipe.hpp"
#include "engine/core/box_impl.hpp"
#include "engine/neighbor/pair_list.hpp"

template class gs::engine::Box<gs::engine::contact::CoeffRecipe>;

namespace gs::engine {

double contact::hertz_k(const CoeffRecipe& r) {
    return r.k;
}

void NeighborList::fill_coeffs(const Particles& p, PairList& L, bool wall) const {
    const CoeffRecipe& r = *recipe_;
    const std::size_t n = L.size();
    L.c.resize(n);
    const Index* __restrict I = L.i.data();
    const Index* __restrict J = L.j.data();
    const double* __restrict R = p.radius.data();
    const double* __restrict m = p.mass.data();
    contact::PairCoeffs* __restrict c = L.c.data();
    for (std::size_t k = 0; k < n; ++k)
        c[k] = r.pair(R[I[k]], R[J[k]], m[I[k]], m[J[k]], wall);
}

void NeighborList::fill_coeffs(const Particles& p, PlaneList& L) const {
    const CoeffRecipe& r = *recipe_;
    L.c.resize(L.i.size());
    for (std::size_t k = 0; k < L.i.size(); ++k) {
        const auto u = static_cast<std::size_t>(L.i[k]);
        L.c[k] = r.plane(p.radius[u], p.mass[u]);
    }
}

namespace {

/// Slot k's constants of part Tan (its Coeffs as the column's doubles).
template <class Tan>
void put(HistoryColumn& h, std::size_t k, const typename Tan::Coeffs& c) {
    std::memcpy(h.coeffs.data() + k * h.coeff_width, &c, sizeof c);
}

} // namespace

void fill_fresh(HistoryColumn& h, const contact::HistoryLayout& layout, const Particles& p,
                const PairList& L, const CoeffRecipe& r, bool wall) {
    contact::with_tangential(static_cast<std::size_t>(layout.part), [&]<class C>() {
        using Tan = typename C::tangential;
        if constexpr (!std::is_empty_v<typename Tan::State>) {
            for (const std::size_t k : h.fresh) {
                const auto i = static_cast<std::size_t>(L.i[k]);
                const auto j = static_cast<std::size_t>(L.j[k]);
                put<Tan>(
                    h, k,
                    r.history_coeffs<Tan>(p.radius[i], p.radius[j], p.mass[i], p.mass[j], wall));
            }
        }
    });
}

void fill_fresh(HistoryColumn& h, const contact::HistoryLayout& layout, const Particles& p,
                const PlaneList& L, const CoeffRecipe& r) {
    contact::with_tangential(static_cast<std::size_t>(layout.part), [&]<class C>() {
        using Tan = typename C::tangential;
        if constexpr (!std::is_empty_v<typename Tan::State>) {
            for (const std::size_t k : h.fresh) {
                const auto i = static_cast<std::size_t>(L.i[k]);
                put<Tan>(h, k, r.history_coeffs_plane<Tan>(p.radius[i], p.mass[i]));
            }
        }
    });
}

} // namespace gs::engine
