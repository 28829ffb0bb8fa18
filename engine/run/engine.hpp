// Engine: a System plus its contact law, integrator and ledger switch, each fixed at set-up;
// advance() visits them once and runs a time loop with no virtual calls or allocation. Guard
// trips (NaN, excessive overlap, lost grain) end the loop and are turned into a RunError with a
// diagnosis and a suggested time step (engine/observe/guard.hpp).
#pragma once

#include <functional>
#include <string>
#include <variant>

#include "engine/contact/law_fwd.hpp"
#include "engine/observe/guard.hpp"
#include "engine/run/law_loop.hpp"
#include "engine/state/system.hpp"

namespace gs::engine {

class Engine {
  public:
    System sys;
    GuardLimits limits;

    /// Choose law, integrator and whether the ledger kernels run. Call init() afterwards.
    void configure(const contact::AnyLaw& law, bool gear6, bool ledger);
    /// Integrator start-up from the current state (one force evaluation).
    void init();
    /// Advance n steps. Throws RunError with a diagnosis if the guard trips.
    void advance(long n);
    /// Switch the ledger kernels on or off (takes effect at the next advance()).
    void set_ledger(bool on) { ledger_ = on; }
    /// Reset the energy ledger at the current state.
    void reset_ledger();
    /// Current closure residual: E_now - (E0 + W_wall - D_n - D_t), erg.
    double ledger_residual() const { return engine::ledger_residual(sys); }
    /// Kinetic + rotational + potential + elastic + springs.
    double mechanical_energy() const { return engine::mechanical_energy(sys); }

    const contact::AnyLaw& law() const { return *law_; }
    std::string law_name() const;
    const char* integrator_name() const;
    bool rotation() const;
    long rebuilds() const { return sys.nl.builds(); }

    /// Number of touching pairs (xi > 0) in the current lists (not used in the time loop).
    long count_contacts() const;
    /// Bytes held by the state the time loop works on: particle columns, neighbour grid and
    /// lists, the integrator's columns.
    std::size_t state_bytes() const;

    /// Checkpoint (engine/io/checkpoint.hpp): visits the mutable state with a(name, member):
    /// particles, drive, clock, ledger sums and rates, neighbour lists and contact history,
    /// the integrator's columns. Law, integrator kind and limits come from the scene (set-up).
    template <class A>
    void checkpoint_state(A& a) {
        Particles& p = sys.p;
        a("p.x", p.x);
        a("p.y", p.y);
        a("p.vx", p.vx);
        a("p.vy", p.vy);
        a("p.omega", p.omega);
        a("p.phi", p.phi);
        a("p.fx", p.fx);
        a("p.fy", p.fy);
        a("p.tau", p.tau);
        a("p.radius", p.radius);
        a("p.mass", p.mass);
        a("p.inv_mass", p.inv_mass);
        a("p.inv_inertia", p.inv_inertia);
        a("p.wall_x0", p.wall_x0);
        a("p.id", p.id);
        a("sys.drive", sys.drive);
        a("sys.dt", sys.dt);
        a("sys.step", sys.step);
        a("sys.t_offset", sys.t_offset);
        a("sys.rates", sys.rates);
        a("sys.ledger", sys.ledger);
        a("sys.overlap_flag", sys.overlap_flag);
        sys.nl.checkpoint_state(a);
        std::visit([&](auto& g) { g.checkpoint_state(a); }, integ_);
        a("engine.tripped", tripped_);
    }

  private:
    contact::LawBox law_; // engine/contact/registry.hpp
    AnyIntegrator integ_;
    bool ledger_ = false;
    bool tripped_ = false;
};

} // namespace gs::engine
