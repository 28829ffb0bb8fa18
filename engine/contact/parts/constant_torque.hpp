// Rolling part "constant_torque": the constant directional torque model (model A of Ai, Chen,
// Rotter & Ooi, Powder Technology 206 (2011) 269-282), M_r = -mu_r R_r F_n w/|w|, with a linear
// zone |w| < omega_roll so that the torque goes to zero with the relative rotation instead of
// flipping sign every step (docs/contact-laws.md).
#pragma once

#include <algorithm>
#include <optional>
#include <tuple>

#include "engine/contact/part.hpp"

namespace gs::engine::contact {

/// Torque on i (j gets the opposite one) resisting the relative rotation w = omega_i - omega_j
/// (omega_j = 0 at walls): M_r = -mu_r R_r F_n clamp(w / omega_roll, -1, 1), with R_r the
/// rolling radius R_i R_j / (R_i + R_j) (R_i at a flat wall) and F_n >= 0 the clamped normal
/// force. For |w| >= omega_roll this is Ai et al.'s model A, |M_r| = mu_r R_r F_n; below, a
/// viscous zone of coefficient mu_r R_r F_n / omega_roll relaxes w to zero at the rate
/// lambda_r = mu_r R_r F_n (1/I_i + 1/I_j) / omega_roll, which lambda_r dt must keep below the
/// integrator's damping limit (setup.hpp: 0.163 Gear-6, 1 Verlet). Power M_r w <= 0: the
/// rolling dissipation, a term of the tangential dissipation in the ledger.
struct ConstantTorque {
    static constexpr const char* name = "constant_torque";
    static constexpr bool enabled = true;
    struct Params {
        double mu_roll = 0;                 // mu_r, rolling-resistance coefficient (1)
        std::optional<double> mu_roll_wall; // at grain-wall contacts; empty: mu_roll
        double omega_roll = 10;             // rad/s, half-width of the linear zone
    };
    static constexpr ParamKey<Params> keys[] = {
        {"material.mu_roll", "container.material.mu_roll", 0.0, false, &Params::mu_roll,
         &Params::mu_roll_wall, "", "rolling-resistance coefficient mu_r of `constant_torque`",
         "mu_r at grain-wall contacts; `same`: `material.mu_roll`"},
        {"material.omega_roll", nullptr, 0.0, true, &Params::omega_roll, nullptr, "rad/s",
         "`constant_torque`: relative rolling rate below which the torque falls linearly to 0",
         nullptr}};
    struct Consts {
        double mu_r;      // 1
        double inv_omega; // s/rad
    };
    /// Any torque at all: mu_roll > 0 at grain-grain or grain-wall contacts.
    template <class Parts>
    static bool active(const Parts& parts) {
        const Params& p = std::get<Params>(parts);
        return p.mu_roll > 0 || p.mu_roll_wall.value_or(p.mu_roll) > 0;
    }
    template <class Parts>
    static Consts consts(const Parts& parts, bool wall) {
        const Params& p = std::get<Params>(parts);
        return {wall ? p.mu_roll_wall.value_or(p.mu_roll) : p.mu_roll, 1.0 / p.omega_roll};
    }
    static double torque(const Consts& k, double r_roll, double fn, double w_rel) {
        const double cap = k.mu_r * r_roll * std::max(fn, 0.0);
        return -cap * std::clamp(w_rel * k.inv_omega, -1.0, 1.0);
    }
};

} // namespace gs::engine::contact
