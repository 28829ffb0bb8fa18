// Particle-frame observer: grain positions, velocities and spins in the container frame at
// chosen steps (output.snapshot_every cycles, and the final state) for /particles/grains.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/state/system.hpp"

namespace gs::engine {

struct Frames {
    std::vector<double> xy, v; // [frame][grain][2], cm and cm/s
    std::vector<double> omega; // [frame][grain], rad/s
    std::vector<double> time;  // [frame], s
    std::vector<std::int64_t> step;
    /// Appends the current state (time from the drive start).
    void add(const System& s);
    std::size_t count() const { return time.size(); }
};

} // namespace gs::engine
