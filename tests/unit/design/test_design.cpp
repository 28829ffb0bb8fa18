// Sampled designs against their definitions: GSL's sequences, Latin hypercube strata, star
// discrepancy of quasi-random against random points, distribution moments and frequencies,
// Morris trajectories on the grid, Saltelli blocks, and stability of points as a design grows.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include "study/design/design.hpp"

using namespace gs::study::design;

namespace {

Design unit_design(Method m, int count, int k) {
    Design d;
    d.method = m;
    d.count = count;
    for (int j = 0; j < k; ++j)
        d.factors.push_back({std::string("f").append(std::to_string(j)), Uniform{0.0, 1.0}});
    return d;
}

std::vector<std::vector<double>> unit_points(const std::vector<Point>& p) {
    std::vector<std::vector<double>> out;
    for (const Point& q : p)
        out.push_back(q.u);
    return out;
}

} // namespace

TEST_CASE("design: sobol points are GSL's Sobol sequence, from its first point", "[design]") {
    // The 2-D Sobol sequence (direction numbers of Bratley & Fox): 1/2; 3/4, 1/4; 1/4, 3/4;
    // 3/8, 3/8; 7/8, 7/8 (dyadic fractions, exact in binary).
    const auto p = generate(unit_design(Method::sobol, 5, 2), 7);
    const double want[5][2] = {
        {0.5, 0.5}, {0.75, 0.25}, {0.25, 0.75}, {0.375, 0.375}, {0.875, 0.875}};
    REQUIRE(p.size() == 5);
    for (int k = 0; k < 5; ++k) {
        CHECK(p[k].u[0] == want[k][0]);
        CHECK(p[k].u[1] == want[k][1]);
        CHECK(p[k].block.empty());
        CHECK(p[k].group == k);
    }
    // Halton: radical inverses in bases 2 and 3.
    const auto h = generate(unit_design(Method::halton, 3, 2), 7);
    CHECK(h[0].u[0] == 0.5);
    CHECK(h[0].u[1] == Approx(1.0 / 3).epsilon(1e-15));
    CHECK(h[2].u[0] == 0.75);
    CHECK(h[2].u[1] == Approx(1.0 / 9).epsilon(1e-15));
}

TEST_CASE("design: a Latin hypercube hits every stratum of every column exactly once", "[design]") {
    for (const int n : {1, 7, 64, 101}) {
        const auto p = generate(unit_design(Method::lhs, n, 5), 3);
        REQUIRE(p.size() == static_cast<std::size_t>(n));
        for (int j = 0; j < 5; ++j) {
            std::set<long> strata;
            for (const Point& q : p) {
                REQUIRE(q.u[j] >= 0.0);
                REQUIRE(q.u[j] < 1.0);
                strata.insert(static_cast<long>(std::floor(q.u[j] * n)));
            }
            CHECK(strata.size() == static_cast<std::size_t>(n));
        }
    }
}

TEST_CASE("design: sobol and halton points have a lower star discrepancy than random ones",
          "[design]") {
    // At N = 256 the star discrepancy of i.i.d. points is of order sqrt(1/N) ~ 0.06 (its
    // expectation lies between 0.6 and 1.4 times that for d = 2); a (0, m, 2)-net in base 2 such
    // as the first 2^m Sobol points has D* <= (m/2 + 1)/N roughly: ~0.02.
    const int n = 256;
    const double d_random =
        star_discrepancy_2d(unit_points(generate(unit_design(Method::random, n, 2), 1)));
    const double d_sobol =
        star_discrepancy_2d(unit_points(generate(unit_design(Method::sobol, n, 2), 1)));
    const double d_halton =
        star_discrepancy_2d(unit_points(generate(unit_design(Method::halton, n, 2), 1)));
    INFO("D*: random " << d_random << ", sobol " << d_sobol << ", halton " << d_halton);
    CHECK(d_sobol < d_random);
    CHECK(d_halton < d_random);
    CHECK(d_sobol < 5.0 / n);
    CHECK(d_random > 0.3 / std::sqrt(n));
    // The discrepancy routine itself: one point at (0.5, 0.5) has D* = 3/4 (the box [0, 1)^2
    // minus the point... the closed box [0, .5]^2 holds 1 point, volume 1/4).
    CHECK(star_discrepancy_2d({{0.5, 0.5}}) == Approx(0.75));
}

TEST_CASE("design: distributions have their moments and bounds", "[design]") {
    // Means and variances of 4096 Latin-hypercube points against the closed forms: LHS errors
    // of the mean are below the i.i.d. standard error sd/sqrt(n), so 4 of those is a safe bound.
    const int n = 4096;
    const std::vector<Distribution> dists = {
        Uniform{-2.0, 5.0},
        LogUniform{100.0, 10000.0},
        Normal{3.0, 2.0, std::nullopt, std::nullopt},
        Normal{3.0, 2.0, 2.0, 9.0},
        Normal{0.0, 1.0, std::nullopt, 0.5},
        Integer{800, 1600},
        Choice{{"a", "b", "c"}},
    };
    Design d;
    d.method = Method::lhs;
    d.count = n;
    for (std::size_t j = 0; j < dists.size(); ++j)
        d.factors.push_back({std::string("k").append(std::to_string(j)), dists[j]});
    const auto p = generate(d, 11);
    for (std::size_t j = 0; j < dists.size(); ++j) {
        INFO(describe(dists[j]));
        double s = 0, s2 = 0;
        for (const Point& q : p) {
            const double v = map_unit(dists[j], q.u[j]).number;
            s += v;
            s2 += v * v;
        }
        const double m = s / n, var = s2 / n - m * m;
        const double sd = std::sqrt(variance(dists[j]));
        CHECK(std::abs(m - mean(dists[j])) < 4 * sd / std::sqrt(n));
        // Relative error of a variance estimate ~ sqrt(2/n) for light tails (kurtosis <= 3 here
        // up to the log-uniform's ~2.3): 5 of them.
        CHECK(var == Approx(variance(dists[j])).epsilon(5 * std::sqrt(2.0 / n)));
    }
    // Bounds: u = 0 and 1 map to the bounds; the truncated normal stays inside.
    CHECK(map_unit(Uniform{-2, 5}, 0.0).number == -2);
    CHECK(map_unit(Uniform{-2, 5}, 1.0).number == 5);
    CHECK(map_unit(LogUniform{100, 1e4}, 1.0).number == 1e4);
    CHECK(map_unit(LogUniform{100, 1e4}, 0.5).number == Approx(1000).epsilon(1e-14));
    CHECK(map_unit(Normal{3, 2, 2.0, 9.0}, 0.0).number == 2.0);
    CHECK(map_unit(Normal{3, 2, 2.0, 9.0}, 1.0).number == 9.0);
    CHECK(map_unit(Normal{0, 1, std::nullopt, std::nullopt}, 0.5).number ==
          Approx(0).margin(1e-14));
    CHECK(std::isfinite(map_unit(Normal{0, 1, std::nullopt, std::nullopt}, 0.0).number));
    CHECK(map_unit(Integer{800, 1600}, 1.0).text == "1600");
    CHECK(map_unit(Integer{800, 1600}, 0.0).text == "800");
    CHECK(map_unit(Choice{{"haff_werner", "cundall_strack"}}, 0.99).text == "cundall_strack");
    CHECK(map_unit(Uniform{0, 1}, 0.1).text == "0.1"); // shortest round-trip text
}

TEST_CASE("design: categorical and integer frequencies", "[design]") {
    // Random points: each of 3 choices has frequency 1/3 with binomial sd sqrt(p(1-p)/n).
    const int n = 6000;
    Design d;
    d.method = Method::random;
    d.count = n;
    d.factors = {{"c", Choice{{"x", "y", "z"}}}, {"i", Integer{1, 4}}};
    std::map<std::string, int> cc, ci;
    for (const Point& q : generate(d, 5)) {
        ++cc[map_unit(d.factors[0].dist, q.u[0]).text];
        ++ci[map_unit(d.factors[1].dist, q.u[1]).text];
    }
    REQUIRE(cc.size() == 3);
    REQUIRE(ci.size() == 4);
    for (const auto& [v, c] : cc)
        CHECK(std::abs(c / double(n) - 1.0 / 3) < 4 * std::sqrt(2.0 / 9 / n));
    for (const auto& [v, c] : ci)
        CHECK(std::abs(c / double(n) - 0.25) < 4 * std::sqrt(0.1875 / n));
    // A Latin hypercube with n a multiple of the number of values: exactly equal frequencies.
    d.method = Method::lhs;
    d.count = 300;
    std::map<std::string, int> lc;
    for (const Point& q : generate(d, 5))
        ++lc[map_unit(d.factors[0].dist, q.u[0]).text];
    for (const auto& [v, c] : lc)
        CHECK(c == 100);
}

TEST_CASE("design: Morris trajectories move one factor by Delta per step on the grid", "[design]") {
    Design d = unit_design(Method::morris, 20, 5);
    d.levels = 4;
    const double delta = morris_delta(4);
    CHECK(delta == Approx(2.0 / 3));
    const auto p = generate(d, 9);
    REQUIRE(p.size() == 20u * 6u);
    CHECK(group_size(d) == 6);
    for (int t = 0; t < 20; ++t) {
        std::set<int> moved;
        for (int s = 0; s <= 5; ++s) {
            const Point& q = p[static_cast<std::size_t>(t * 6 + s)];
            CHECK(q.group == t);
            CHECK(q.step == s);
            CHECK(q.block == std::string("T").append(std::to_string(t)) +
                                 std::string("S").append(std::to_string(s)));
            for (const double u : q.u) {
                CHECK(u >= 0.0);
                CHECK(u <= 1.0);
                const double level = u * 3;
                CHECK(level == std::round(level)); // on the grid {0, 1/3, 2/3, 1}
            }
            if (s == 0) continue;
            const Point& prev = p[static_cast<std::size_t>(t * 6 + s - 1)];
            int changed = 0;
            for (int j = 0; j < 5; ++j)
                if (q.u[j] != prev.u[j]) {
                    ++changed;
                    moved.insert(j);
                    CHECK(std::abs(q.u[j] - prev.u[j]) == Approx(delta));
                }
            CHECK(changed == 1);
        }
        CHECK(moved.size() == 5u); // every factor moved once
    }
    d.levels = 3;
    CHECK(check(d).has_value());
    CHECK(check(d)->key == "levels");
}

TEST_CASE("design: Saltelli blocks are A, B and A with one column of B", "[design]") {
    Design d = unit_design(Method::saltelli, 8, 3);
    d.second_order = true;
    const auto p = generate(d, 1);
    REQUIRE(group_size(d) == 8);
    REQUIRE(p.size() == 8u * 8u);
    for (int r = 0; r < 8; ++r) {
        const Point* g = &p[static_cast<std::size_t>(r * 8)];
        CHECK(g[0].block == "A");
        CHECK(g[1].block == "B");
        for (int i = 0; i < 3; ++i) {
            CHECK(g[2 + i].block == std::string("AB").append(std::to_string(i + 1)));
            CHECK(g[5 + i].block == std::string("BA").append(std::to_string(i + 1)));
            for (int j = 0; j < 3; ++j) {
                CHECK(g[2 + i].u[j] == (i == j ? g[1].u[j] : g[0].u[j]));
                CHECK(g[5 + i].u[j] == (i == j ? g[0].u[j] : g[1].u[j]));
            }
        }
        CHECK(g[0].u != g[1].u); // the all-0.5 first Sobol point is skipped
    }
}

TEST_CASE("design: a larger count keeps the earlier points except for lhs", "[design]") {
    for (const Method m : {Method::random, Method::sobol, Method::halton, Method::niederreiter,
                           Method::morris, Method::saltelli, Method::lhs}) {
        INFO(method_name(m));
        Design small = unit_design(m, 4, 3), big = unit_design(m, 9, 3);
        if (m != Method::random && m != Method::lhs && m != Method::morris) {
            small.shift_seed = 5;
            big.shift_seed = 5;
        }
        const auto a = generate(small, 42), b = generate(big, 42);
        REQUIRE(b.size() > a.size());
        bool same = true;
        for (std::size_t k = 0; k < a.size(); ++k)
            same = same && a[k].u == b[k].u && a[k].block == b[k].block;
        CHECK(same == (m != Method::lhs));
        // Another master seed moves the random points (quasi-random ones only with a shift).
        const auto c = generate(small, 43);
        if (m == Method::random || m == Method::lhs || m == Method::morris) CHECK(c[0].u != a[0].u);
    }
}

TEST_CASE("design: check() refuses what a method cannot use", "[design]") {
    Design d = unit_design(Method::sobol, 0, 2);
    REQUIRE(check(d).has_value());
    CHECK(check(d)->key == "count");
    d = unit_design(Method::sobol, 4, 41);
    REQUIRE(check(d).has_value());
    CHECK(check(d)->message.find("at most 40") != std::string::npos);
    d = unit_design(Method::saltelli, 4, 21);
    REQUIRE(check(d).has_value());
    CHECK(check(d)->message.find("at most 20") != std::string::npos);
    d = unit_design(Method::random, 4, 1);
    d.shift_seed = 3;
    REQUIRE(check(d).has_value());
    CHECK(check(d)->key == "shift_seed");
    d = unit_design(Method::morris, 4, 1);
    d.factors[0].dist = Normal{0, 1, 0.0, std::nullopt};
    REQUIRE(check(d).has_value());
    CHECK(check(d)->key == "factors.f0");
    d = unit_design(Method::random, 4, 1);
    d.factors[0].dist = LogUniform{0.0, 5.0};
    CHECK(check(d).has_value());
    d.factors[0].dist = Uniform{3.0, 3.0};
    CHECK(check(d).has_value());
    d.factors[0].dist = Choice{{"only"}};
    CHECK(check(d).has_value());
    d.factors[0].dist = Integer{2, 1};
    CHECK(check(d).has_value());
    d = unit_design(Method::random, 4, 2);
    d.factors[1].key = d.factors[0].key;
    CHECK(check(d).has_value());
    CHECK_THROWS_AS(generate(d, 1), std::invalid_argument);
}
