// The per-contact history (engine/neighbor/contact_history.hpp) across list rebuilds: every
// pair keeps its zeta when the lists come out in another order or the particles sit in other
// slots (grains re-sorted: stable ids), a pair that left the lists loses it, new pairs start at
// 0, flat-wall contacts are keyed per grain and wall, and switching the history off clears it.
#include "engine/neighbor/contact_history.hpp"

#include "engine/contact/recipe.hpp"
#include "engine/core/rng.hpp"
#include "engine/neighbor/pair_list.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

using namespace gs::engine;

namespace {

double sphere_mass(double r) {
    return 2.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

CoeffRecipe recipe() {
    CoeffRecipe r;
    r.k = 2.0 / 3.0 * 1e8;
    r.gamma_n = 1e3;
    r.gamma_s = 1e3;
    r.gamma_t = 1e3;
    return r;
}

/// 40 grains in a 20 x 20 cm patch (random, overlapping) above a row of 10 wall particles.
Particles cloud(std::uint64_t seed) {
    Rng rng(seed);
    Particles p;
    p.resize(50, 40);
    for (Index k = 0; k < p.n; ++k) {
        const auto u = static_cast<std::size_t>(k);
        const double r = rng.uniform(0.6, 1.4);
        p.radius[u] = r;
        p.mass[u] = sphere_mass(r);
        if (k < p.ng) {
            p.inv_mass[u] = 1.0 / p.mass[u];
            p.x[u] = rng.uniform(0.0, 20.0);
            p.y[u] = rng.uniform(1.0, 21.0);
        } else {
            p.x[u] = 2.0 * (k - p.ng);
            p.wall_x0[u - static_cast<std::size_t>(p.ng)] = p.x[u];
        }
    }
    return p;
}

NeighborList make_list(const FlatWalls& flat = {}) {
    NeighborList nl;
    nl.setup({-3.0, 25.0, -3.0, 25.0, 2.0 * 1.4 + 0.5}, 0.5, recipe(), flat);
    nl.set_history(contact::history_layout(
        contact::select_law(false, true, contact::TangentialLaw::cundall_strack)));
    return nl;
}

/// Give every slot of both pair lists a distinct non-zero zeta; returns key -> zeta.
std::map<std::uint64_t, double> fill(NeighborList& nl) {
    std::map<std::uint64_t, double> z;
    double v = 1e-4;
    for (HistoryColumn* h : {&nl.history().gg, &nl.history().gw}) {
        for (std::size_t k = 0; k < h->size(); ++k) {
            h->state[k] = (v += 1e-5) * (k % 2 ? 1 : -1);
            z[h->key[k]] = h->state[k];
        }
    }
    return z;
}

/// key -> zeta over both pair lists.
std::map<std::uint64_t, double> read(const NeighborList& nl) {
    std::map<std::uint64_t, double> z;
    for (const HistoryColumn* h : {&nl.history().gg, &nl.history().gw})
        for (std::size_t k = 0; k < h->size(); ++k)
            z[h->key[k]] = h->state[k];
    return z;
}

/// Exchange every per-particle column of slots a and b (what a re-sort by cell does).
void swap_slots(Particles& p, Index a, Index b) {
    const auto u = static_cast<std::size_t>(a), v = static_cast<std::size_t>(b);
    for (auto* c : {&p.x, &p.y, &p.vx, &p.vy, &p.omega, &p.phi, &p.radius, &p.mass, &p.inv_mass,
                    &p.inv_inertia})
        std::swap((*c)[u], (*c)[v]);
    std::swap(p.id[u], p.id[v]);
}

} // namespace

TEST_CASE("history: keys, slots and spring constants after a build", "[neighbor][history]") {
    Particles p = cloud(3);
    NeighborList nl = make_list();
    nl.build(p, 0.0);
    const ContactHistory& h = nl.history();
    REQUIRE(h.gg.size() == nl.grain_pairs().size());
    REQUIRE(h.gw.size() == nl.wall_pairs().size());
    REQUIRE(h.gg.size() > 20);
    REQUIRE(h.gw.size() >= 3);
    for (std::size_t k = 0; k < h.gg.size(); ++k) {
        const Index i = nl.grain_pairs().i[k], j = nl.grain_pairs().j[k];
        CHECK(h.gg.key[k] == pair_key(p, i, j));
        CHECK(h.gg.key[k] == pair_key(p, j, i)); // order-free
        CHECK(h.gg.state[k] == 0.0);             // first build: no contact has history yet
        const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
        const SpringCoeffs c =
            recipe().spring(p.radius[ui], p.radius[uj], p.mass[ui], p.mass[uj], false);
        CHECK(h.gg.coeffs_as<SpringCoeffs>(k).k_t == c.k_t);
        CHECK(h.gg.coeffs_as<SpringCoeffs>(k).gt_m == c.gt_m);
    }
    CHECK(pair_key(p, 3, 7) == ((std::uint64_t{3} << 32) | 7));
}

TEST_CASE("history: zeta follows its pair through rebuilds in another order and other slots",
          "[neighbor][history]") {
    Particles p = cloud(5);
    NeighborList nl = make_list();
    nl.build(p, 0.0);
    const std::map<std::uint64_t, double> before = fill(nl);
    const std::vector<Index> order0 = nl.grain_pairs().i;

    // Re-sort: move grains to other slots (ids travel with them), so the lists come out with
    // other slot pairs in another order; the container then moves (x_box = 1.3, the same
    // container-frame positions).
    for (Index a = 0; a < 20; ++a)
        swap_slots(p, a, 39 - a);
    for (Index k = 0; k < p.n; ++k)
        p.x[static_cast<std::size_t>(k)] += 1.3;
    nl.build(p, 1.3);
    CHECK(nl.grain_pairs().i != order0); // the slots and the order did change
    const std::map<std::uint64_t, double> after = read(nl);
    CHECK(after == before); // same pairs (rigid shift), each with its own zeta
    CHECK(nl.history().gg.old.size() + nl.history().gw.old.size() == before.size());
    // The spring constants travelled with their pairs (not recomputed): still the pair's own.
    const HistoryColumn& gg = nl.history().gg;
    for (std::size_t k = 0; k < gg.size(); ++k) {
        const auto i = static_cast<std::size_t>(nl.grain_pairs().i[k]);
        const auto j = static_cast<std::size_t>(nl.grain_pairs().j[k]);
        CHECK(gg.coeffs_as<SpringCoeffs>(k).k_t ==
              recipe().spring(p.radius[i], p.radius[j], p.mass[i], p.mass[j], false).k_t);
    }
}

TEST_CASE("history: a pair that left the lists loses its zeta, new pairs start at zero",
          "[neighbor][history]") {
    Particles p = cloud(8);
    NeighborList nl = make_list();
    nl.build(p, 0.0);
    const std::map<std::uint64_t, double> before = fill(nl);
    // Move grain 0 far away from everyone (out of all lists), then bring it back.
    const double x0 = p.x[0], y0 = p.y[0];
    p.x[0] = 24.0;
    p.y[0] = 24.0;
    nl.build(p, 0.0);
    std::map<std::uint64_t, double> away = read(nl);
    std::size_t dropped = 0;
    for (const auto& [key, z] : before) {
        const bool with0 = (key >> 32) == 0; // grain 0 has the lowest id
        if (with0) {
            ++dropped;
            CHECK(away.count(key) == 0);
        } else {
            CHECK(away.at(key) == z);
        }
    }
    REQUIRE(dropped > 0);
    p.x[0] = x0;
    p.y[0] = y0;
    nl.build(p, 0.0);
    for (const auto& [key, z] : read(nl))
        CHECK(z == ((key >> 32) == 0 ? 0.0 : before.at(key)));
}

TEST_CASE("history: flat-wall contacts per grain and wall, off clears everything",
          "[neighbor][history][walls]") {
    FlatWalls flat;
    flat.enabled = true;
    flat.x_left = 0.5;
    flat.x_right = 19.5;
    flat.y_start_left = flat.y_start_right = 0.0;
    Particles p = cloud(11);
    NeighborList nl = make_list(flat);
    nl.build(p, 0.0);
    HistoryColumn& left = nl.history().left;
    REQUIRE(left.size() == nl.left_plane().i.size());
    REQUIRE(left.size() > 0);
    for (std::size_t k = 0; k < left.size(); ++k) {
        CHECK(left.key[k] == plane_key(p, nl.left_plane().i[k]));
        left.state[k] = 1e-3 * static_cast<double>(k + 1);
    }
    const std::vector<std::uint64_t> keys = left.key;
    const std::vector<double> zetas = left.state;
    swap_slots(p, 0, 39);
    nl.build(p, 0.0);
    for (std::size_t k = 0; k < keys.size(); ++k)
        CHECK(left.find(keys[k]) == zetas[k]);
    nl.set_history({});
    CHECK(nl.history().gg.size() == 0);
    CHECK(nl.history().left.size() == 0);
    nl.build(p, 0.0);
    CHECK(nl.history().gg.size() == 0); // off: builds leave it alone
}
