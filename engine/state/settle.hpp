// What settling reports (engine/run/setup.hpp settles; engine/io/run_file.hpp records it).
#pragma once

namespace gs::engine {

/// Settling result (for provenance and the progress line).
struct SettleInfo {
    double time = 0;      // s of simulated settling
    double max_speed = 0; // cm/s at the end
    long steps = 0;
};

} // namespace gs::engine
