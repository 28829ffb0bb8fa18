// Engine time loop: the single place where law, integrator and ledger are visited (all
// instantiations of the kernel live in this translation unit); the guard's checks in the loop.
#include "engine/run/engine.hpp"

#include <cmath>

#include "engine/run/forces.hpp"

namespace gs::engine {

EnergyParts energy_parts(const System& s) {
    EnergyParts e;
    const Particles& p = s.p;
    for (Index i = 0; i < p.ng; ++i) {
        const auto u = static_cast<std::size_t>(i);
        e.kin_trans += 0.5 * p.mass[u] * (p.vx[u] * p.vx[u] + p.vy[u] * p.vy[u]);
        if (p.inv_inertia[u] > 0) e.kin_rot += 0.5 * p.omega[u] * p.omega[u] / p.inv_inertia[u];
        e.potential += p.mass[u] * s.gravity * p.y[u];
    }
    return e;
}

void Engine::configure(contact::AnyLaw law, bool gear6, bool ledger) {
    law_ = law;
    sys.nl.set_history(
        std::visit([](const auto& l) { return std::decay_t<decltype(l)>::has_history; }, law_));
    if (gear6)
        integ_.emplace<Gear6>();
    else
        integ_.emplace<Verlet>();
    ledger_ = ledger;
}

bool Engine::rotation() const {
    return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::needs_rotation; },
                      law_);
}

const char* Engine::integrator_name() const {
    return std::visit([](const auto& g) { return std::decay_t<decltype(g)>::name; }, integ_);
}

void Engine::init() {
    std::visit(
        [&](auto& integ, const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            auto forces = [&](double t) {
                const double xb = sys.drive.x(t);
                sys.nl.build(sys.p, xb);
                compute_forces<Law, true, false>(sys, t); // start-up: the springs stay put
            };
            integ.template init<Law::needs_rotation>(sys, forces);
        },
        integ_, law_);
}

template <class Law, class Integ, bool Ledger>
void Engine::run(Integ& integ, long n) {
    System& s = sys;
    const GuardLimits lim = limits;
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
    tripped_ = lost || s.overlap_flag;
}

void Engine::advance(long n) {
    tripped_ = false;
    std::visit(
        [&](auto& integ, const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            using Integ = std::decay_t<decltype(integ)>;
            if (ledger_)
                run<Law, Integ, true>(integ, n);
            else
                run<Law, Integ, false>(integ, n);
        },
        integ_, law_);
    if (tripped_)
        diagnose_trip(sys, limits, integrator_name(),
                      sys.overlap_flag ? GuardCause::overlap : GuardCause::lost);
}

double Engine::mechanical_energy() const {
    const EnergyParts e = energy_parts(sys);
    return e.kin_trans + e.kin_rot + e.potential + sys.rates.elastic + sys.rates.spring;
}

void Engine::reset_ledger() {
    // Probe the rates at the current state (forces are recomputed by the next step anyway).
    std::visit(
        [&](const auto& law) {
            using Law = std::decay_t<decltype(law)>;
            const double t = sys.time();
            sys.place_walls(t);
            sys.nl.build(sys.p, sys.drive.x(t));
            compute_forces<Law, true, false>(sys, t);
        },
        law_);
    sys.ledger = LedgerTotals{};
    sys.ledger.e0 = mechanical_energy();
}

double Engine::ledger_residual() const {
    const LedgerTotals& l = sys.ledger;
    return mechanical_energy() - (l.e0 + l.wall_work - l.diss_normal - l.diss_tangential);
}

std::size_t Engine::state_bytes() const {
    return sys.p.bytes() + sys.nl.bytes() +
           std::visit([](const auto& g) { return g.bytes(); }, integ_);
}

long Engine::count_contacts() const {
    long c = 0;
    const Particles& p = sys.p;
    for (const PairList* L : {&sys.nl.grain_pairs(), &sys.nl.wall_pairs()}) {
        for (std::size_t k = 0; k < L->size(); ++k) {
            const auto i = static_cast<std::size_t>(L->i[k]);
            const auto j = static_cast<std::size_t>(L->j[k]);
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
            c += dx * dx + dy * dy < L->rsum[k] * L->rsum[k];
        }
    }
    return c;
}

} // namespace gs::engine
