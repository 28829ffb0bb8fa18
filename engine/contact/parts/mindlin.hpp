// Tangential part "mindlin": the Hertz-Mindlin no-slip tangential spring with a Coulomb limit
// (Mindlin 1949; Mindlin & Deresiewicz 1953, in the incremental form of DEM codes, e.g. Thornton
// & Yin 1991, LAMMPS GRANULAR's tangential mindlin_rescale): the stiffness grows with the contact
// radius a = sqrt(R_eff xi), k_t = 8 G* a, written here as k_t = kappa dF_el/dxi =
// kappa (3/2) k sqrt(R_eff) sqrt(xi) with kappa = k_t/k_n = 2(1 - nu)/(2 - nu) for two grains of
// one material (docs/contact-laws.md). Its history is the elastic tangential force itself:
//   F_e <- F_e (a/a_old if the contact shrank) - k_t(xi) g_t h,
//   F* = F_e - gamma m_eff g_t, cut to mu F_N sign(F*) beyond mu F_N (F_e = F* + gamma m_eff g_t),
// so that a stuck contact under a constant load is a spring of stiffness k_t(xi), and unloading
// scales the stored force down with the contact radius (the rescaling keeps the stored energy
// F_e^2 / (2 k_t) from growing as k_t falls, so the part is passive).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "engine/contact/part.hpp"
#include "engine/contact/parts/normal.hpp"

namespace gs::engine::contact {

struct Mindlin {
    static constexpr const char* name = "mindlin";
    static constexpr bool enabled = true;
    static constexpr bool stores_energy = true;
    static constexpr bool reads_overlap = true;
    struct Params {
        double ratio = 14.0 / 17.0;       // kappa = k_t / k_n: 2(1 - nu)/(2 - nu), nu = 0.3
        double gamma = 0;                 // 1/s
        std::optional<double> gamma_wall; // at grain-wall contacts; empty: gamma
    };
    static constexpr ParamKey<Params> keys[] = {
        {"material.mindlin_ratio", nullptr, 0.0, true, &Params::ratio, nullptr, "",
         "`mindlin`: ratio kappa of the tangential to the normal contact stiffness, "
         "2(1 - nu)/(2 - nu) for Poisson's ratio nu (the default 14/17: nu = 0.3)",
         nullptr},
        {"material.mindlin_gamma", "container.material.mindlin_gamma", 0.0, false, &Params::gamma,
         &Params::gamma_wall, "1/s",
         "`mindlin`: tangential damping gamma, F_t gets -gamma m_eff g_t",
         "`mindlin`'s gamma at grain-wall contacts; `same`: `material.mindlin_gamma`"}};
    /// Per-contact constants: c_t = kappa (3/2) k sqrt(R_eff) (k_t = c_t sqrt(xi)), g/s gamma
    /// m_eff.
    struct Coeffs {
        double c_t; // dyn/cm^{3/2}
        double gm;  // g/s
    };
    /// State: the elastic tangential force (dyn) and sqrt(xi) (cm^{1/2}) at the last evaluation.
    struct State {
        double ft;
        double sxi;
    };
    template <class R>
    static Coeffs history_coeffs(const R& r, const PairShape& s) {
        const Params& p = std::get<Params>(r.parts);
        const double g = s.wall ? p.gamma_wall.value_or(p.gamma) : p.gamma;
        return {p.ratio * 1.5 * r.k * std::sqrt(s.reff), g * s.m_tan};
    }
    /// k_t at the overlap of a head-on impact at the recipe's reference speed (dt: auto).
    template <class R>
    static double reference_stiffness(const R& r, const PairShape& s) {
        const Params& p = std::get<Params>(r.parts);
        return p.ratio * linear_normal_stiffness(r.k * std::sqrt(s.reff), s.m_dyn, r.v_ref);
    }
    template <class R>
    static bool active(const R&, double mu, double mu_wall) {
        return mu > 0 || mu_wall > 0;
    }
    template <class R>
    static double viscous_rate(const R& r) {
        const Params& p = std::get<Params>(r.parts);
        return std::max(p.gamma, p.gamma_wall.value_or(p.gamma));
    }
    static double force(double, double mu, double fn, double g_t, double xi, double h, State& s,
                        const Coeffs& c) {
        const double sx = std::sqrt(std::max(xi, 0.0));
        double fe = s.ft;
        if (s.sxi > sx) fe *= sx / s.sxi; // the contact radius shrank
        fe -= c.c_t * sx * g_t * h;
        const double damp = c.gm * g_t;
        double f = fe - damp;
        const double cap = mu * std::max(fn, 0.0);
        if (std::abs(f) > cap) {
            f = std::copysign(cap, f);
            fe = f + damp;
        }
        s.ft = fe;
        s.sxi = sx;
        return f;
    }
    /// Energy stored in the spring, F_e^2 / (2 k_t(xi)).
    static double energy(const State& s, const Coeffs& c) {
        const double k = c.c_t * s.sxi;
        return k > 0 ? 0.5 * s.ft * s.ft / k : 0.0;
    }
};

} // namespace gs::engine::contact
