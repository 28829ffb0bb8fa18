// A contact law composed at compile time from one part per slot (docs/model.md §1.3-1.4b):
// Normal -> Damping -> Clamp -> Tangential (with its torque convention) -> Rolling. The law is
// the one per-contact evaluation every kernel pass calls (engine/run/forces.hpp): normal() for
// the normal force and its ledger terms, then tangential() for the friction and rolling loads
// and their ledger term. Parts that are off (`enabled = false`, empty State) add no code.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>

#include "engine/contact/part.hpp"
#include "engine/contact/parts/damping.hpp"
#include "engine/contact/parts/normal.hpp"
#include "engine/contact/parts/rolling.hpp"
#include "engine/contact/parts/tangential.hpp"

namespace gs::engine::contact {

/// Normal force (along n, on i) of one contact and its ledger terms.
struct NormalForce {
    double fn; // after the clamp policy, dyn
    double dn; // normal dissipation rate (F_n - F_el) xi_dot, erg/s (ledger only)
    double el; // stored elastic energy, erg (ledger only)
};

/// Loads of one contact: force on i (j gets -f), the torque terms the kernel subtracts from
/// tau_i and tau_j, and the tangential ledger term (power of the tangential force and of the
/// rolling torque, <= 0).
struct Loads {
    double fx, fy, ti, tj, pt;
};

template <class Normal, class Damping, class Clamp, class TangentialChoice, class Rolling>
struct ContactLaw {
    using normal_part = Normal;
    using damping = Damping;
    using clamp = Clamp;
    using tangential_choice = TangentialChoice;
    using tangential = typename TangentialChoice::tangential;
    using torques = typename TangentialChoice::torques;
    using rolling = Rolling;
    /// Per-contact state of the tangential part (`s`, carried from step to step) with its
    /// per-contact constants (`c`, from the part's recipe when the contact enters the lists); the
    /// contact history keeps both as records of doubles. An empty part State: no history.
    /// Empty members take no room: a law without history has a one-byte State, as its part's
    /// own (the kernel's block of contacts keeps its layout, engine/run/forces.hpp).
    struct State {
        [[no_unique_address]] typename tangential::State s;
        [[no_unique_address]] typename tangential::Coeffs c;
    };
    static constexpr bool has_history = !std::is_empty_v<typename tangential::State>;
    static_assert(has_history || sizeof(State) == 1, "a law without history has an empty State");
    /// Doubles per history slot of the part's State and of its constants.
    template <class T>
    static constexpr unsigned width() {
        static_assert(std::is_trivially_copyable_v<T>);
        static_assert(std::is_empty_v<T> || sizeof(T) % sizeof(double) == 0,
                      "a history record is made of doubles");
        return std::is_empty_v<T> ? 1u : static_cast<unsigned>(sizeof(T) / sizeof(double));
    }
    static constexpr unsigned kStateWidth = width<typename tangential::State>();
    static constexpr unsigned kCoeffWidth = width<typename tangential::Coeffs>();

    /// What the contact history stores for this law (`part`: the tangential choice's index in
    /// the registry's TangentialChoices, given by the registry).
    static HistoryLayout history_layout(int part) {
        if constexpr (has_history) return {true, part, kStateWidth, kCoeffWidth};
        return {};
    }
    /// Slot k of history column H (state, coeffs: double records of the widths above); for a
    /// law without history these compile to nothing.
    template <class H>
    static State load(const H& h, std::size_t k) {
        State st{};
        if constexpr (has_history) {
            std::memcpy(&st.s, h.state.data() + k * kStateWidth, sizeof st.s);
            if constexpr (!std::is_empty_v<typename tangential::Coeffs>)
                std::memcpy(&st.c, h.coeffs.data() + k * kCoeffWidth, sizeof st.c);
        }
        return st;
    }
    template <class H>
    static void store(H& h, std::size_t k, const State& st) {
        if constexpr (has_history)
            std::memcpy(h.state.data() + k * kStateWidth, &st.s, sizeof st.s);
    }
    /// The contact ended (or never was): its State back to zeros.
    template <class H>
    static void reset(H& h, std::size_t k) {
        if constexpr (has_history) {
            const typename tangential::State zero{};
            std::memcpy(h.state.data() + k * kStateWidth, &zero, sizeof zero);
        }
    }
    /// Energy stored in the contact's tangential part (the ledger's spring term).
    static double spring_energy(const State& st) {
        if constexpr (stores_energy_v) return tangential::energy(st.s, st.c);
        return 0.0;
    }
    static constexpr bool needs_rotation = tangential::enabled || Rolling::enabled;
    /// Whether tangential() reads the relative rotation and the rolling radius.
    static constexpr bool rolls = Rolling::enabled;
    static constexpr bool stores_energy = tangential::stores_energy;
    static constexpr bool stores_energy_v = stores_energy;
    /// Whether the tangential part reads the overlap (its stiffness grows with the contact).
    static constexpr bool reads_overlap = tangential::reads_overlap;

    /// Scene-wide constants of one contact class (grain-grain, or any grain-wall contact).
    struct Consts {
        double mu; // Coulomb coefficient
        [[no_unique_address]] typename Rolling::Consts roll;
    };
    template <class Parts>
    static Consts consts(double mu, const Parts& parts, bool wall) {
        return {mu, Rolling::consts(parts, wall)};
    }

    /// "hertz+viscoelastic+clamp0+haff_werner": the non-empty part names joined by '+', the
    /// clamp named only with damping, the torque convention as a suffix of the tangential part.
    static std::string name() {
        std::string s = Normal::name;
        auto add = [&](const std::string& part) {
            if (!part.empty()) s += "+" + part;
        };
        add(Damping::name);
        if (Damping::enabled) add(Clamp::name);
        if (tangential::enabled) add(std::string(tangential::name) + torques::suffix);
        add(Rolling::name);
        return s;
    }

    /// Normal force magnitude along n (on i), after the clamp policy.
    static double normal_force(const PairCoeffs& c, double xi, double sqrt_xi, double xi_dot) {
        double fn = Normal::force(c.k_r, xi, sqrt_xi);
        if constexpr (Damping::enabled) fn += Damping::force(c.g_r, sqrt_xi, xi_dot);
        return Clamp::apply(fn);
    }

    /// The normal part of one contact at overlap xi > 0 closing at xi_dot.
    template <bool Ledger>
    static NormalForce normal(const PairCoeffs& c, double xi, double xi_dot) {
        const double sxi = std::sqrt(xi);
        NormalForce r{0.0, 0.0, 0.0};
        r.fn = normal_force(c, xi, sxi, xi_dot);
        if constexpr (Ledger) {
            const double fel = Normal::force(c.k_r, xi, sxi);
            r.dn = (r.fn - fel) * xi_dot;
            r.el = Normal::energy(c.k_r, xi, sxi);
        }
        return r;
    }

    /// Loads of one contact with normal n (from j to i) and normal force fn: relative velocity
    /// (dvx, dvy) = v_i - v_j, spin = omega_i R_i + omega_j R_j (omega_j = 0 at walls), lever
    /// arms ri, rj, and (read when `rolls`) the relative rotation w_rel = omega_i - omega_j and
    /// the rolling radius r_roll; xi the overlap (read when `reads_overlap`). h: the time a
    /// history advances.
    template <bool Ledger>
    static Loads tangential_loads(const Consts& k, double gs_m, double nx, double ny, double fn,
                                  double dvx, double dvy, double spin, double ri, double rj,
                                  double w_rel, double r_roll, double xi, double h, State& st) {
        Loads r{fn * nx, fn * ny, 0.0, 0.0, 0.0};
        if constexpr (tangential::enabled) {
            // Slip of i relative to j along t = z x n = (-ny, nx) (§1.4).
            const double g_t = -dvx * ny + dvy * nx - spin;
            const double ft = tangential::force(gs_m, k.mu, fn, g_t, xi, h, st.s, st.c);
            r.fx -= ft * ny;
            r.fy += ft * nx;
            r.ti = torques::on_i(ft * ri);
            r.tj = ft * rj;
            if constexpr (Ledger) r.pt = ft * g_t;
        }
        if constexpr (Rolling::enabled) {
            const double m = Rolling::torque(k.roll, r_roll, fn, w_rel); // on i; -m on j
            r.ti -= m;
            r.tj += m;
            if constexpr (Ledger) r.pt += m * w_rel;
        }
        return r;
    }
};

} // namespace gs::engine::contact
