// The set-up path a production run takes (engine/run/setup.hpp), on a built engine: the
// per-pair constants the neighbour lists hold for every listed pair of a polydisperse bed
// against recipe_for's formulas from R_i, R_j, m_i, m_j (k = 2/3 Y sqrt(R_eff), g = gamma_n
// sqrt(R_eff), gamma_s m_eff, xi_lim = f min(R_i, R_j)); the settling damping while settling and
// the scene's own afterwards, with the law the scene names; the drive's amplitude, omega =
// 2 pi f and phase 0 at the drive start; and place_walls moving the wall particles with it.
// Expected values are computed here in the recipe's order of operations, so they agree to the
// last bit; a relative 1e-14 leaves room only for a different but equivalent rounding.
#include "engine/run/setup.hpp"

#include "engine/core/errors.hpp"
#include "engine/scene/scene_yaml.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace gs::engine;

namespace {

/// 150 grains with radii U[0.6, 1.4] (polydisperse), quick settling (v_rest 10 cm/s).
Scene tiny_scene() {
    return load_scene(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
}

/// Every listed pair's constants against the recipe's formulas with normal damping gamma_n,
/// tangential damping gamma_s (grain pairs) and gamma_s_wall (wall pairs). Returns the number of
/// pairs checked.
std::size_t check_pairs(const Engine& e, const Scene& s, double gamma_n, double gamma_n_wall,
                        double gamma_s_wall) {
    const Particles& p = e.sys.p;
    const double k = 2.0 / 3.0 * s.material.y_eff;
    const double f = s.guard.max_overlap_fraction;
    std::size_t checked = 0, bad = 0;
    for (const bool wall : {false, true}) {
        const PairList& L = wall ? e.sys.nl.wall_pairs() : e.sys.nl.grain_pairs();
        for (std::size_t q = 0; q < L.size(); ++q) {
            const auto i = static_cast<std::size_t>(L.i[q]), j = static_cast<std::size_t>(L.j[q]);
            const double ri = p.radius[i], rj = p.radius[j], mi = p.mass[i], mj = p.mass[j];
            const double reff = ri * rj / (ri + rj);
            const double meff = mi * mj / (mi + mj); // wall_meff: pair (the wall's nominal mass)
            const contact::PairCoeffs& c = L.c[q];
            const bool ok =
                c.k_r == Approx(k * std::sqrt(reff)).epsilon(1e-14) &&
                c.g_r == Approx((wall ? gamma_n_wall : gamma_n) * std::sqrt(reff)).epsilon(1e-14) &&
                c.gs_m ==
                    Approx((wall ? gamma_s_wall : s.material.gamma_s) * meff).epsilon(1e-14) &&
                c.xi_lim == Approx(f * std::min(ri, rj)).epsilon(1e-14) && L.rsum[q] == ri + rj;
            if (!ok && bad++ < 3) {
                INFO((wall ? "wall pair " : "grain pair ")
                     << i << "-" << j << ": k_r " << c.k_r << " g_r " << c.g_r << " gs_m " << c.gs_m
                     << " xi_lim " << c.xi_lim);
                CHECK(ok);
            }
            ++checked;
        }
    }
    CHECK(bad == 0);
    return checked;
}

} // namespace

TEST_CASE("setup path: settling damping while settling, the scene's own after, on every pair",
          "[setup][path]") {
    Scene s = tiny_scene();
    s.container.material.gamma_s = 2500.0; // distinct wall values: a mix-up of the two shows
    // While settling: stop it at once (max_time below the first check) and look at the engine as
    // the settling phase left it.
    {
        Scene q = s;
        q.schedule.settle.max_time = 1e-9;
        Engine e = build_engine(q);
        CHECK_THROWS_AS(settle_and_start_drive(e, q), gs::RunError);
        const double g = q.schedule.settle.gamma_n;
        REQUIRE(g != s.material.gamma_n);
        // Settling: every contact, walls included, uses the settling damping.
        CHECK(check_pairs(e, q, g, g, 2500.0) > 100);
        CHECK_FALSE(e.sys.drive.on);
    }
    Engine e = build_engine(s);
    settle_and_start_drive(e, s);
    // A settled bed of 150 grains on the floor: hundreds of listed pairs, polydisperse.
    CHECK(check_pairs(e, s, s.material.gamma_n, s.material.gamma_n, 2500.0) > 300);
    // The law the scene names: damped, clamped, Haff-Werner, no rolling resistance.
    CHECK(e.law_name() == "hertz+viscoelastic+clamp0+haff_werner");
    CHECK(e.law_name().find("haff_werner") != std::string::npos);
}

TEST_CASE("setup path: elastic and Cundall-Strack scenes get their laws after settling",
          "[setup][path]") {
    Scene s = tiny_scene();
    s.material.gamma_n = 0; // elastic after settling (settling itself is damped)
    s.material.tangential = contact::TangentialLaw::cundall_strack;
    s.container.material.gamma_n = std::nullopt;
    Engine e = build_engine(s);
    settle_and_start_drive(e, s);
    CHECK(e.law_name() == "hertz+cundall_strack");
    CHECK(check_pairs(e, s, 0.0, 0.0, s.material.gamma_s) > 300);
}

TEST_CASE("setup path: the drive starts at phase 0 with omega = 2 pi f, the walls follow it",
          "[setup][path][drive]") {
    const Scene s = tiny_scene();
    Engine e = build_engine(s);
    const SettleInfo info = settle_and_start_drive(e, s);
    CHECK(info.time > 0);
    const Drive& d = e.sys.drive;
    CHECK(d.on);
    CHECK(d.amplitude == s.drive.amplitude);
    CHECK(d.omega == 2.0 * std::numbers::pi * s.drive.frequency);
    CHECK(d.t0 == e.sys.time());
    // Phase 0: x_box(t0) = 0 rising, v_box(t0) = A omega; a quarter period later x = A, v = 0.
    CHECK(d.x(d.t0) == 0.0);
    CHECK(d.v(d.t0) == s.drive.amplitude * d.omega);
    const double quarter = 0.25 / s.drive.frequency;
    CHECK(d.x(d.t0 + quarter) == Approx(s.drive.amplitude).epsilon(1e-14));
    CHECK(std::abs(d.v(d.t0 + quarter)) < 1e-12 * s.drive.amplitude * d.omega);

    // place_walls(t): wall particle k at its container-frame x0 + x_box(t) with velocity
    // v_box(t); y, radii and the grains untouched.
    Particles& p = e.sys.p;
    const auto ng = static_cast<std::size_t>(p.ng), n = static_cast<std::size_t>(p.n);
    REQUIRE(n > ng);
    const std::vector<double> y0(p.y.begin(), p.y.end()), gx(p.x.begin(), p.x.begin() + p.ng);
    for (const double t : {d.t0 + 0.3 * quarter, d.t0 + quarter, d.t0 + 2.7 * quarter}) {
        e.sys.place_walls(t);
        for (std::size_t k = ng; k < n; ++k) {
            CHECK(p.x[k] == p.wall_x0[k - ng] + d.x(t));
            CHECK(p.vx[k] == d.v(t));
            CHECK(p.vy[k] == 0.0);
        }
        CHECK(std::equal(y0.begin(), y0.end(), p.y.begin()));
        CHECK(std::equal(gx.begin(), gx.end(), p.x.begin()));
    }
    // After a stretch of the time loop the walls are where the drive has the box now.
    e.advance(1234);
    const double t = e.sys.time();
    for (std::size_t k = ng; k < n; ++k) {
        CHECK(p.x[k] == Approx(p.wall_x0[k - ng] + d.x(t)).margin(1e-12));
        CHECK(p.vx[k] == Approx(d.v(t)).margin(1e-9));
    }
}
