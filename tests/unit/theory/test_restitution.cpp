// Restitution theory against docs/model.md: elastic Hertz closed forms and the §3 table, the exact
// clamped/unclamped collision vs the [MP11] Pade (§2.2) and the series, the §2.4 worked table, the
// paper's eta formula (§2.3). Reference tolerances follow the precision each value is printed to.
#include "theory/restitution.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace gs::theory;

constexpr double y_eff = 1e8;   // dyn/cm^2 [P]
constexpr double density = 2.0; // g/cm^3 [P]
constexpr double v_drive =
    2.0 * std::numbers::pi * 10.0 * 4.0; // 251.33 cm/s, peak box velocity (§1.1)
constexpr double quiet_nan = std::numeric_limits<double>::quiet_NaN();

// A value printed in docs/model.md with its tolerance: half a unit in the last printed digit. A
// trailing '~' marks an entry that disagrees with the exact value beyond that (reported to the
// lead); it is checked to one full unit in the last digit instead.
struct Printed {
    double value;
    double tol;
};

Printed printed(const std::string& text) {
    const bool flagged = !text.empty() && text.back() == '~';
    const std::string digits = flagged ? text.substr(0, text.size() - 1) : text;
    const auto dot = digits.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(digits.size() - dot - 1);
    const double unit = std::pow(10.0, -decimals);
    return {std::stod(digits), flagged ? unit : 0.5 * unit};
}

void check_printed(double actual, const std::string& text) {
    const Printed p = printed(text);
    INFO("docs/model.md value " << text << ", computed " << actual);
    CHECK(std::abs(actual - p.value) <= p.tol);
}

double rel_diff(double a, double b) {
    return std::abs(a - b) / std::abs(b);
}

// The contact c with gamma_n rescaled so that vstar(c, v0) == vs (v*^2 is linear in gamma_n).
Contact at_vstar(Contact c, double v0, double vs) {
    const double ratio = vs / vstar(c, v0);
    c.gamma_n *= ratio * ratio;
    return c;
}

Contact unclamped(Contact c) {
    c.clamp = false;
    return c;
}

} // namespace

TEST_CASE("theory: sphere_pair builds pair and wall contacts from sphere masses") {
    // §1.2 masses m = rho (4/3) pi R^3: 1.810, 8.378, 22.99 g.
    const std::vector<std::pair<double, std::string>> masses = {
        {0.6, "1.810"}, {1.0, "8.378"}, {1.4, "22.99"}};
    for (const auto& [r, m] : masses) {
        const Contact wall = sphere_pair(y_eff, 1e3, density, r, r, true);
        const Contact pair = sphere_pair(y_eff, 1e3, density, r, r, false, false);
        check_printed(wall.meff, m);
        CHECK(pair.meff == Approx(0.5 * wall.meff).epsilon(1e-15));
        CHECK(wall.reff == Approx(0.5 * r).epsilon(1e-15));
        CHECK(pair.reff == Approx(0.5 * r).epsilon(1e-15));
        CHECK(wall.y_eff == y_eff);
        CHECK(wall.gamma_n == 1e3);
        CHECK(wall.clamp);
        CHECK_FALSE(pair.clamp);
    }
    const Contact mixed = sphere_pair(y_eff, 0.0, density, 0.6, 1.4, false);
    const double m1 = density * 4.0 / 3.0 * std::numbers::pi * 0.216;
    const double m2 = density * 4.0 / 3.0 * std::numbers::pi * 2.744;
    CHECK(mixed.meff == Approx(m1 * m2 / (m1 + m2)).epsilon(1e-14));
    CHECK(mixed.reff == Approx(0.6 * 1.4 / 2.0).epsilon(1e-14));
}

TEST_CASE("theory: elastic collision (gamma_n = 0) matches the Hertz closed forms") {
    for (const bool clamp : {true, false}) {
        for (const bool wall : {false, true}) {
            for (const double r : {0.6, 1.0, 1.4}) {
                for (const double v : {v_drive, 2.0 * v_drive, 10.0}) {
                    const Contact c = sphere_pair(y_eff, 0.0, density, r, r, wall, clamp);
                    const CollisionResult res = exact_collision(c, v);
                    INFO("clamp " << clamp << " wall " << wall << " R " << r << " v " << v);
                    CHECK(std::abs(res.eps - 1.0) <= 1e-9);
                    CHECK(rel_diff(res.contact_time,
                                   hertz_contact_time(c.y_eff, c.reff, c.meff, v)) <= 1e-7);
                    CHECK(rel_diff(res.xi_max, hertz_max_overlap(c.y_eff, c.reff, c.meff, v)) <=
                          1e-7);
                }
            }
        }
    }
}

TEST_CASE("theory: elastic Hertz constants 2.9432 and 3.2181 (docs/model.md §3)") {
    const Contact c = sphere_pair(y_eff, 0.0, density, 1.0, 1.0, false);
    const double rho_h = 2.0 / 3.0 * c.y_eff * std::sqrt(c.reff);
    const double tc = hertz_contact_time(c.y_eff, c.reff, c.meff, v_drive);
    const double xi_max = hertz_max_overlap(c.y_eff, c.reff, c.meff, v_drive);
    // (4/5) B(2/5,1/2) = 2.943275: docs/model.md's 2.9432 is truncated, not rounded (reported), so
    // it is checked to one unit in the last digit ('~').
    check_printed(tc * v_drive / xi_max, "2.9432~");
    check_printed(tc / (std::pow(c.meff / rho_h, 0.4) * std::pow(v_drive, -0.2)), "3.2181");
    // xi_max solves the energy balance m_eff v^2/2 = (2/5) rho_H xi_max^{5/2}.
    CHECK(0.4 * rho_h * std::pow(xi_max, 2.5) ==
          Approx(0.5 * c.meff * v_drive * v_drive).epsilon(1e-13));
}

TEST_CASE("theory: elastic contact times and overlaps match the docs/model.md §3 table") {
    struct Row {
        bool wall;
        double r;
        const char* tc_v0;  // ms
        const char* tc_2v0; // ms
        const char* tc_10;  // ms, v = 10 cm/s
        const char* xi_max; // cm at v0
    };
    const std::vector<Row> rows = {
        {false, 0.6, "0.966", "0.841", "1.84", "0.083"},
        {false, 1.0, "1.611", "1.402", "3.07", "0.138"},
        {false, 1.4, "2.255", "1.963", "4.30", "0.193"},
        {true, 0.6, "1.275", "1.110", "2.43", "0.109"},
        {true, 1.0, "2.125", "1.850", "4.05", "0.181"},
        {true, 1.4, "2.976", "2.590", "5.67", "0.254"},
    };
    for (const Row& row : rows) {
        INFO((row.wall ? "wall" : "pair") << " R " << row.r);
        const Contact c = sphere_pair(y_eff, 0.0, density, row.r, row.r, row.wall);
        const auto t_ms = [&](double v) { return 1e3 * exact_collision(c, v).contact_time; };
        const auto closed_ms = [&](double v) {
            return 1e3 * hertz_contact_time(c.y_eff, c.reff, c.meff, v);
        };
        check_printed(t_ms(v_drive), row.tc_v0);
        check_printed(t_ms(2.0 * v_drive), row.tc_2v0);
        check_printed(t_ms(10.0), row.tc_10);
        check_printed(closed_ms(v_drive), row.tc_v0);
        check_printed(closed_ms(2.0 * v_drive), row.tc_2v0);
        check_printed(closed_ms(10.0), row.tc_10);
        check_printed(exact_collision(c, v_drive).xi_max, row.xi_max);
        check_printed(hertz_max_overlap(c.y_eff, c.reff, c.meff, v_drive), row.xi_max);
    }
    // With damping and clamping the contact ends earlier: gamma_n = 1e4, R = 0.6 pair: 0.886 ms.
    const Contact damped = sphere_pair(y_eff, 1e4, density, 0.6, 0.6, false);
    check_printed(1e3 * exact_collision(damped, v_drive).contact_time, "0.886");
}

TEST_CASE("theory: clamped exact restitution matches the MP11 Pade") {
    const Contact base = sphere_pair(y_eff, 1e3, density, 1.0, 1.0, false);
    // docs/model.md §2.2 states agreement to 1e-6 for v* <= 0.7; it holds (2e-6) only up to
    // v* ~ 0.54: the exact values (confirmed by an independent fixed-step RK4) lie below the
    // Pade by 1.9e-6 at 0.54, 5.5e-6 at 0.615 and 1.4e-5 at 0.7 (reported to the lead). Beyond
    // 0.5 the grid is checked against the v* = 1 statement (1e-4, tested at 2e-4) instead.
    for (int i = 1; i <= 35; ++i) {
        const double vs = 0.02 * i;
        const Contact c = at_vstar(base, v_drive, vs);
        const double eps = exact_collision(c, v_drive).eps;
        INFO("v* " << vs << " exact " << eps << " pade " << pade_restitution(vs));
        CHECK(std::abs(eps - pade_restitution(vs)) <= (vs <= 0.5 + 1e-12 ? 2e-6 : 2e-4));
    }
    const double eps1 = exact_collision(at_vstar(base, v_drive, 1.0), v_drive).eps;
    CHECK(std::abs(eps1 - pade_restitution(1.0)) <= 2e-4);
    // §2.2: v* = 0.7, exact 0.601 while the series through h_9 gives 0.610.
    check_printed(exact_collision(at_vstar(base, v_drive, 0.7), v_drive).eps, "0.601");
    check_printed(series_restitution(0.7), "0.610");
}

TEST_CASE("theory: clamped exact restitution matches the series through h_4 at small v*") {
    const Contact base = sphere_pair(y_eff, 1e3, density, 1.4, 1.4, true);
    const double h5 = 0.2667;
    for (const double vs : {0.02, 0.03, 0.04, 0.05}) {
        const double eps = exact_collision(at_vstar(base, v_drive, vs), v_drive).eps;
        const double diff = eps - series_restitution(vs, 4);
        INFO("v* " << vs << " exact - series_4 " << diff);
        CHECK(std::abs(diff) <= 1.5 * std::abs(h5) * std::pow(vs, 5));
    }
}

TEST_CASE("theory: series coefficients are the Taylor expansion of the Pade") {
    // h_k recovered from series_restitution at v* = 1, against the Taylor coefficients of the
    // §2.2 Pade (long division); docs/model.md prints them to 4 decimals.
    const std::vector<double> num = {1.0, 1.07232, 0.574198, 0.141552};
    const std::vector<double> den = {1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.467273, 0.235585};
    std::vector<double> taylor;
    for (std::size_t k = 0; k <= 9; ++k) {
        double hk = k < num.size() ? num[k] : 0.0;
        for (std::size_t j = 1; j <= k && j < den.size(); ++j)
            hk -= den[j] * taylor[k - j];
        taylor.push_back(hk);
    }
    for (int k = 3; k <= 9; ++k) {
        const double hk = series_restitution(1.0, k) - series_restitution(1.0, k - 1);
        INFO("h_" << k << " series " << hk << " pade taylor " << taylor[k]);
        CHECK(std::abs(hk - taylor[k]) <= 5e-5);
    }
    // h_2 = -C1 [R99] (printed -1.1534; the Pade's own h_2 is -1.153452), h_4 = (3/5) C1^2.
    // The Pade's coefficients are printed to 6 digits: its h_2 = a_2 - b_2 is known to 5.5e-6.
    const double h2 = series_restitution(1.0, 2) - 1.0;
    check_printed(h2, "-1.1534");
    CHECK(std::abs(h2 - taylor[2]) <= 5.5e-6);
    CHECK(series_restitution(1.0, 4) - series_restitution(1.0, 3) ==
          Approx(0.6 * h2 * h2).epsilon(1e-14));
    CHECK(series_restitution(0.3, 0) == 1.0);
}

TEST_CASE("theory: docs/model.md §2.4 worked table") {
    struct Row {
        double gamma_n;
        double r;
        bool wall;
        const char* vs;
        const char* eps_c;
        const char* eps_u; // "" where the table has none
        const char* eta_c;
        const char* eta_p; // "" where the table has none
    };
    // '~': the table prints 0.224 and 0.945 for gamma_n = 1e3, R = 0.6 pair; the exact values
    // are v* = 0.22349 and eps_c = 0.94445 (eta_c = 0.108 of the same row gives eps 0.94446), so
    // both look double-rounded. Reported; checked to one unit in the last digit.
    const std::vector<Row> rows = {
        {1e4, 0.6, false, "0.707", "0.596", "0.574", "0.645", "1.17"},
        {1e4, 1.0, false, "0.547", "0.722", "0.714", "0.478", "0.704"},
        {1e4, 1.4, false, "0.463", "0.789", "0.785", "0.377", "0.503"},
        {1e4, 0.6, true, "0.615", "0.668", "0.655", "0.554", "0.889"},
        {1e4, 1.0, true, "0.477", "0.778", "0.774", "0.394", "0.533"},
        {1e4, 1.4, true, "0.403", "0.834", "0.832", "0.304", "0.381"},
        {2e3, 1.0, false, "0.245", "0.934", "", "0.128", "0.141"},
        {2e3, 1.0, true, "0.213", "0.949", "", "0.099", "0.107"},
        {1e3, 0.6, false, "0.224~", "0.945~", "", "0.108", "0.117"},
        {1e3, 0.6, true, "0.195", "0.958", "", "0.083", "0.089"},
        {1e3, 1.0, false, "0.173", "0.966", "", "0.067", "0.070"},
        {1e3, 1.0, true, "0.151", "0.974", "", "0.051", "0.053"},
        {1e3, 1.4, false, "0.146", "0.976", "", "0.048", "0.050"},
        {1e3, 1.4, true, "0.127", "0.982", "", "0.037", "0.038"},
        {2e2, 1.0, false, "0.077", "0.993", "", "0.014", "0.014"},
        {2e2, 1.0, true, "0.067", "0.995", "", "0.010", "0.011"},
        {5e1, 1.0, false, "0.039", "0.998", "", "0.0035", ""},
        {5e1, 1.0, true, "0.034", "0.999", "", "0.0026", ""},
    };
    for (const Row& row : rows) {
        INFO("gamma_n " << row.gamma_n << " R " << row.r << (row.wall ? " wall" : " pair"));
        const Contact c = sphere_pair(y_eff, row.gamma_n, density, row.r, row.r, row.wall);
        const double eps_c = exact_collision(c, v_drive).eps;
        check_printed(vstar(c, v_drive), row.vs);
        check_printed(eps_c, row.eps_c);
        check_printed(1.0 - eps_c * eps_c, row.eta_c);
        if (*row.eps_u) check_printed(exact_collision(unclamped(c), v_drive).eps, row.eps_u);
        if (*row.eta_p) check_printed(paper_eta(c, v_drive), row.eta_p);
    }
}

TEST_CASE("theory: clamped and unclamped restitution at v* = 0.3") {
    // §2.2: 0.90285 clamped vs 0.90230 unclamped.
    const Contact c = at_vstar(sphere_pair(y_eff, 1e3, density, 1.0, 1.0, false), v_drive, 0.3);
    CHECK(std::abs(exact_collision(c, v_drive).eps - 0.90285) <= 5e-6);
    CHECK(std::abs(exact_collision(unclamped(c), v_drive).eps - 0.90230) <= 5e-6);
}

TEST_CASE("theory: paper eta equals 2.349 v*^2") {
    const double prefactor = 1.78 * std::pow(4.0, 0.2);
    check_printed(prefactor, "2.349");
    for (const double gamma_n : {50.0, 1e3, 1e4, 1e6}) {
        for (const double r : {0.6, 1.4}) {
            for (const bool wall : {false, true}) {
                const Contact c = sphere_pair(y_eff, gamma_n, density, r, r, wall);
                for (const double v : {10.0, v_drive}) {
                    const double vs = vstar(c, v);
                    CHECK(rel_diff(paper_eta(c, v), prefactor * vs * vs) <= 1e-12);
                }
            }
        }
    }
    CHECK(paper_eta(sphere_pair(y_eff, 0.0, density, 1.0, 1.0, true), v_drive) == 0.0);
}

TEST_CASE("theory: restitution depends on v* alone") {
    // Scale y_eff (and reff, meff, v0) with gamma_n set to keep v* fixed: eps and t_c in units of
    // the elastic contact time must not change.
    const Contact base = sphere_pair(y_eff, 1e3, density, 1.0, 1.0, false);
    struct Scale {
        double y, r, m, v;
    };
    const std::vector<Scale> scales = {
        {1e-3, 1.0, 1.0, 1.0}, {1e4, 1.0, 1.0, 1.0}, {1e2, 3.0, 0.1, 7.0}, {1e-1, 0.01, 50.0, 0.2}};
    for (const double vs : {0.3, 0.9, 4.0}) {
        for (const bool clamp : {true, false}) {
            Contact ref = at_vstar(base, v_drive, vs);
            ref.clamp = clamp;
            const CollisionResult r0 = exact_collision(ref, v_drive);
            const double tc0 = hertz_contact_time(ref.y_eff, ref.reff, ref.meff, v_drive);
            for (const Scale& s : scales) {
                Contact c = base;
                c.y_eff *= s.y;
                c.reff *= s.r;
                c.meff *= s.m;
                c.clamp = clamp;
                const double v0 = v_drive * s.v;
                c = at_vstar(c, v0, vs);
                INFO("v* " << vs << " clamp " << clamp << " y scale " << s.y);
                CHECK(rel_diff(vstar(c, v0), vs) <= 1e-14);
                const CollisionResult res = exact_collision(c, v0);
                CHECK(std::abs(res.eps - r0.eps) <= 1e-9);
                const double tc = hertz_contact_time(c.y_eff, c.reff, c.meff, v0);
                CHECK(std::abs(res.contact_time / tc - r0.contact_time / tc0) <= 1e-9);
            }
        }
    }
}

TEST_CASE("theory: heavily overdamped contacts up to gamma_n = 1e6") {
    for (const double r : {0.6, 1.4}) {
        const Contact elastic = sphere_pair(y_eff, 0.0, density, r, r, false);
        const double tc = hertz_contact_time(elastic.y_eff, elastic.reff, elastic.meff, v_drive);
        const double xi_max = hertz_max_overlap(elastic.y_eff, elastic.reff, elastic.meff, v_drive);
        double last_c = 1.0;
        double last_u = 1.0;
        for (const double gamma_n : {1e4, 3e4, 1e5, 3e5, 1e6}) {
            INFO("R " << r << " gamma_n " << gamma_n);
            const Contact c = sphere_pair(y_eff, gamma_n, density, r, r, false);
            const CollisionResult clamped = exact_collision(c, v_drive);
            const CollisionResult loose = exact_collision(unclamped(c), v_drive);
            // Clamping removes the attractive phase: it ends earlier and restitutes more.
            CHECK(clamped.eps > loose.eps);
            CHECK(loose.eps > 0.0);
            CHECK(clamped.eps < last_c);
            CHECK(loose.eps < last_u);
            CHECK(clamped.contact_time > 0.0);
            CHECK(clamped.contact_time < tc);
            CHECK(clamped.contact_time < loose.contact_time);
            CHECK(std::isfinite(loose.contact_time));
            CHECK(clamped.xi_max == Approx(loose.xi_max).epsilon(1e-13));
            CHECK(clamped.xi_max < xi_max);
            last_c = clamped.eps;
            last_u = loose.eps;
        }
    }
}

TEST_CASE("theory: invalid arguments throw") {
    const Contact good = sphere_pair(y_eff, 1e3, density, 1.0, 1.0, false);
    CHECK_NOTHROW(exact_collision(sphere_pair(y_eff, 0.0, density, 1.0, 1.0, true), v_drive));
    for (const double bad : {0.0, -1.0, quiet_nan, std::numeric_limits<double>::infinity()}) {
        INFO("bad value " << bad);
        Contact c = good;
        c.y_eff = bad;
        CHECK_THROWS_AS(exact_collision(c, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(beta(c), std::invalid_argument);
        c = good;
        c.reff = bad;
        CHECK_THROWS_AS(exact_collision(c, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(paper_eta(c, v_drive), std::invalid_argument);
        c = good;
        c.meff = bad;
        CHECK_THROWS_AS(exact_collision(c, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(vstar(c, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(exact_collision(good, bad), std::invalid_argument);
        CHECK_THROWS_AS(vstar(good, bad), std::invalid_argument);
        CHECK_THROWS_AS(paper_eta(good, bad), std::invalid_argument);
        CHECK_THROWS_AS(hertz_contact_time(bad, 0.5, 4.0, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(hertz_contact_time(y_eff, bad, 4.0, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(hertz_contact_time(y_eff, 0.5, bad, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(hertz_contact_time(y_eff, 0.5, 4.0, bad), std::invalid_argument);
        CHECK_THROWS_AS(hertz_max_overlap(bad, 0.5, 4.0, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(hertz_max_overlap(y_eff, 0.5, 4.0, bad), std::invalid_argument);
        CHECK_THROWS_AS(sphere_pair(bad, 1e3, density, 1.0, 1.0, false), std::invalid_argument);
        CHECK_THROWS_AS(sphere_pair(y_eff, 1e3, bad, 1.0, 1.0, false), std::invalid_argument);
        CHECK_THROWS_AS(sphere_pair(y_eff, 1e3, density, bad, 1.0, false), std::invalid_argument);
        CHECK_THROWS_AS(sphere_pair(y_eff, 1e3, density, 1.0, bad, true), std::invalid_argument);
    }
    for (const double bad : {-1.0, quiet_nan}) {
        Contact c = good;
        c.gamma_n = bad;
        CHECK_THROWS_AS(exact_collision(c, v_drive), std::invalid_argument);
        CHECK_THROWS_AS(beta(c), std::invalid_argument);
        CHECK_THROWS_AS(sphere_pair(y_eff, bad, density, 1.0, 1.0, false), std::invalid_argument);
        CHECK_THROWS_AS(pade_restitution(bad), std::invalid_argument);
        CHECK_THROWS_AS(series_restitution(bad), std::invalid_argument);
    }
    CHECK_THROWS_AS(series_restitution(0.1, 10), std::invalid_argument);
    CHECK_THROWS_AS(series_restitution(0.1, -1), std::invalid_argument);
    CHECK(pade_restitution(0.0) == 1.0);
}
