// The rolling slot (engine/contact/parts/constant_torque.hpp): the constant_torque part against
// hand values, its torques and ledger term in the kernel, bit-identity of a zero coefficient with
// no rolling part, and its scene keys (left out of the canonical text when unused).
#include "engine/contact/parts/constant_torque.hpp"

#include "engine/contact/registry.hpp"
#include "engine/run/forces.hpp"
#include "engine/run/setup.hpp"
#include "engine/scene/scene_yaml.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

using namespace gs::engine;
using namespace gs::engine::contact;

namespace {

using HW = TangentialChoice<HaffWerner>;
using Plain = ContactLaw<Hertz, Viscoelastic, ClampZero, HW, NoRolling>;
using Rolling = ContactLaw<Hertz, Viscoelastic, ClampZero, HW, ConstantTorque>;
using RollingOnly =
    ContactLaw<Hertz, Viscoelastic, ClampZero, TangentialChoice<NoTangential>, ConstantTorque>;

ConstantTorque::Params& rolling(CoeffRecipe& r) {
    return std::get<ConstantTorque::Params>(r.parts);
}

// Grain 0 (R = 1) on grain 1 (R = 0.75; a wall particle if `wall`) at 35 degrees, xi = 0.05,
// sliding and spinning; lists built.
System pair(bool wall, double mu_roll) {
    System s;
    s.p.resize(2, wall ? 1 : 2);
    const double r[2] = {1.0, 0.75};
    for (std::size_t k = 0; k < 2; ++k) {
        const double m = 2.0 * 4.0 / 3.0 * std::numbers::pi * r[k] * r[k] * r[k];
        s.p.radius[k] = r[k];
        s.p.mass[k] = m;
        if (k == 0 || !wall) {
            s.p.inv_mass[k] = 1.0 / m;
            s.p.inv_inertia[k] = 1.0 / (0.4 * m * r[k] * r[k]);
        }
    }
    const double theta = 35.0 * std::numbers::pi / 180.0, d = 1.75 - 0.05;
    s.p.x[1] = 10.0;
    s.p.y[1] = 10.0;
    s.p.x[0] = 10.0 + d * std::cos(theta);
    s.p.y[0] = 10.0 + d * std::sin(theta);
    s.p.vx[0] = 3.0;
    s.p.vy[0] = -20.0;
    s.p.omega[0] = 7.0;
    if (!wall) s.p.omega[1] = -2.0;
    s.recipe->k = 2.0 / 3.0 * 1e8;
    s.recipe->gamma_n = 1e3;
    s.recipe->gamma_s = 1e3;
    s.recipe->overlap_fraction = 0.9;
    rolling(*s.recipe).mu_roll = mu_roll;
    rolling(*s.recipe).mu_roll_wall = 2.0 * mu_roll;
    rolling(*s.recipe).omega_roll = 4.0;
    s.mu = 0.5;
    s.nl.setup({0.0, 40.0, 0.0, 40.0, 2.0 * 1.0 + 0.5}, 0.5, *s.recipe, FlatWalls{});
    s.nl.build(s.p, 0.0);
    return s;
}

const char* scene_text = R"(name: plain
seed: 1
container: {width: 30, wall_height: 40}
grains: {count: 10, radii: {min: 0.6, max: 1.4}, density: 2.0}
material: {y_eff: 1.0e8, gamma_n: 1.0e3%s}
drive: {amplitude: 1, frequency: 10}
integrator: {scheme: verlet, dt: 2.0e-5}
schedule: {transient_cycles: 1, averaged_cycles: 1}
)";

Scene scene_with(const std::string& material_extra, const std::string& container_extra = "") {
    char buf[1024];
    std::snprintf(buf, sizeof buf, scene_text, material_extra.c_str());
    std::string text = buf;
    if (!container_extra.empty())
        text.replace(text.find("container: {width: 30, wall_height: 40}"), 39,
                     "container: {width: 30, wall_height: 40, material: {" + container_extra +
                         "}}");
    return parse_scene(text, "test");
}

} // namespace

TEST_CASE("rolling: constant_torque is -mu_r R_r F_n sign(w), linear below omega_roll",
          "[contact][rolling]") {
    // mu_r = 0.25, R_r = 2 cm, F_n = 8 dyn: cap 4 dyn cm (exact); omega_roll = 10 rad/s.
    const ConstantTorque::Consts k{0.25, 0.1};
    CHECK(ConstantTorque::torque(k, 2.0, 8.0, 20.0) == -4.0); // saturated: model A
    CHECK(ConstantTorque::torque(k, 2.0, 8.0, -1e6) == 4.0);
    CHECK(ConstantTorque::torque(k, 2.0, 8.0, 10.0) == -4.0); // the edge of the linear zone
    // Linear zone: -cap w / omega_roll; w = -5 -> +2 (0.1 is inexact: 2 ulp).
    CHECK(ConstantTorque::torque(k, 2.0, 8.0, -5.0) == Approx(2.0).epsilon(1e-15));
    CHECK(ConstantTorque::torque(k, 2.0, 8.0, 0.0) == 0.0);
    // No load or an attractive one (NoClamp): no torque.
    CHECK(ConstantTorque::torque(k, 2.0, 0.0, 20.0) == 0.0);
    CHECK(ConstantTorque::torque(k, 2.0, -8.0, 20.0) == 0.0);
    // The power M w is never positive.
    for (const double w : {-30.0, -3.0, -0.1, 0.0, 0.1, 3.0, 30.0})
        CHECK(ConstantTorque::torque(k, 2.0, 8.0, w) * w <= 0.0);

    PartParams parts;
    std::get<ConstantTorque::Params>(parts) = {0.1, std::nullopt, 5.0};
    CHECK(ConstantTorque::consts(parts, true).mu_r == 0.1); // the wall inherits
    CHECK(ConstantTorque::consts(parts, false).inv_omega == 0.2);
    CHECK(ConstantTorque::active(parts));
    std::get<ConstantTorque::Params>(parts).mu_roll_wall = 0.3;
    CHECK(ConstantTorque::consts(parts, true).mu_r == 0.3);
    CHECK(ConstantTorque::consts(parts, false).mu_r == 0.1);
    std::get<ConstantTorque::Params>(parts) = {};
    CHECK_FALSE(ConstantTorque::active(parts)); // default mu_roll = 0: off
    std::get<ConstantTorque::Params>(parts).mu_roll_wall = 0.3;
    CHECK(ConstantTorque::active(parts)); // walls only
}

TEST_CASE("rolling: the kernel adds M_r to tau_i, -M_r to tau_j and -M_r w to the dissipation",
          "[contact][rolling][kernel]") {
    for (const bool wall : {false, true}) {
        INFO((wall ? "wall particle" : "grain pair"));
        System a = pair(wall, 0.1), b = pair(wall, 0.1);
        compute_forces<Plain, true, false>(a, 0.0);
        compute_forces<Rolling, true, false>(b, 0.0);
        // Forces unchanged: rolling only adds torques.
        CHECK(b.p.fx[0] == a.p.fx[0]);
        CHECK(b.p.fy[0] == a.p.fy[0]);
        const double fn = std::hypot(a.p.fx[0], a.p.fy[0]); // bound on F_n (|F| >= F_n)
        const double w = wall ? 7.0 : 9.0;                  // omega_0 - omega_1
        const double r_roll = 0.75 / 1.75;
        const double mu_r = wall ? 0.2 : 0.1;
        // w > omega_roll = 4: saturated, M = -mu_r R_r F_n; F_n from the force normal to t.
        const double dx = a.p.x[0] - a.p.x[1], dy = a.p.y[0] - a.p.y[1], d = std::hypot(dx, dy);
        const double f_n = (a.p.fx[0] * dx + a.p.fy[0] * dy) / d;
        REQUIRE(f_n > 0);
        REQUIRE(f_n <= fn);
        const double m = -mu_r * r_roll * f_n;
        CHECK(b.p.tau[0] - a.p.tau[0] == Approx(m).epsilon(1e-12));
        if (!wall) CHECK(b.p.tau[1] - a.p.tau[1] == Approx(-m).epsilon(1e-12));
        CHECK(b.rates.diss_tangential - a.rates.diss_tangential == Approx(-m * w).epsilon(1e-10));
        CHECK(b.rates.diss_normal == a.rates.diss_normal);
        CHECK(b.rates.elastic == a.rates.elastic);
    }
    // Without a tangential part the law still rotates the grains, by the rolling torque alone.
    STATIC_REQUIRE(RollingOnly::needs_rotation);
    System c = pair(false, 0.1);
    compute_forces<RollingOnly, true, false>(c, 0.0);
    CHECK(c.p.tau[0] < 0.0); // opposes omega_0 - omega_1 = 9 > 0
    CHECK(c.p.tau[1] == -c.p.tau[0]);
    CHECK(c.rates.diss_tangential > 0.0);
}

TEST_CASE("rolling: mu_roll = 0 gives the bits of the law without a rolling part",
          "[contact][rolling][kernel]") {
    for (const bool wall : {false, true}) {
        System a = pair(wall, 0.0), b = pair(wall, 0.0);
        compute_forces<Plain, true, false>(a, 0.0);
        compute_forces<Rolling, true, false>(b, 0.0);
        for (std::size_t k = 0; k < 2; ++k) {
            CHECK(b.p.fx[k] == a.p.fx[k]);
            CHECK(b.p.fy[k] == a.p.fy[k]);
            CHECK(b.p.tau[k] == a.p.tau[k]);
        }
        CHECK(b.rates.diss_tangential == a.rates.diss_tangential);
    }
}

TEST_CASE("rolling: registry names and selection", "[contact][rolling][registry]") {
    CHECK(std::string(rolling_names[0]) == "none");
    CHECK(std::string(rolling_names[rolling_index<ConstantTorque>]) == "constant_torque");
    CHECK(Rolling::name() == "hertz+viscoelastic+clamp0+haff_werner+constant_torque");
    CHECK(RollingOnly::name() == "hertz+viscoelastic+clamp0+constant_torque");
    CHECK(std::holds_alternative<Rolling>(
        select_law(true, true, TangentialLaw::haff_werner, rolling_index<ConstantTorque>)));
    CHECK(std::holds_alternative<Plain>(select_law(true, true, TangentialLaw::haff_werner)));
}

TEST_CASE("rolling: scene keys, their wall variant, and scenes without them unchanged",
          "[contact][rolling][scene]") {
    const Scene plain = scene_with("");
    const std::string text = to_canonical_yaml(plain);
    CHECK(text.find("roll") == std::string::npos); // no key of the rolling slot printed
    CHECK(law_name(build_engine(plain).law()) == "hertz+viscoelastic+clamp0+haff_werner");

    const Scene s =
        scene_with(", rolling: constant_torque, mu_roll: 0.05, omega_roll: 2", "mu_roll: 0.2");
    const auto& p = std::get<ConstantTorque::Params>(s.material.parts.get());
    CHECK(s.material.rolling == rolling_index<ConstantTorque>);
    CHECK(p.mu_roll == 0.05);
    CHECK(p.omega_roll == 2.0);
    CHECK(p.mu_roll_wall == 0.2);
    CHECK(law_name(build_engine(s).law()) ==
          "hertz+viscoelastic+clamp0+haff_werner+constant_torque");
    // The canonical text reads back to the same scene.
    const Scene again = parse_scene(to_canonical_yaml(s), "again");
    CHECK(to_canonical_yaml(again) == to_canonical_yaml(s));
    CHECK(std::get<ConstantTorque::Params>(again.material.parts.get()).mu_roll_wall == 0.2);

    // A rolling part without a coefficient: no rolling in the law (as mu = 0 drops friction).
    const Scene zero = scene_with(", rolling: constant_torque");
    CHECK(law_name(build_engine(zero).law()) == "hertz+viscoelastic+clamp0+haff_werner");
    CHECK_THROWS_WITH(scene_with(", rolling: sticky"), Catch::Contains("constant_torque"));
    CHECK_THROWS_WITH(scene_with(", mu_roll: -1"), Catch::Contains("mu_roll"));
}
