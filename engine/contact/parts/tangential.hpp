// Tangential slot (docs/model.md §1.4, §1.4b). Every part has the same interface: a per-contact
// State (empty for history-free parts; the contact history carries a non-empty one across list
// rebuilds, all zeros for a new contact) and per-contact constants Coeffs (its recipe
// history_coeffs, cached with the history slot), both trivially copyable records of doubles;
// force(), the signed force on i along t = z x n, which may advance the State; and its set-up
// rules: `active` (does a scene's values give any friction), `viscous_rate` (the slip-relaxation
// rate gamma of its dashpot, for the time step's damping limit) and, for a part with a spring,
// `reference_stiffness` (for the stuck-spring period of `dt: auto`). A part whose State stores
// energy says so (`stores_energy`, `energy`: the ledger's spring term); one whose force reads the
// overlap says so (`reads_overlap`).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "engine/contact/part.hpp"
#include "engine/contact/parts/normal.hpp"

namespace gs::engine::contact {

struct NoTangential {
    static constexpr const char* name = "";
    static constexpr bool enabled = false;
    static constexpr bool stores_energy = false;
    static constexpr bool reads_overlap = false;
    struct State {};
    struct Coeffs {};
    template <class R>
    static Coeffs history_coeffs(const R&, const PairShape&) {
        return {};
    }
    template <class R>
    static bool active(const R&, double, double) {
        return false;
    }
    template <class R>
    static double viscous_rate(const R&) {
        return 0.0;
    }
    static double force(double, double, double, double, double, double, State&, const Coeffs&) {
        return 0.0;
    }
};

/// Haff-Werner viscous friction with Coulomb cap (§1.4). The signed tangential force on i along
/// t = z x n: -sign(g_t) min(gamma_s m_eff |g_t|, mu F_N) = -clamp(gamma_s m_eff g_t, -mu F_N,
/// mu F_N). F_N is the clamped normal force, >= 0 under ClampZero; with NoClamp a negative F_N
/// gives no friction. No history.
struct HaffWerner : NoTangential {
    static constexpr const char* name = "haff_werner";
    static constexpr bool enabled = true;
    struct Params {
        double gamma_s = 0;                 // 1/s
        std::optional<double> gamma_s_wall; // at grain-wall contacts; empty: gamma_s
    };
    /// Recipe: gs_m = gamma_s m_eff.
    static void coeffs(const Params& p, const PairShape& s, PairCoeffs& c) {
        c.gs_m = (s.wall ? p.gamma_s_wall.value_or(p.gamma_s) : p.gamma_s) * s.m_tan;
    }
    static double force(double gs_m, double mu, double fn, double g_t) {
        const double cap = mu * std::max(fn, 0.0);
        return -std::clamp(gs_m * g_t, -cap, cap);
    }
    static double force(double gs_m, double mu, double fn, double g_t, double, double, State&,
                        const Coeffs&) {
        return force(gs_m, mu, fn, g_t);
    }
    /// Friction at some contact: mu > 0 and gamma_s > 0 at grain-grain or at grain-wall ones.
    template <class R>
    static bool active(const R& r, double mu, double mu_wall) {
        return (mu > 0 && r.gamma_s > 0) || (mu_wall > 0 && r.gamma_s_wall.value_or(r.gamma_s) > 0);
    }
    template <class R>
    static double viscous_rate(const R& r) {
        return std::max(r.gamma_s, r.gamma_s_wall.value_or(r.gamma_s));
    }
};

/// Cundall-Strack tangential spring with Coulomb limit (docs/model.md §1.4b, Luding's truncation).
/// State: zeta (cm), the contact's accumulated tangential displacement, and the contact's spring
/// constants (cached with it in the history). force() takes zeta before this evaluation and
/// leaves the value after it; h is the time it advances (the step dt in the time loop, 0 when
/// forces are only probed). Trial force F* = -k_t (zeta + g_t h) - gamma_t m_eff g_t; beyond
/// mu F_N it is cut to mu F_N sign(F*) (the trial's direction; docs/model.md's "-mu F_N sign(F*)"
/// has a sign slip: the cut force must keep the trial's direction) and the spring shortened to
/// zeta = -(F_t + gamma_t m_eff g_t)/k_t, so a sliding contact does not keep storing energy.
struct CundallStrack {
    static constexpr const char* name = "cundall_strack";
    static constexpr bool enabled = true;
    static constexpr bool stores_energy = true;
    static constexpr bool reads_overlap = false;
    struct Params {
        double k_t_ratio = 2.0 / 7.0;       // k_t / linear_normal_stiffness
        double gamma_t = 0;                 // 1/s
        std::optional<double> gamma_t_wall; // at grain-wall contacts; empty: gamma_t
        double v_ref = 10;                  // cm/s, impact speed of linear_normal_stiffness
    };
    /// Spring constants of one contact (cached with the history slot at each rebuild).
    using Coeffs = SpringCoeffs;
    /// Recipe: k_t from the pair's normal dynamics (k = (2/3) Y/(1-nu^2); m_dyn), gamma_t m_eff
    /// with the m_eff of the tangential terms.
    static Coeffs coeffs(const Params& p, double k, const PairShape& s) {
        const double k_r = k * std::sqrt(s.reff);
        const double gt = s.wall ? p.gamma_t_wall.value_or(p.gamma_t) : p.gamma_t;
        return {p.k_t_ratio * linear_normal_stiffness(k_r, s.m_dyn, p.v_ref), gt * s.m_tan};
    }
    /// The recipe (CoeffRecipe, which holds Params and Hertz's k) of one contact's constants.
    template <class R>
    static Coeffs history_coeffs(const R& r, const PairShape& s) {
        return coeffs(static_cast<const Params&>(r), r.k, s);
    }
    /// k_t, for the stuck-spring period of `dt: auto`.
    template <class R>
    static double reference_stiffness(const R& r, const PairShape& s) {
        return history_coeffs(r, s).k_t;
    }
    /// Friction at some contact: mu > 0 at grain-grain or at grain-wall ones.
    template <class R>
    static bool active(const R&, double mu, double mu_wall) {
        return mu > 0 || mu_wall > 0;
    }
    template <class R>
    static double viscous_rate(const R& r) {
        return std::max(r.gamma_t, r.gamma_t_wall.value_or(r.gamma_t));
    }
    struct State {
        double zeta; // cm
    };
    static double force(double k_t, double gt_m, double mu, double fn, double g_t, double h,
                        double& zeta) {
        double z = zeta + g_t * h;
        const double damp = gt_m * g_t;
        double f = -k_t * z - damp;
        const double cap = mu * std::max(fn, 0.0);
        if (std::abs(f) > cap) {
            f = std::copysign(cap, f);
            z = -(f + damp) / k_t;
        }
        zeta = z;
        return f;
    }
    static double force(double, double mu, double fn, double g_t, double, double h, State& s,
                        const Coeffs& c) {
        return force(c.k_t, c.gt_m, mu, fn, g_t, h, s.zeta);
    }
    /// Energy stored in the spring, (1/2) k_t zeta^2 (the ledger's spring term).
    static double energy(double k_t, double zeta) { return 0.5 * k_t * zeta * zeta; }
    static double energy(const State& s, const Coeffs& c) { return energy(c.k_t, s.zeta); }
};

/// Torque convention (a part of the tangential choice): the torque term ti that the kernel
/// subtracts from tau_i, given ft R_i (tau_j always gets -ft R_j).
struct ConsistentTorques {
    static constexpr const char* suffix = "";
    /// tau_i = tau_j / R_j * R_i = -R_i ft (same sign, §1.4).
    static double on_i(double ft_ri) { return ft_ri; }
    /// The spin term of the slip g_t = (v_i - v_j).t - spin, from wri = omega_i R_i and
    /// wrj = omega_j R_j: the surfaces' velocities at the contact point, wri + wrj (§1.4).
    static double spin(double wri, double wrj) { return wri + wrj; }
    /// At a wall contact (the wall particle does not spin).
    static double spin_wall(double wri) { return wri; }
};

/// The torque signs printed in the paper (docs/model.md §1.4, §7.1), for sensitivity studies only.
/// Reading: n_S = -t, so the paper's v_rel = -g_t and its F_S = sign(v_rel) min(gamma_s m_eff
/// |v_rel|, mu F_N) is the force on i along t, the same force as HaffWerner; the torques are
/// taken as printed, M_i = +F_S R_i, M_j = -F_S R_j. So j (the wall particle at wall contacts,
/// the higher index in a grain pair) gets the consistent torque and i the opposite one:
/// friction then spins i up instead of down, |g_t| of a grain on a wall grows and the contact
/// can gain energy. (tau_i - (-x) is tau_i + x, bit for bit.)
struct PaperTorques {
    static constexpr const char* suffix = "_paper";
    static double on_i(double ft_ri) { return -ft_ri; }
    static double spin(double wri, double wrj) { return wri + wrj; }
    static double spin_wall(double wri) { return wri; }
};

/// The second dissipative reading of the paper's shear law (docs/model.md §1.4c): the torques
/// as printed (M_i = +F_S R_i, M_j = -F_S R_j, as PaperTorques) with the slip that makes the
/// force oppose the motion these torques couple to, g_t = (v_i - v_j).t + omega_i R_i -
/// omega_j R_j (spin = wrj - wri). The power of the contact's tangential loads is then
/// F_t g_t <= 0 (the ledger's term), so no contact gains energy; co-rotating equal neighbours
/// (omega_i R_i = omega_j R_j) feel no friction from the spins. At a wall contact the slip is
/// (v_i - v_wall).t + omega_i R_i and the torque +F_t R_i: the default's with omega_i -> -omega_i.
struct PaperSlip {
    static constexpr const char* suffix = "_paper_slip";
    static double on_i(double ft_ri) { return -ft_ri; }
    static double spin(double wri, double wrj) { return wrj - wri; }
    static double spin_wall(double wri) { return -wri; }
};

/// One choice of the scene's material.tangential: a tangential part with a torque convention.
template <class Tangential, class Torques = ConsistentTorques>
struct TangentialChoice {
    using tangential = Tangential;
    using torques = Torques;
};

} // namespace gs::engine::contact
