// Neighbour lists (engine/neighbor/pair_list.hpp) against the O(N^2) reference brute_force_pairs:
// random unsettled configurations, a settled and shaken scene, grains in the overflow region
// above the grid, the wall-wall exclusion, the rebuild criterion (skin/2 in the container frame)
// and the flat-wall candidate lists (cell and Verlet lists against a brute-force list).
#include "engine/neighbor/pair_list.hpp"

#include "engine/contact/recipe.hpp"
#include "engine/core/rng.hpp"
#include "engine/run/setup.hpp"
#include "engine/scene/scene_yaml.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

using namespace gs::engine;

namespace {

using PairVec = std::vector<std::pair<Index, Index>>;

constexpr double r_min = 0.6, r_max = 1.4; // cm, the scenes' radius range

double sphere_mass(double r) {
    return 2.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Radius and nominal mass of slot k (wall particles keep inverse mass 0).
void set_body(Particles& p, Index k, double r) {
    const auto u = static_cast<std::size_t>(k);
    p.radius[u] = r;
    p.mass[u] = sphere_mass(r);
    if (k < p.ng) {
        p.inv_mass[u] = 1.0 / p.mass[u];
        p.inv_inertia[u] = 1.0 / (0.4 * p.mass[u] * r * r);
    }
}

void place(Particles& p, Index k, double x, double y) {
    p.x[static_cast<std::size_t>(k)] = x;
    p.y[static_cast<std::size_t>(k)] = y;
}

// Grain-grain and grain-wall lists merged as (min, max) pairs, sorted; duplicates are kept so
// that a pair listed twice makes the comparison with the reference fail.
PairVec listed_pairs(const NeighborList& nl) {
    PairVec out;
    for (const PairList* L : {&nl.grain_pairs(), &nl.wall_pairs()})
        for (std::size_t k = 0; k < L->size(); ++k)
            out.emplace_back(std::min(L->i[k], L->j[k]), std::max(L->i[k], L->j[k]));
    std::sort(out.begin(), out.end());
    return out;
}

CoeffRecipe test_recipe() {
    CoeffRecipe r;
    r.k = 2.0 / 3.0 * 1e8;
    r.gamma_n = 1e3;
    r.gamma_s = 1e3;
    return r;
}

// Grid over [-2, width + 2] x [-2, y_hi] with the smallest legal cell for the skin.
NeighborList make_list(double width, double y_hi, double skin, const FlatWalls& flat = {}) {
    NeighborList nl;
    NeighborList::Geometry g{-2.0, width + 2.0, -2.0, y_hi, 2.0 * r_max + skin};
    nl.setup(g, skin, test_recipe(), flat);
    return nl;
}

// ng grains uniform in [x0, x1] x [y0, y1] (overlaps allowed) after a bottom row of nw wall
// particles along y = 0 from x = 0 with spacing 2 (touching or overlapping neighbours), all
// shifted by x_box into the lab frame.
Particles random_particles(std::uint64_t seed, Index ng, Index nw, double x0, double x1, double y0,
                           double y1, double x_box) {
    Rng rng(seed);
    Particles p;
    p.resize(ng + nw, ng);
    for (Index i = 0; i < ng; ++i) {
        set_body(p, i, rng.uniform(r_min, r_max));
        place(p, i, rng.uniform(x0, x1) + x_box, rng.uniform(y0, y1));
    }
    for (Index w = 0; w < nw; ++w) {
        set_body(p, ng + w, rng.uniform(r_min, r_max));
        place(p, ng + w, 2.0 * w + x_box, 0.0);
        p.wall_x0[static_cast<std::size_t>(w)] = 2.0 * w;
    }
    return p;
}

bool has_pair(const PairVec& v, Index a, Index b) {
    return std::binary_search(v.begin(), v.end(), std::make_pair(std::min(a, b), std::max(a, b)));
}

} // namespace

TEST_CASE("neighbor: random unsettled configurations equal the brute-force list", "[neighbor]") {
    const double width = 40, height = 30;
    const Index nw = 21; // wall row over [0, 40]
    for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        for (const double skin : {0.05, 0.5, 1.3}) {
            const double x_box = 0.37 * static_cast<double>(seed) - 1.0;
            Particles p = random_particles(seed, 400, nw, 0.0, width, 0.0, height, x_box);
            NeighborList nl = make_list(width, height + 2.0, skin);
            nl.build(p, x_box);
            const PairVec want = brute_force_pairs(p, skin);
            INFO("seed " << seed << ", skin " << skin << ", " << want.size() << " pairs");
            REQUIRE(want.size() > 400); // dense enough that every stencil direction is used
            CHECK(listed_pairs(nl) == want);
            CHECK(nl.overflow_count() == 0);
        }
    }
}

TEST_CASE("neighbor: grains outside the grid extent are clamped to edge cells and still pair",
          "[neighbor]") {
    // Grid x range [-2, 22], y range [-2, 22]; grains scattered over [-6, 26] x [-6, 21].
    for (const std::uint64_t seed : {11u, 12u}) {
        const double skin = 0.5, x_box = 2.5;
        Particles p = random_particles(seed, 300, 11, -6.0, 26.0, -6.0, 21.0, x_box);
        NeighborList nl = make_list(20.0, 22.0, skin);
        nl.build(p, x_box);
        CHECK(listed_pairs(nl) == brute_force_pairs(p, skin));
    }
}

TEST_CASE("neighbor: settled and shaken small.yaml, lists rebuilt on the current state",
          "[neighbor][engine]") {
    Scene s = load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    Engine e = build_engine(s);
    settle_and_start_drive(e, s);
    NeighborList& nl = e.sys.nl;
    const double skin = nl.skin();
    REQUIRE(skin == s.neighbor.skin);
    const long steps_quarter = std::lround(0.25 / (s.drive.frequency * e.sys.dt));
    for (int q = 0; q < 4; ++q) {
        e.advance(steps_quarter);
        const Particles& p = e.sys.p;
        // Between rebuilds no grain has moved more than skin/2 in the container frame, so every
        // pair touching now (distance < R_i + R_j) was within R_i + R_j + skin at the last build.
        const PairVec engine_list = listed_pairs(nl);
        for (const auto& pr : brute_force_pairs(p, 0.0)) {
            INFO("quarter " << q << ": touching pair " << pr.first << "," << pr.second);
            CHECK(has_pair(engine_list, pr.first, pr.second));
        }
        nl.build(p, e.sys.drive.x(e.sys.time()));
        const PairVec want = brute_force_pairs(p, skin);
        INFO("quarter " << q << ", " << want.size() << " pairs");
        REQUIRE(want.size() > static_cast<std::size_t>(p.ng)); // a packed bed, not a gas
        CHECK(listed_pairs(nl) == want);
    }
}

TEST_CASE("neighbor: grains in the overflow region above the grid pair correctly", "[neighbor]") {
    const double width = 20, y_hi = 20, skin = 0.5;
    SECTION("hand-placed grains high above, at and just above the grid top") {
        Particles p;
        p.resize(14, 12);
        for (Index k = 0; k < 14; ++k)
            set_body(p, k, 1.0);
        place(p, 0, 5.0, 500.0); // 0-1 overlap, 1-2 within the skin, 0-2 out of reach
        place(p, 1, 6.5, 500.3);
        place(p, 2, 8.9, 500.0);
        place(p, 3, 5.0, 1450.0); // 3-4 within the skin; 3-0 far apart in y, same x
        place(p, 4, 5.0, 1452.3);
        place(p, 5, 15.0, 1450.0); // alone
        // Just above y_hi, close to 7 just below it in the next cell column (x edge 11.71).
        place(p, 6, 11.0, y_hi + 0.01);
        place(p, 7, 12.2, y_hi - 1.5);
        place(p, 8, 3.0, y_hi); // exactly y_hi: overflow; pairs with 9 in the top row
        place(p, 9, 3.0, y_hi - 2.2);
        place(p, 10, 3.0, y_hi - 4.5); // pairs with 9 only, inside the grid
        place(p, 11, 17.0, y_hi + 0.5);
        place(p, 12, 18.5, y_hi + 0.2); // wall particle in the overflow next to grain 11
        place(p, 13, 18.5, y_hi - 1.2); // wall particle in the top row next to wall 12
        NeighborList nl = make_list(width, y_hi, skin);
        nl.build(p, 0.0);
        CHECK(nl.overflow_count() == 10); // 0-6, 8, 11, 12
        const PairVec got = listed_pairs(nl);
        CHECK(got == brute_force_pairs(p, skin));
        CHECK(has_pair(got, 0, 1));
        CHECK(has_pair(got, 1, 2));
        CHECK_FALSE(has_pair(got, 0, 2));
        CHECK(has_pair(got, 3, 4));
        CHECK_FALSE(has_pair(got, 0, 3));
        CHECK(has_pair(got, 6, 7));
        CHECK(has_pair(got, 8, 9));
        CHECK(has_pair(got, 9, 10));
        CHECK(has_pair(got, 11, 12));
        CHECK(has_pair(got, 11, 13));
        CHECK_FALSE(has_pair(got, 12, 13));
    }
    SECTION("random grains spread to twice the grid height") {
        for (const std::uint64_t seed : {21u, 22u, 23u}) {
            Particles p = random_particles(seed, 250, 11, 0.0, width, 0.0, 2.0 * y_hi, -0.8);
            NeighborList nl = make_list(width, y_hi, skin);
            nl.build(p, -0.8);
            REQUIRE(nl.overflow_count() > 50);
            CHECK(listed_pairs(nl) == brute_force_pairs(p, skin));
        }
    }
}

TEST_CASE("neighbor: wall-wall pairs are never listed, grain-wall pairs have the grain first",
          "[neighbor]") {
    // A dense bottom row plus a side column of overlapping wall particles among grains.
    const Index ng = 150, nw = 40;
    Particles p = random_particles(31, ng, nw, 0.0, 20.0, -1.0, 12.0, 0.0);
    for (Index w = 0; w < nw; ++w) {
        const bool row = w < 25;
        place(p, ng + w, row ? 0.8 * w : 0.0, row ? 0.0 : 0.8 * (w - 24));
    }
    const double skin = 0.5;
    NeighborList nl = make_list(20.0, 14.0, skin);
    nl.build(p, 0.0);
    CHECK(listed_pairs(nl) == brute_force_pairs(p, skin));
    REQUIRE(nl.wall_pairs().size() > 0);
    for (std::size_t k = 0; k < nl.grain_pairs().size(); ++k) {
        CHECK(nl.grain_pairs().i[k] < nl.grain_pairs().j[k]);
        CHECK(nl.grain_pairs().j[k] < ng);
    }
    for (std::size_t k = 0; k < nl.wall_pairs().size(); ++k) {
        CHECK(nl.wall_pairs().i[k] < ng);
        CHECK(nl.wall_pairs().j[k] >= ng);
    }
    for (const auto& pr : brute_force_pairs(p, skin))
        CHECK(pr.first < ng); // the reference itself excludes wall-wall pairs
}

TEST_CASE("neighbor: needs_rebuild follows the skin/2 rule in the container frame", "[neighbor]") {
    const double skin = 0.5, x_box = 1.75;
    Particles p = random_particles(41, 60, 11, 0.0, 20.0, 0.0, 15.0, x_box);
    NeighborList nl = make_list(20.0, 17.0, skin);
    CHECK(nl.needs_rebuild(p, x_box)); // never built
    nl.build(p, x_box);
    CHECK_FALSE(nl.needs_rebuild(p, x_box));
    // Displacements of 0.4999 and 0.5001 skin: the margin (1e-4 skin = 5e-5 cm) is far above the
    // roundoff of x - x_box - x0 for |x| <~ 25 cm (~1e-14 cm).
    const std::size_t k = 17;
    const double x_saved = p.x[k], y_saved = p.y[k];
    SECTION("one grain moved by slightly less or more than skin/2") {
        p.x[k] = x_saved + 0.4999 * skin;
        CHECK_FALSE(nl.needs_rebuild(p, x_box));
        p.x[k] = x_saved - 0.5001 * skin;
        CHECK(nl.needs_rebuild(p, x_box));
        p.x[k] = x_saved;
        p.y[k] = y_saved + 0.5001 * skin;
        CHECK(nl.needs_rebuild(p, x_box));
        // Diagonal: each component 0.36 skin, length 0.509 skin.
        p.x[k] = x_saved + 0.36 * skin;
        p.y[k] = y_saved - 0.36 * skin;
        CHECK(nl.needs_rebuild(p, x_box));
    }
    SECTION("the box and all grains moved together by many skins") {
        const double shift = 7.3;
        for (Index i = 0; i < p.n; ++i)
            p.x[static_cast<std::size_t>(i)] += shift;
        CHECK_FALSE(nl.needs_rebuild(p, x_box + shift));
        CHECK(nl.needs_rebuild(p, x_box)); // the same state read in the old frame
    }
    SECTION("the box moved under grains at rest in the lab frame") {
        CHECK(nl.needs_rebuild(p, x_box + 0.5001 * skin));
        CHECK_FALSE(nl.needs_rebuild(p, x_box + 0.4999 * skin));
    }
    SECTION("a NaN coordinate") {
        p.x[k] = std::numeric_limits<double>::quiet_NaN();
        CHECK(nl.needs_rebuild(p, x_box));
        p.x[k] = x_saved;
        p.y[k] = std::numeric_limits<double>::quiet_NaN();
        CHECK(nl.needs_rebuild(p, x_box));
    }
    SECTION("a wall particle moving alone does not count (wall particles are kinematic)") {
        p.x[static_cast<std::size_t>(p.ng) + 3] += 5.0;
        CHECK_FALSE(nl.needs_rebuild(p, x_box));
    }
}

TEST_CASE("neighbor: the integrators' fused rebuild test (MoveCheck, rebuild_due) agrees with "
          "needs_rebuild",
          "[neighbor]") {
    const double skin = 0.5, x_box = 1.75;
    Particles p = random_particles(42, 60, 11, 0.0, 20.0, 0.0, 15.0, x_box);
    NeighborList nl = make_list(20.0, 17.0, skin);
    CHECK_FALSE(nl.move_check(x_box).valid); // never built: nothing to compare with
    CHECK(nl.rebuild_due(p, x_box));
    nl.build(p, x_box);
    Rng rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        Particles q = p;
        const auto k = static_cast<std::size_t>(trial % p.ng);
        const double xb = x_box + rng.uniform(-0.3, 0.3) * skin;
        q.x[k] += rng.uniform(-0.6, 0.6) * skin;
        q.y[k] += rng.uniform(-0.6, 0.6) * skin;
        const NeighborList::MoveCheck mc = nl.move_check(xb);
        REQUIRE(mc.valid);
        bool far = false;
        for (Index i = 0; i < q.ng; ++i) {
            const auto u = static_cast<std::size_t>(i);
            far |=
                NeighborList::MoveCheck::far(q.x[u], q.y[u], mc.x0[u], mc.y0[u], mc.x_box, mc.lim);
        }
        CHECK(far == nl.needs_rebuild(q, xb));
        nl.report_moved(far);
        CHECK(nl.rebuild_due(q, xb) == far);
    }
    // A reported verdict is used once; without one, rebuild_due computes needs_rebuild.
    Particles moved = p;
    moved.y[3] += 0.6 * skin;
    nl.report_moved(false);
    CHECK_FALSE(nl.rebuild_due(moved, x_box)); // the (wrong) verdict is taken as given
    CHECK(nl.rebuild_due(moved, x_box));       // then computed
    nl.report_moved(true);
    nl.build(p, x_box); // a build clears a pending verdict
    CHECK_FALSE(nl.rebuild_due(p, x_box));
}

TEST_CASE("neighbor: flat-wall distance and plane candidate lists", "[neighbor][walls]") {
    FlatWalls flat;
    flat.enabled = true;
    flat.x_left = 1.0;
    flat.x_right = 19.0;
    flat.y_start_left = 10.0;
    flat.y_start_right = 12.0;

    SECTION("distance to the half-lines and their end points") {
        CHECK(flat.distance(0, 3.5, 30.0) == 2.5);
        CHECK(flat.distance(0, -0.5, 10.0) == 1.5); // outside, at the end point height
        CHECK(flat.distance(0, 4.0, 6.0) == 5.0);   // 3-4-5 triangle to (1, 10)
        CHECK(flat.distance(1, 16.0, 12.5) == 3.0);
        CHECK(flat.distance(1, 22.0, 8.0) == 5.0); // 3-4-5 triangle to (19, 12)
    }

    SECTION("grains within R + skin are candidates, farther ones are not") {
        const double skin = 0.5, R = 1.0, x_box = -1.3;
        const double in = R + 0.9 * skin, out = R + 1.1 * skin;
        const double s2 = std::sqrt(0.5);
        Particles p;
        p.resize(9, 9);
        for (Index k = 0; k < 9; ++k)
            set_body(p, k, R);
        // Container-frame positions; left wall x = 1 from y = 10, right wall x = 19 from y = 12.
        const double pos[9][2] = {
            {1.0 + in, 30.0},                  // 0: left, along the half-line
            {1.0 + out, 30.0},                 // 1: too far
            {1.0 + in * s2, 10.0 - in * s2},   // 2: left end point, 45 degrees below
            {1.0 + out * s2, 10.0 - out * s2}, // 3: too far from the end point
            {1.0 + in, 10.0 - out},            // 4: close in x only, below the end point
            {19.0 - in, 40.0},                 // 5: right, along the half-line
            {19.0 - in * s2, 12.0 - in * s2},  // 6: right end point
            {19.0 - out, 12.0},                // 7: right, too far, at the end-point height
            {10.0, 20.0},                      // 8: middle of the box
        };
        for (Index k = 0; k < 9; ++k)
            place(p, k, pos[k][0] + x_box, pos[k][1]);
        NeighborList nl = make_list(20.0, 50.0, skin, flat);
        nl.build(p, x_box);
        CHECK(nl.left_plane().i == std::vector<Index>{0, 2});
        CHECK(nl.right_plane().i == std::vector<Index>{5, 6});
        // Plane coefficients: R_eff = R_i, m_eff = m_i (CoeffRecipe::plane).
        const CoeffRecipe r = test_recipe();
        REQUIRE(nl.left_plane().c.size() == 2);
        const contact::PairCoeffs& c = nl.left_plane().c[0];
        CHECK(c.k_r == Approx(r.k * std::sqrt(R)).epsilon(1e-15));
        CHECK(c.g_r == Approx(r.gamma_n * std::sqrt(R)).epsilon(1e-15));
        CHECK(c.gs_m == Approx(r.gamma_s * sphere_mass(R)).epsilon(1e-15));
    }

    SECTION("disabled flat walls give empty plane lists") {
        Particles p;
        p.resize(1, 1);
        set_body(p, 0, 1.0);
        place(p, 0, 1.2, 30.0);
        NeighborList nl = make_list(20.0, 50.0, 0.5);
        nl.build(p, 0.0);
        CHECK(nl.left_plane().i.empty());
        CHECK(nl.right_plane().i.empty());
    }
}
