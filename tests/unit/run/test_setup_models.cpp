// Scene -> engine set-up of the model options (engine/run/setup.hpp): the disc mass model and
// its thickness, masses of grains and wall particles, the wall material overrides and the
// Cundall-Strack limits of dt: auto.
#include "engine/run/setup.hpp"

#include "engine/scene/scene_yaml.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace gs::engine;

namespace {

Scene small_scene() {
    return load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
}

} // namespace

TEST_CASE("setup: disc masses rho pi R^2 h with the mean mass of the sphere model",
          "[setup][mass]") {
    // h = (4/3) <R^3>/<R^2>; for R ~ U[0.6, 1.4]: <R^3> = (1.4^4 - 0.6^4)/3.2 = 1.16,
    // <R^2> = (1.4^3 - 0.6^3)/2.4 = 1.05333, h = 1.468354 cm (hand values, 1e-6).
    Scene s = small_scene();
    CHECK(disc_thickness(s.grains) == Approx(4.0 / 3.0 * 1.16 / (2.528 / 2.4)).epsilon(1e-12));
    CHECK(disc_thickness(s.grains) == Approx(1.468354).epsilon(1e-6));
    s.grains.radii = {1.0, 1.0};
    CHECK(disc_thickness(s.grains) == Approx(4.0 / 3.0).epsilon(1e-15)); // monodisperse: 4R/3
    s = small_scene();
    const double rho = s.grains.density;
    CHECK(grain_mass(s.grains, 1.2) == rho * 4.0 / 3.0 * std::numbers::pi * 1.2 * 1.2 * 1.2);
    s.grains.mass = MassModel::disc;
    const double h = disc_thickness(s.grains);
    CHECK(grain_mass(s.grains, 1.2) == Approx(rho * std::numbers::pi * 1.44 * h).epsilon(1e-15));
    // Mean masses over the distribution agree: rho pi h <R^2> = rho 4/3 pi <R^3>.
    CHECK(rho * std::numbers::pi * h * (2.528 / 2.4) ==
          Approx(rho * 4.0 / 3.0 * std::numbers::pi * 1.16).epsilon(1e-12));

    // The engine's grains and wall particles get the model's masses; I = kappa m R^2.
    const Engine e = build_engine(s);
    const Particles& p = e.sys.p;
    double sum = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(p.n); ++k) {
        const double r = p.radius[k];
        CHECK(p.mass[k] == Approx(rho * std::numbers::pi * r * r * h).epsilon(1e-15));
        if (k < static_cast<std::size_t>(p.ng)) {
            CHECK(p.inv_inertia[k] * 0.4 * p.mass[k] * r * r == Approx(1.0).epsilon(1e-15));
            sum += p.mass[k];
        }
    }
    // 150 radii: the sample mean mass is within a few standard errors (sd/sqrt(150) ~ 4 %) of
    // the sphere model's mean 9.72 g.
    CHECK(sum / p.ng == Approx(rho * 4.0 / 3.0 * std::numbers::pi * 1.16).epsilon(0.12));
}

TEST_CASE("setup: wall material overrides reach the wall contacts only", "[setup][walls]") {
    Scene s = small_scene();
    s.container.material.mu = 0.2;
    s.container.material.gamma_s = 2500.0;
    s.container.material.gamma_n = 40.0;
    Engine e = build_engine(s);
    CHECK(e.sys.mu == s.material.mu);
    CHECK(e.sys.mu_wall == 0.2);
    e.init();
    const PairList& gw = e.sys.nl.wall_pairs();
    const PairList& gg = e.sys.nl.grain_pairs();
    REQUIRE(gw.size() > 0);
    REQUIRE(gg.size() > 0);
    const Particles& p = e.sys.p;
    auto meff = [&](const PairList& L, std::size_t k) {
        const double a = p.mass[static_cast<std::size_t>(L.i[k])];
        const double b = p.mass[static_cast<std::size_t>(L.j[k])];
        return a * b / (a + b);
    };
    auto sqrt_reff = [&](const PairList& L, std::size_t k) {
        const double a = p.radius[static_cast<std::size_t>(L.i[k])];
        const double b = p.radius[static_cast<std::size_t>(L.j[k])];
        return std::sqrt(a * b / (a + b));
    };
    CHECK(gw.c[0].gs_m == Approx(2500.0 * meff(gw, 0)).epsilon(1e-15));
    CHECK(gg.c[0].gs_m == Approx(s.material.gamma_s * meff(gg, 0)).epsilon(1e-15));
    CHECK(gw.c[0].g_r == Approx(40.0 * sqrt_reff(gw, 0)).epsilon(1e-15));
    CHECK(gg.c[0].g_r == Approx(s.material.gamma_n * sqrt_reff(gg, 0)).epsilon(1e-15));
    // A scene whose grains are frictionless but whose walls are not still gets friction.
    s.material.mu = 0;
    CHECK(build_engine(s).rotation());
    s.container.material.mu = 0;
    CHECK_FALSE(build_engine(s).rotation());
}

TEST_CASE("setup: dt auto resolves the Cundall-Strack spring", "[setup][cundall_strack]") {
    // The shortest stuck-spring half period pi / Omega, Omega^2 = k_t (1 + 1/kappa) * (2/m for a
    // free pair, 1/m against a wall), enters the accuracy limit; with k_t_ratio = 2/7 a free
    // pair's tangential and linearised normal frequencies agree, i.e. pi/Omega =
    // pi / sqrt(k_lin / m_eff) (checked to 1e-12).
    Scene s = small_scene();
    CHECK(shortest_tangential_half_period(s) == HUGE_VAL);
    s.material.tangential = TangentialLaw::cundall_strack;
    const double t_half = shortest_tangential_half_period(s);
    const double r = s.grains.radii.min, m = grain_mass(s.grains, r);
    const double k_r = 2.0 / 3.0 * s.material.y_eff * std::sqrt(0.5 * r);
    const double v = 2 * std::numbers::pi * s.drive.frequency * s.drive.amplitude;
    // dF_el/dxi = (3/2) k_r sqrt(xi) at the maximum overlap xi = (5 m_eff v^2 / (4 k_r))^{2/5}
    // of an elastic head-on impact (docs/model.md §3).
    const double k_lin = 1.5 * k_r * std::sqrt(std::pow(1.25 * 0.5 * m * v * v / k_r, 0.4));
    const double pair = std::numbers::pi / std::sqrt(k_lin / (0.5 * m));
    CHECK(t_half <= pair * (1 + 1e-12));
    CHECK(t_half < shortest_contact_time(s));
    s.integrator.dt_auto = true;
    s.integrator.kind = IntegratorKind::verlet; // accuracy-limited
    CHECK(resolved_dt(s) <= s.integrator.dt_fraction * t_half * (1 + 1e-12));
}

TEST_CASE("setup: grains.start_overlap packs the lattice so that neighbours overlap", "[setup]") {
    // Lattice spacing (2 - f) R_max: the first two grains of the bottom row are d apart, so two
    // R_max grains would overlap by f R_max; the default keeps the loose 2.07 R_max.
    Scene s = small_scene();
    const double rmax = s.grains.radii.max;
    auto spacing = [](const Engine& e) { return e.sys.p.x[1] - e.sys.p.x[0]; };
    CHECK(spacing(build_engine(s)) == Approx(2.07 * rmax).epsilon(1e-12));
    s.grains.start_overlap = 0.5;
    const Engine e = build_engine(s);
    CHECK(spacing(e) == Approx(1.5 * rmax).epsilon(1e-12));
    // Some neighbouring pair overlaps: radii are U[0.6, 1.4], so a pair with R_i + R_j > 2.1 does.
    bool overlap = false;
    for (Index i = 0; i + 1 < e.sys.p.ng; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const double d =
            std::hypot(e.sys.p.x[u + 1] - e.sys.p.x[u], e.sys.p.y[u + 1] - e.sys.p.y[u]);
        overlap |= d < e.sys.p.radius[u] + e.sys.p.radius[u + 1];
    }
    CHECK(overlap);
}
