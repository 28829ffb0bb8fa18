// The per-law time loop, kept out of engine.cpp so that its instantiations (every law of the
// registry x both integrators x ledger on/off) can be compiled in parallel: engine.cpp calls
// LawLoop<Law>'s members through the law variant and sees only their declarations; the units
// engine/run/law_unit_<u>.cpp each define them and explicitly instantiate LawLoop for the laws
// whose index in contact::AnyLaw is u modulo kLawUnits. Adding a part to the registry needs no
// change here (up to kLawCapacity laws).
#pragma once

#include <cmath>
#include <cstddef>
#include <variant>

#include "engine/integrate/gear6.hpp"
#include "engine/integrate/verlet.hpp"
#include "engine/observe/guard.hpp"
#include "engine/state/system.hpp"

namespace gs::engine {

using AnyIntegrator = std::variant<Verlet, Gear6>;

/// Everything of the engine that depends on the contact law at compile time.
template <class Law>
struct LawLoop {
    /// Integrator start-up from the current state (one force evaluation; springs stay put).
    static void init(System& s, AnyIntegrator& integ);
    /// Advance n steps; true when the guard tripped (NaN, lost grain, excessive overlap).
    static bool advance(System& s, const GuardLimits& lim, AnyIntegrator& integ, bool ledger,
                        long n);
    /// Forces and ledger rates at the current state, walls placed (ledger reset).
    static void probe(System& s);
};

/// The number of law units (engine/run/law_unit_<u>.cpp, u = 0 .. kLawUnits - 1).
inline constexpr std::size_t kLawUnits = 4;
/// The units instantiate law indices u, u + kLawUnits, ... below this bound.
inline constexpr std::size_t kLawCapacity = 64;

} // namespace gs::engine
