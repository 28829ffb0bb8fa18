// Energy sums over a System (see system.hpp).
#include "engine/state/system.hpp"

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

double mechanical_energy(const System& s) {
    const EnergyParts e = energy_parts(s);
    return e.kin_trans + e.kin_rot + e.potential + s.rates.elastic + s.rates.spring;
}

double ledger_residual(const System& s) {
    const LedgerTotals& l = s.ledger;
    return mechanical_energy(s) - (l.e0 + l.wall_work - l.diss_normal - l.diss_tangential);
}

} // namespace gs::engine
