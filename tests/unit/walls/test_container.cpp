// Wall-particle layout of the rough container (engine/walls/container.hpp, docs/model.md §1.1):
// radii in range, bottom row gaps bounded by the construction, touching side columns on the
// centre lines x = 0 and x = width, column tops, flat-wall positions, and seed determinism.
#include "engine/walls/container.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace gs::engine;

namespace {

struct Case {
    double width, wall_height, r_min, r_max;
};

// The scenes' boxes (small.yaml, paper.yaml), a monodisperse one and a narrow radius range.
constexpr Case cases[] = {
    {30, 40, 0.6, 1.4}, {100, 120, 0.6, 1.4}, {25, 30, 1.0, 1.0}, {50, 20, 0.9, 1.1}};

ContainerSpec spec(const Case& c) {
    ContainerSpec s;
    s.width = c.width;
    s.wall_height = c.wall_height;
    s.wall_radii.min = c.r_min;
    s.wall_radii.max = c.r_max;
    return s;
}

ContainerLayout layout(const Case& c, std::uint64_t seed) {
    Rng rng(seed);
    return build_container(spec(c), rng);
}

// Particles whose centres satisfy pred, sorted by `key`.
template <class Pred, class Key>
std::vector<WallParticle> select(const ContainerLayout& l, Pred pred, Key key) {
    std::vector<WallParticle> out;
    for (const WallParticle& w : l.particles)
        if (pred(w)) out.push_back(w);
    std::sort(out.begin(), out.end(),
              [&](const WallParticle& a, const WallParticle& b) { return key(a) < key(b); });
    return out;
}

// Positions are sums of at most ~100 terms of size <= 3 cm below 120 cm; each rounding is at
// most 120 * 2^-53 ~ 1.4e-14 cm, so accumulated errors stay below ~1.4e-12 cm. Lengths compared
// with this absolute tolerance.
constexpr double len_tol = 1e-11;

} // namespace

TEST_CASE("container: radii lie in the wall radius range", "[container][walls]") {
    for (const Case& c : cases) {
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
            const ContainerLayout l = layout(c, seed);
            REQUIRE(l.particles.size() > 10);
            for (const WallParticle& w : l.particles) {
                CHECK(w.r >= c.r_min);
                CHECK(w.r <= c.r_max);
            }
        }
    }
}

TEST_CASE("container: bottom row spans [0, width] with equal gaps below the construction bound",
          "[container][walls]") {
    // Construction: a chain of touching particles from (0, 0) stops when the next draw r would
    // overshoot, i.e. when the leftover length between the chain and the right corner particle is
    // < 2 r <= 2 r_max. The leftover is shared equally by the J joints of the row (J + 1
    // particles), so every gap is in [0, 2 r_max / J). Since each particle is at most 2 r_max wide,
    // J > (width - 2 r_max) / (2 r_max), hence also gap < 4 r_max^2 / (width - 2 r_max).
    for (const Case& c : cases) {
        for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
            const ContainerLayout l = layout(c, seed);
            const auto row = select(
                l, [](const WallParticle& w) { return w.y == 0.0; },
                [](const WallParticle& w) { return w.x; });
            INFO("width " << c.width << ", seed " << seed << ", " << row.size() << " in the row");
            REQUIRE(row.size() >= 3);
            CHECK(row.front().x == 0.0);
            CHECK(row.back().x == c.width);
            const double joints = static_cast<double>(row.size() - 1);
            const double bound = 2.0 * c.r_max / joints;
            const double loose = 4.0 * c.r_max * c.r_max / (c.width - 2.0 * c.r_max);
            std::vector<double> gaps;
            for (std::size_t k = 0; k + 1 < row.size(); ++k)
                gaps.push_back(row[k + 1].x - row[k].x - row[k].r - row[k + 1].r);
            const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
            CHECK(*lo >= -len_tol);          // touching or apart, never overlapping
            CHECK(*hi - *lo <= 2 * len_tol); // the leftover is spread evenly
            CHECK(*hi < bound + len_tol);
            CHECK(*hi < loose);
        }
    }
}

TEST_CASE("container: side columns touch exactly on x = 0 and x = width, tops near wall_height",
          "[container][walls]") {
    for (const Case& c : cases) {
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
            const ContainerLayout l = layout(c, seed);
            INFO("width " << c.width << ", seed " << seed);
            // Every particle is on the bottom row or on one of the two centre lines.
            for (const WallParticle& w : l.particles)
                CHECK((w.y == 0.0 || w.x == 0.0 || w.x == c.width));
            for (int side = 0; side < 2; ++side) {
                const double xw = side == 0 ? 0.0 : c.width;
                const auto col = select(
                    l, [&](const WallParticle& w) { return w.x == xw; },
                    [](const WallParticle& w) { return w.y; });
                // The corner particle of the bottom row is the column's foot.
                REQUIRE(col.size() >= 2);
                CHECK(col.front().y == 0.0);
                for (std::size_t k = 0; k + 1 < col.size(); ++k) {
                    // Each centre is the previous one plus r1 + r2: one rounding per step, so
                    // the relative error is <= a few 2^-53 ~ 1e-16 (1e-12 is generous).
                    const double d = col[k + 1].y - col[k].y, rs = col[k].r + col[k + 1].r;
                    CHECK(std::abs(d - rs) <= 1e-12 * rs);
                }
                const WallParticle& top = col.back();
                const double y_top = side == 0 ? l.y_top_left : l.y_top_right;
                CHECK(y_top == top.y + top.r);
                CHECK(top.y <= c.wall_height); // centres stop at wall_height
                CHECK(y_top <= c.wall_height + c.r_max);
                CHECK(y_top > c.wall_height - c.r_max); // the rejected next particle overshot
            }
            // Flat walls: the mean wall radius inside the centre lines.
            const double rmean = 0.5 * (c.r_min + c.r_max);
            CHECK(l.x_flat_left == rmean);
            CHECK(l.x_flat_right == c.width - rmean);
        }
    }
}

TEST_CASE("container: the layout is a function of the seed", "[container][walls]") {
    const Case c = cases[0];
    auto same = [](const ContainerLayout& a, const ContainerLayout& b) {
        if (a.particles.size() != b.particles.size()) return false;
        for (std::size_t k = 0; k < a.particles.size(); ++k) {
            const WallParticle &p = a.particles[k], &q = b.particles[k];
            if (p.x != q.x || p.y != q.y || p.r != q.r) return false;
        }
        return a.y_top_left == b.y_top_left && a.y_top_right == b.y_top_right;
    };
    CHECK(same(layout(c, 5), layout(c, 5)));
    CHECK_FALSE(same(layout(c, 5), layout(c, 6)));
    CHECK_FALSE(same(layout(c, 1), layout(c, 2)));
}

TEST_CASE("container: wall_gap sets the surface gap between neighbouring wall particles",
          "[container][walls]") {
    // Side columns: centre distance r1 + r2 + gap exactly (one rounding per step, as above).
    // Bottom row: the chain is built with the gap, and the leftover (< 2 r_max + gap) is spread
    // over the J joints as before, so every gap is in [gap, gap + (2 r_max + gap) / J).
    for (const double gap : {0.25, -0.2}) {
        for (const Case& c : cases) {
            for (const std::uint64_t seed : {1u, 2u, 3u}) {
                ContainerSpec s = spec(c);
                s.wall_gap = gap;
                Rng rng(seed);
                const ContainerLayout l = build_container(s, rng);
                INFO("gap " << gap << ", width " << c.width << ", seed " << seed);
                for (int side = 0; side < 2; ++side) {
                    const double xw = side == 0 ? 0.0 : c.width;
                    const auto col = select(
                        l, [&](const WallParticle& w) { return w.x == xw; },
                        [](const WallParticle& w) { return w.y; });
                    REQUIRE(col.size() >= 2);
                    for (std::size_t k = 0; k + 1 < col.size(); ++k) {
                        const double d = col[k + 1].y - col[k].y, rs = col[k].r + col[k + 1].r;
                        CHECK(std::abs(d - rs - gap) <= 1e-12 * rs);
                    }
                    CHECK(col.back().y <= c.wall_height);
                    const double y_top = side == 0 ? l.y_top_left : l.y_top_right;
                    CHECK(y_top > c.wall_height - c.r_max - gap);
                }
                const auto row = select(
                    l, [](const WallParticle& w) { return w.y == 0.0; },
                    [](const WallParticle& w) { return w.x; });
                REQUIRE(row.size() >= 3);
                CHECK(row.front().x == 0.0);
                CHECK(row.back().x == c.width);
                const double joints = static_cast<double>(row.size() - 1);
                for (std::size_t k = 0; k + 1 < row.size(); ++k) {
                    const double g = row[k + 1].x - row[k].x - row[k].r - row[k + 1].r;
                    CHECK(g >= gap - len_tol);
                    CHECK(g < gap + (2.0 * c.r_max + gap) / joints + len_tol);
                }
            }
        }
    }
}

TEST_CASE("container: the bottom row's own radii and gap, and a flat bottom",
          "[container][walls][bottom]") {
    // bottom_radii / bottom_gap change the particles between the corners only: the corners and
    // the side columns keep the side walls' distribution and gap. The bottom gaps follow the same
    // construction bound as above with the bottom's own r_max and gap.
    for (const Case& c : cases) {
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
            ContainerSpec s = spec(c);
            s.bottom_radii_min = 2.0;
            s.bottom_radii_max = 2.5;
            s.bottom_gap = 0.3;
            Rng rng(seed);
            const ContainerLayout l = build_container(s, rng);
            INFO("width " << c.width << ", seed " << seed);
            const auto row = select(
                l, [](const WallParticle& w) { return w.y == 0.0; },
                [](const WallParticle& w) { return w.x; });
            REQUIRE(row.size() >= 3);
            CHECK(row.front().x == 0.0);
            CHECK(row.back().x == c.width);
            for (const WallParticle* w : {&row.front(), &row.back()}) {
                CHECK(w->r >= c.r_min);
                CHECK(w->r <= c.r_max);
            }
            const double joints = static_cast<double>(row.size() - 1);
            for (std::size_t k = 0; k + 1 < row.size(); ++k) {
                if (k > 0) {
                    CHECK(row[k].r >= 2.0);
                    CHECK(row[k].r <= 2.5);
                }
                const double g = row[k + 1].x - row[k].x - row[k].r - row[k + 1].r;
                CHECK(g >= 0.3 - len_tol);
                CHECK(g < 0.3 + (2.0 * 2.5 + 0.3) / joints + len_tol);
            }
            CHECK_FALSE(l.floor);
            for (const WallParticle& w : l.particles) {
                if (w.y == 0.0) continue;
                CHECK(w.r >= c.r_min);
                CHECK(w.r <= c.r_max);
            }
        }
        // Flat: the two corner particles are the only ones at y = 0, the floor at the mean
        // wall radius; the side columns are drawn as with a particle bottom (same count of draws
        // before them: none from the bottom), so only they and the corners remain.
        ContainerSpec s = spec(c);
        s.bottom = BottomKind::flat;
        Rng rng(7);
        const ContainerLayout l = build_container(s, rng);
        const auto row = select(
            l, [](const WallParticle& w) { return w.y == 0.0; },
            [](const WallParticle& w) { return w.x; });
        REQUIRE(row.size() == 2);
        CHECK(row[0].x == 0.0);
        CHECK(row[1].x == c.width);
        CHECK(l.floor);
        CHECK(l.y_floor == 0.5 * (c.r_min + c.r_max));
        for (const WallParticle& w : l.particles)
            CHECK((w.x == 0.0 || w.x == c.width));
    }
    // The default (no bottom keys) is the side walls' row: the same layout, bit for bit, as a
    // bottom with the wall radii and gap given explicitly.
    auto same = [](const ContainerLayout& a, const ContainerLayout& b) {
        if (a.particles.size() != b.particles.size()) return false;
        for (std::size_t k = 0; k < a.particles.size(); ++k) {
            const WallParticle &p = a.particles[k], &q = b.particles[k];
            if (p.x != q.x || p.y != q.y || p.r != q.r) return false;
        }
        return a.y_top_left == b.y_top_left && a.y_top_right == b.y_top_right;
    };
    for (const Case& c : cases) {
        ContainerSpec a = spec(c), b = spec(c);
        b.bottom_radii_min = c.r_min;
        b.bottom_radii_max = c.r_max;
        b.bottom_gap = 0.0;
        Rng ra(11), rb(11);
        CHECK(same(build_container(a, ra), build_container(b, rb)));
    }
}
