// Definitions of LawLoop (engine/run/law_loop.hpp), included only by the law units
// engine/run/law_unit_<u>.cpp, each of which instantiates them for its share of the laws.
#pragma once

#include <tuple>
#include <type_traits>

#include "engine/contact/registry.hpp"
#include "engine/run/forces.hpp"
#include "engine/run/law_loop.hpp"

namespace gs::engine {

namespace detail {

template <class Law, class Integ, bool Ledger>
bool run_loop(System& s, const GuardLimits& lim, Integ& integ, long n) {
    bool lost = false;
    auto forces = [&](double t) {
        const double xb = s.drive.x(t);
        if (s.nl.rebuild_due(s.p, xb)) { // the integrators test it in their position pass
            // Guard, at every rebuild (at the latest after a skin/2 displacement): finite and
            // inside the box. The negated comparisons catch NaN.
            const Particles& p = s.p;
            for (Index i = 0; i < p.ng; ++i) {
                const auto u = static_cast<std::size_t>(i);
                const double xc = p.x[u] - xb;
                lost |= !(xc >= lim.x_min && xc <= lim.x_max && p.y[u] >= lim.y_min &&
                          p.y[u] <= lim.y_max && std::isfinite(p.vx[u]) && std::isfinite(p.vy[u]));
            }
            s.nl.build(s.p, xb);
        }
        compute_forces<Law, Ledger>(s, t);
    };
    LedgerRates prev = s.rates;
    auto after_step = [&] {
        if constexpr (Ledger) {
            const double h = 0.5 * s.dt;
            s.ledger.wall_work += h * (prev.wall_power + s.rates.wall_power);
            s.ledger.diss_normal += h * (prev.diss_normal + s.rates.diss_normal);
            s.ledger.diss_tangential += h * (prev.diss_tangential + s.rates.diss_tangential);
            // Tangential springs: of the work done against the tangential forces, the part now
            // stored in the springs is not dissipated (D_t = W_t - (E_s - E_s0)).
            if constexpr (Law::stores_energy)
                s.ledger.diss_tangential -= s.rates.spring - prev.spring;
            prev = s.rates;
        }
        return !(lost || s.overlap_flag);
    };
    integ.template run<Law::needs_rotation>(s, forces, n, after_step);
    return lost || s.overlap_flag;
}

} // namespace detail

template <class Law>
void LawLoop<Law>::init(System& s, AnyIntegrator& integ) {
    std::visit(
        [&](auto& g) {
            auto forces = [&](double t) {
                const double xb = s.drive.x(t);
                s.nl.build(s.p, xb);
                compute_forces<Law, true, false>(s, t); // start-up: the springs stay put
            };
            g.template init<Law::needs_rotation>(s, forces);
        },
        integ);
}

template <class Law>
bool LawLoop<Law>::advance(System& s, const GuardLimits& lim, AnyIntegrator& integ, bool ledger,
                           long n) {
    return std::visit(
        [&](auto& g) {
            using Integ = std::decay_t<decltype(g)>;
            return ledger ? detail::run_loop<Law, Integ, true>(s, lim, g, n)
                          : detail::run_loop<Law, Integ, false>(s, lim, g, n);
        },
        integ);
}

template <class Law>
void LawLoop<Law>::probe(System& s) {
    const double t = s.time();
    s.place_walls(t);
    s.nl.build(s.p, s.drive.x(t));
    compute_forces<Law, true, false>(s, t);
}

namespace detail {

/// Beyond the registry's laws: a type whose LawLoop has no members to instantiate.
template <std::size_t I>
struct NoLaw {};
template <std::size_t I>
using LawAt = typename std::conditional_t<(I < contact::law_count),
                                          std::variant_alternative<I, contact::AnyLaw::Variant>,
                                          std::type_identity<NoLaw<I>>>::type;

} // namespace detail

template <std::size_t I>
struct LawLoop<detail::NoLaw<I>> {};

static_assert(contact::law_count <= kLawCapacity,
              "more laws than the law units instantiate: raise kLawCapacity and the list in "
              "GS_LAW_UNIT");

} // namespace gs::engine

#define GS_LAW_UNIT_ONE(U, K) template struct LawLoop<detail::LawAt<(U) + (K)*kLawUnits>>;
#define GS_LAW_UNIT_FOUR(U, K)                                                                     \
    GS_LAW_UNIT_ONE(U, K)                                                                          \
    GS_LAW_UNIT_ONE(U, K + 1) GS_LAW_UNIT_ONE(U, K + 2) GS_LAW_UNIT_ONE(U, K + 3)
/// Explicit instantiations of LawLoop for the laws u, u + kLawUnits, ... (16 per unit).
#define GS_LAW_UNIT(U)                                                                             \
    static_assert(16 * kLawUnits == kLawCapacity);                                                 \
    GS_LAW_UNIT_FOUR(U, 0) GS_LAW_UNIT_FOUR(U, 4) GS_LAW_UNIT_FOUR(U, 8) GS_LAW_UNIT_FOUR(U, 12)
