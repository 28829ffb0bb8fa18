// Stability guard: the region a grain must stay in and, when the time loop stops on a trip
// (an overlap beyond its pair's limit, a non-finite or lost grain), the diagnosis thrown as a
// RunError: the offending contact or grain, whether it is resolved in time, a suggested dt.
#pragma once

#include "engine/state/system.hpp"

namespace gs::engine {

/// Region a grain centre must stay in (container frame); outside means the grain is lost.
struct GuardLimits {
    double x_min = -1e300, x_max = 1e300, y_min = -1e300, y_max = 1e300;
    /// For the diagnosis: the largest damping rate a grain sees (1/s, damping_rate in setup.hpp)
    /// and the integrator's damping limit on lambda dt; a step beyond limit / rate is unstable.
    double damping_rate = 0, damping_limit = 0;
    /// Top of the particle-lined side walls (cm): a grain leaving the box below it went through
    /// the lining.
    double wall_top = 1e300;
};

/// What stopped the time loop.
enum class GuardCause {
    overlap, // the kernel set System::overlap_flag
    lost,    // a grain non-finite or outside GuardLimits at a neighbour-list rebuild
};

/// Throws RunError with the diagnosis of the state the loop stopped in.
[[noreturn]] void diagnose_trip(const System& sys, const GuardLimits& limits,
                                const char* integrator, GuardCause cause);

} // namespace gs::engine
