// Test helper: an Engine over a few hand-placed spheres (grains and kinematic wall particles),
// no container (optionally flat walls), for the physics tests. The engine is built in bodies.cpp,
// the one test unit here that sees the contact parts' recipe and registry.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "engine/contact/choices.hpp"
#include "engine/run/engine.hpp"

namespace gs::test {

/// Gravity of the tests that load a contact with a grain's weight, cm/s^2.
inline constexpr double kg = 981.0;
/// The Hertz prefactor (2/3) Y/(1 - nu^2) of World's default y_eff (1e8 dyn/cm^2): the normal
/// force is kHertz sqrt(R_eff) xi^(3/2).
inline constexpr double kHertz = 2.0 / 3.0 * 1e8;

struct Body {
    double x = 0, y = 0, vx = 0, vy = 0, omega = 0, r = 1;
    bool wall = false; // kinematic wall particle (must come after all grains)
};

struct World {
    double y_eff = 1e8, gamma_n = 1e3, gamma_s = 1e3, mu = 0.5, gravity = 0, density = 2;
    double dt = 1e-5, skin = 0.5;
    bool gear6 = true, ledger = false, clamp = true, friction = true;
    engine::contact::TangentialLaw tangential = engine::contact::TangentialLaw::haff_werner;
    /// The constant_torque part's parameters (engine/contact/parts/constant_torque.hpp);
    /// mu_roll > 0 selects the part.
    struct Rolling {
        double mu_roll = 0;
        std::optional<double> mu_roll_wall;
        double omega_roll = 10;
    } rolling;
    double k_t_ratio = 2.0 / 7.0, gamma_t = 0, v_ref = 10; // Cundall-Strack
    std::optional<double> mu_wall, gamma_n_wall, gamma_s_wall, gamma_t_wall;
    engine::FlatWalls flat; // disabled unless enabled here (container frame = lab frame)
};

inline double sphere_mass(double density, double r) {
    return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

/// An Engine over `bodies` with the world's law (configured and initialised); bodies.cpp.
engine::Engine make_engine(const std::vector<Body>& bodies, const World& w);

inline double total_energy(const engine::Engine& e) {
    const engine::EnergyParts p = engine::energy_parts(e.sys);
    return p.kin_trans + p.kin_rot + p.potential;
}

} // namespace gs::test
