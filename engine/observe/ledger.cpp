// Energy-ledger rows and the energy guard (see ledger.hpp).
#include "engine/observe/ledger.hpp"

#include <cmath>
#include <cstdio>

#include "engine/core/errors.hpp"

namespace gs::engine {

void EnergySeries::add(const System& s) {
    const EnergyParts p = energy_parts(s);
    time.push_back(s.time() - s.drive.t0);
    kin_t.push_back(p.kin_trans);
    kin_r.push_back(p.kin_rot);
    pot.push_back(p.potential);
    el.push_back(s.rates.elastic + s.rates.spring);
    work.push_back(s.ledger.wall_work);
    dn.push_back(s.ledger.diss_normal);
    dt_.push_back(s.ledger.diss_tangential);
    res.push_back(ledger_residual(s));
}

void check_energy(const System& s, const EnergyGuard& g, long cycle) {
    const double work = std::abs(s.ledger.wall_work);
    const double rel = std::abs(ledger_residual(s)) / work;
    if (work > 0 && !(rel <= g.max_residual)) {
        char buf[640];
        std::snprintf(buf, sizeof buf,
                      "energy guard stopped the run after cycle %ld (t = %.6f s, dt = %.3g s): "
                      "the energy ledger's residual is %.3g of the wall work, above "
                      "guard.max_ledger_residual = %.3g: the integration does not conserve "
                      "energy. %s damping-stability limit is lambda dt < %.3g; this scene's "
                      "largest damping rate lambda = %.3g /s gives lambda dt = %.3g; lower dt or "
                      "use dt: auto",
                      cycle, s.time(), s.dt, rel, g.max_residual, g.gear6 ? "Gear-6's" : "Verlet's",
                      g.damping_limit, g.damping_rate, g.damping_rate * s.dt);
        throw RunError(buf);
    }
}

} // namespace gs::engine
