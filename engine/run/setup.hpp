// From a Scene to a ready Engine (docs/model.md §1): time step (fixed or `auto`), wall particles,
// grains on a loose lattice with seeded radii, neighbour geometry, guard limits; and settling
// under gravity until the grains are at rest.
#pragma once

#include "engine/run/engine.hpp"
#include "engine/scene/scene.hpp"
#include "engine/state/settle.hpp"

namespace gs::engine {

/// Thickness (cm) of the disc mass model: (4/3) <R^3>/<R^2> over the grains' radius
/// distribution, so that discs and spheres have the same mean mass.
double disc_thickness(const GrainSpec& g);

/// Mass (g) of a grain (or nominal mass of a wall particle) of radius r under the scene's mass
/// model: sphere rho 4/3 pi r^3, or disc rho pi r^2 disc_thickness(g).
double grain_mass(const GrainSpec& g, double r);

/// Shortest elastic Hertz contact time among the scene's contact types (smallest grain pair,
/// smallest grain on the smallest wall particle) at the drive's peak velocity 2 pi f A (at least
/// 10 cm/s), in seconds.
double shortest_contact_time(const Scene& s);

/// Cundall-Strack scenes: the shortest half-period pi/Omega of a stuck tangential spring,
/// Omega^2 = k_t (1/m_i + 1/m_j + R_i^2/I_i + R_j^2/I_j), among the smallest grain pair, the
/// smallest grain on the smallest wall particle and (with flat walls) on a flat wall, in
/// seconds; HUGE_VAL for other laws.
double shortest_tangential_half_period(const Scene& s);

/// Largest velocity-damping rate a grain can see (1/s): z = 4 simultaneous contacts, each
/// relaxing its slip at (1 + 1/kappa) gamma (Haff-Werner viscous branch with gamma_s, or the
/// Cundall-Strack dashpot with gamma_t; kappa = I/(m R^2); the same for any pair of free
/// spheres) and its normal velocity at gamma_n sqrt(R_eff xi) / m_eff (smallest grain pair at its
/// Hertz overlap for the drive speed); the larger of the grain and wall values of each gamma.
double damping_rate(const Scene& s);

/// Stability limit of each integrator for a pure velocity damping x'' = -lambda x': the step
/// is stable for lambda dt below it (measured on the schemes as implemented; tests/physics).
/// Gear-6's interval is small: with many sticking Haff-Werner contacts it, not the contact
/// time, limits dt.
inline constexpr double kGearDampingLimit = 0.163;
inline constexpr double kVerletDampingLimit = 1.0;

/// The time step a scene runs with. `auto`: the smaller of dt_fraction * min(shortest_contact_time,
/// shortest_tangential_half_period) and the integrator's damping limit / damping_rate, rounded down
/// so that a snapshot interval 1/(f * snapshots_per_cycle) is a whole number of steps.
double resolved_dt(const Scene& s);

/// Steps between drive phases t0 + k T/m (T = 1/f, m = snapshots_per_cycle) and per cycle.
struct Timing {
    double dt;
    double period;        // s
    long steps_per_cycle; // round(T/dt)
};
Timing resolve_timing(const Scene& s);

/// Engine with walls and grains placed (not yet settled), configured with the scene's law,
/// integrator and ledger choice. Grains start on a hexagonal lattice of spacing 2.07 R_max (or
/// (2 - grains.start_overlap) R_max, neighbours overlapping) above
/// the floor, at rest; radii U[min, max] from Rng(seed).
Engine build_engine(const Scene& s);

/// Gravity only, no drive, normal damping schedule.settle.gamma_n: advance until the largest
/// grain speed is below v_rest, checked every check_interval once the free-fall time of the
/// highest grain has passed. Throws RunError if not at rest by max_time. Afterwards the
/// scene's own law is configured, the integrator restarted, and the drive starts at phase 0.
SettleInfo settle_and_start_drive(Engine& e, const Scene& s);
/// For a resume from a checkpoint (engine/io/checkpoint.hpp): on an engine from build_engine,
/// the configuration settle_and_start_drive leaves (the scene's law, neighbour recipe, guard
/// figures, ledger switch) without settling, starting the drive or initialising the integrator;
/// Engine::checkpoint_state then restores the state.
void configure_for_resume(Engine& e, const Scene& s);
/// As above, with the settling figures in info as they stand at every check, so that a run
/// stopped while settling (RunError) still reports how far it got.
void settle_and_start_drive(Engine& e, const Scene& s, SettleInfo& info);

} // namespace gs::engine
