// System: the mutable state of one simulation (particles, neighbour lists, drive, clock) and the
// scene-wide constants the force kernel needs. Built from a Scene by engine/run/setup.hpp or by
// hand (the two-body collisions of `study collide`, tests). Plain data, below the integrators,
// observers and writers that read it; the time loop is in engine/run/engine.hpp.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>

#include "engine/core/particles.hpp"
#include "engine/neighbor/pair_list.hpp"

namespace gs::engine {

/// Container motion x_box(t) = A sin(omega (t - t0)) for t >= t0 (docs/model.md §1.1); at rest
/// before t0 (settling).
struct Drive {
    double amplitude = 0; // cm
    double omega = 0;     // rad/s
    double t0 = 0;        // s, start of the drive (phase 0)
    bool on = false;
    double x(double t) const { return on ? amplitude * std::sin(omega * (t - t0)) : 0.0; }
    double v(double t) const { return on ? amplitude * omega * std::cos(omega * (t - t0)) : 0.0; }
};

/// Instantaneous ledger rates from the last force evaluation (only filled by ledger kernels).
struct LedgerRates {
    double wall_power = 0;      // erg/s, power fed in by the walls
    double diss_normal = 0;     // erg/s, >= 0
    double diss_tangential = 0; // erg/s, >= 0
    double elastic = 0;         // erg, energy stored in the contacts (normal, Hertz)
    double spring = 0;          // erg, energy stored in the tangential springs (Cundall-Strack)
};

/// Accumulated energy terms since the ledger was reset (trapezoidal integration of the rates).
struct LedgerTotals {
    double wall_work = 0, diss_normal = 0, diss_tangential = 0;
    double e0 = 0; // mechanical energy when the ledger was reset
};

struct System {
    Particles p;
    NeighborList nl;
    Drive drive;
    contact::RecipeBox recipe;     // engine/contact/recipe.hpp
    double mu = 0;                 // Coulomb coefficient
    std::optional<double> mu_wall; // at grain-wall contacts; empty: mu
    double gravity = 0;            // cm/s^2, -y
    double dt = 1e-5;              // s
    long step = 0;                 // steps since t = 0
    double t_offset = 0;           // s, time at step 0

    LedgerRates rates;
    LedgerTotals ledger;
    bool overlap_flag = false; // set by the kernel when some xi exceeds its pair's xi_lim

    double time() const { return t_offset + static_cast<double>(step) * dt; }

    /// Put the wall particles where the drive has the container at time t.
    void place_walls(double t) {
        const double xb = drive.x(t), vb = drive.v(t);
        const std::size_t ng = static_cast<std::size_t>(p.ng);
        for (std::size_t k = 0; k < p.wall_x0.size(); ++k) {
            p.x[ng + k] = p.wall_x0[k] + xb;
            p.vx[ng + k] = vb;
        }
    }
};

/// Mechanical energy parts of the grains (erg).
struct EnergyParts {
    double kin_trans = 0, kin_rot = 0, potential = 0;
};
EnergyParts energy_parts(const System& s);

/// Kinetic + rotational + potential energy of the grains and the energy stored in the contacts
/// (elastic and springs, from the last force evaluation's rates), erg.
double mechanical_energy(const System& s);

/// The ledger's closure residual E_now - (E0 + W_wall - D_n - D_t), erg.
double ledger_residual(const System& s);

} // namespace gs::engine
