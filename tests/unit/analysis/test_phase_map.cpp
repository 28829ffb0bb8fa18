// Phase maps (analysis/phase/phase_map.hpp): the t quantile against tabulated values, the class
// rule, and the boundary location on synthetic maps with a known crossing.
#include "analysis/phase/phase_map.hpp"
#include "analysis/plot/gnuplot.hpp"
#include "capture.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace gs::analysis;

TEST_CASE("phase map: Student t quantiles and the wall-flow class", "[phase][analysis]") {
    // Two-sided 95 % quantiles of Student's t (standard tables, 4 decimals).
    CHECK(t_quantile(0.95, 1) == Approx(12.7062).margin(1e-4));
    CHECK(t_quantile(0.95, 2) == Approx(4.3027).margin(1e-4));
    CHECK(t_quantile(0.95, 5) == Approx(2.5706).margin(1e-4));
    CHECK(t_quantile(0.99, 10) == Approx(3.1693).margin(1e-4));
    CHECK(wall_flow_class(-1.0, 0.2, 4.3) == "down");
    CHECK(wall_flow_class(-0.8, 0.2, 4.3) == "undetermined");
    CHECK(wall_flow_class(1.0, 0.2, 4.3) == "up");
    CHECK(wall_flow_class(1.0, NAN, 4.3) == "undetermined");
    CHECK(wall_flow_class(NAN, 0.2, 4.3) == "no data");
}

namespace {

/// A map over a = {1, 2, 4, 8, 16} (log axis) and b = {10, 20}, three seeds per point with
/// W = slope (ln a - ln a_star(b)) + offsets[seed].
PhaseMap synthetic(double slope, const double a_star[2], const double offsets[3]) {
    PhaseMap m;
    m.key_a = "material.gamma_n";
    m.key_b = "container.width";
    m.a_values = {1, 2, 4, 8, 16};
    m.b_values = {10, 20};
    for (std::size_t ib = 0; ib < 2; ++ib)
        for (const double a : m.a_values) {
            PhasePoint p;
            p.a = a;
            p.b = m.b_values[ib];
            double s = 0;
            for (int k = 0; k < 3; ++k) {
                PhaseRun r;
                r.a = a;
                r.b = p.b;
                r.W = slope * (std::log(a) - std::log(a_star[ib])) + offsets[k];
                s += r.W;
                m.run_values.push_back(r);
            }
            p.runs = 3;
            p.W = s / 3;
            p.wall_flow = p.W < 0 ? "down" : "up";
            m.points.push_back(p);
        }
    return m;
}

} // namespace

TEST_CASE("phase map: a boundary of a W linear in ln a is located exactly", "[phase][analysis]") {
    // W is linear in ln a, so the linear interpolation in ln a between the bracketing points
    // returns a_star to rounding; identical seeds make every bootstrap resample the same curve.
    const double a_star[2] = {3.0, 11.0}, zero[3] = {0, 0, 0};
    const PhaseMap m = synthetic(1.0, a_star, zero);
    const std::vector<PhaseBoundary> b = phase_boundaries(m, 200, 5);
    std::vector<PhaseBoundary> along_a;
    for (const PhaseBoundary& x : b)
        if (x.along == m.key_a) along_a.push_back(x);
    REQUIRE(along_a.size() == 2);
    CHECK(along_a[0].at == 10);
    CHECK(along_a[0].lo == 2);
    CHECK(along_a[0].hi == 4);
    CHECK(along_a[0].estimate == Approx(3.0).epsilon(1e-12));
    CHECK(along_a[0].q16 == Approx(3.0).epsilon(1e-12));
    CHECK(along_a[0].q84 == Approx(3.0).epsilon(1e-12));
    CHECK(along_a[0].located_fraction == 1.0);
    CHECK(along_a[0].from == "down");
    CHECK(along_a[0].to == "up");
    CHECK(along_a[1].at == 20);
    CHECK(along_a[1].lo == 8);
    CHECK(along_a[1].hi == 16);
    CHECK(along_a[1].estimate == Approx(11.0).epsilon(1e-12));
    // Along b (two values, 10 and 20: a linear axis), W changes sign at a = 4 and 8 only.
    int along_b = 0;
    for (const PhaseBoundary& x : b)
        if (x.along == m.key_b) {
            ++along_b;
            CHECK((x.at == 4 || x.at == 8));
            // At fixed a, W = ln a - ln a_star(b) is linear in b between the two points.
            const double w0 = std::log(x.at / 3.0), w1 = std::log(x.at / 11.0);
            CHECK(x.estimate == Approx(10 + 10 * w0 / (w0 - w1)).epsilon(1e-12));
        }
    CHECK(along_b == 2);
}

TEST_CASE("phase map: seed scatter widens the boundary's bootstrap interval", "[phase][analysis]") {
    // Offsets -d, 0, +d: each resample's means move by at most d at both points, so its zero
    // moves by at most d / slope in ln a; the interval must contain the seed-mean zero and lie
    // within that bound, and be wider than without scatter.
    const double a_star[2] = {3.0, 11.0}, offs[3] = {-0.2, 0.0, 0.2};
    const PhaseMap m = synthetic(1.0, a_star, offs);
    const std::vector<PhaseBoundary> b = phase_boundaries(m, 2000, 9);
    const PhaseBoundary& x = b.front();
    REQUIRE(x.along == m.key_a);
    CHECK(x.estimate == Approx(3.0).epsilon(1e-12));
    CHECK(x.q16 < 3.0);
    CHECK(x.q84 > 3.0);
    CHECK(x.q16 >= 3.0 * std::exp(-0.2) * (1 - 1e-12));
    CHECK(x.q84 <= 3.0 * std::exp(0.2) * (1 + 1e-12));
    CHECK(x.located_fraction == 1.0); // |offset| 0.2 < |W| at a = 2 and 4 (0.41, 0.29)
}

TEST_CASE("phase map: a log axis spanning less than a decade is labelled at its grid values",
          "[phase][analysis]") {
    // gamma_n over 50 ... 1e4 (a log axis over two decades: gnuplot's own labels) and the drive
    // frequency over 5 ... 20 Hz (a log axis inside one decade, where gnuplot labels only 10).
    const double a_star[2] = {3.0, 11.0}, zero[3] = {0, 0, 0};
    PhaseMap m = synthetic(1.0, a_star, zero);
    m.a_values = {50, 200, 1000, 1e4, 5e4};
    m.key_b = "drive.frequency";
    m.b_values = {5, 20};
    for (PhasePoint& p : m.points) {
        p.a *= 50;
        p.b = p.b == 10 ? 5 : 20;
    }
    test::ScratchDir dir("gs_phase_fig");
    m.out_dir = dir.str();
    if (!gnuplot_check().ok) {
        WARN("gnuplot not available: the figure script is not written");
        return;
    }
    write_phase_map(m, true, nullptr);
    const std::string gp = test::read_file(dir.path() / "phase_map.gp");
    CHECK_THAT(gp, Catch::Contains("set logscale x\nset logscale y\n"));
    CHECK_THAT(gp, Catch::Contains("set ytics ('5' 5, '20' 20)\n"));
    CHECK_THAT(gp, !Catch::Contains("set xtics"));
}
