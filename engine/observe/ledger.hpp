// Energy-ledger observer: one row of the ledger's terms per cycle (and one at the drive start)
// for /observables/energy, and the energy guard (scene guard.max_ledger_residual) that stops a
// run whose ledger does not close. The ledger itself is summed in the time loop (engine.cpp).
#pragma once

#include <vector>

#include "engine/state/system.hpp"

namespace gs::engine {

/// Ledger rows, time from the drive start (erg; docs/run-file.md, /observables/energy).
struct EnergySeries {
    std::vector<double> time, kin_t, kin_r, pot, el, work, dn, dt_, res;
    void add(const System& s);
};

/// The energy guard's bound and, for its diagnosis, the integrator's damping-stability limit
/// and the scene's largest damping rate (setup.hpp).
struct EnergyGuard {
    double max_residual = 0; // guard.max_ledger_residual, of the wall work
    bool gear6 = false;
    double damping_limit = 0;
    double damping_rate = 0; // 1/s
};

/// Throws RunError with a diagnosis if the ledger's residual exceeds g.max_residual of the wall
/// work after `cycle` cycles.
void check_energy(const System& s, const EnergyGuard& g, long cycle);

} // namespace gs::engine
