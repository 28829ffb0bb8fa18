// Damping slot (normal dissipation, docs/model.md §1.3) and Clamp slot (the attractive-force
// policy). A part with `enabled = false` adds no code to the kernel.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/contact/part.hpp"

namespace gs::engine::contact {

struct NoDamping {
    static constexpr const char* name = "";
    static constexpr bool enabled = false;
    static double force(double, double, double) { return 0.0; }
};

/// Viscoelastic damping gamma_n sqrt(R_eff) sqrt(xi) xi_dot [BSHP], xi_dot > 0 on approach.
struct Viscoelastic {
    static constexpr const char* name = "viscoelastic";
    static constexpr bool enabled = true;
    struct Params {
        double gamma_n = 0;                 // g/(cm s)
        std::optional<double> gamma_n_wall; // at grain-wall contacts; empty: gamma_n
    };
    /// Recipe: g_r = gamma_n sqrt(R_eff).
    static void coeffs(const Params& p, const PairShape& s, PairCoeffs& c) {
        c.g_r = (s.wall ? p.gamma_n_wall.value_or(p.gamma_n) : p.gamma_n) * std::sqrt(s.reff);
    }
    static double force(double g_r, double sqrt_xi, double xi_dot) {
        return g_r * sqrt_xi * xi_dot;
    }
};

/// Attractive-force policy (§1.3): the surfaces separate when the force vanishes. The first
/// part of the Clamp list is the one laws without damping use (their force is never attractive),
/// and the law's name shows the clamp only with damping.
struct ClampZero {
    static constexpr const char* name = "clamp0";
    static double apply(double fn) { return std::max(fn, 0.0); }
};
struct NoClamp {
    static constexpr const char* name = "";
    static double apply(double fn) { return fn; }
};

} // namespace gs::engine::contact
