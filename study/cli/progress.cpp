// Progress display (see progress.hpp).
#include "study/cli/progress.hpp"

#include "study/exec/monitor.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace gs {

Progress::Progress(bool enabled)
    : enabled_(enabled)
    , tty_(isatty(STDERR_FILENO) == 1) {}

void Progress::update(const engine::RunProgress& p) {
    if (!enabled_) return;
    const bool settle = std::string(p.phase) == "settle";
    if (settle) {
        std::fprintf(stderr, "settled in %.3f s of simulated time (%ld steps, %.1f s wall)\n",
                     p.sim_time, p.steps, p.wall_seconds);
        shake_steps0_ = p.steps;
        shake_wall0_ = p.wall_seconds;
        return;
    }
    const double wall = p.wall_seconds - shake_wall0_;
    const double rate = wall > 0 ? static_cast<double>(p.steps - shake_steps0_) / wall : 0;
    const double frac = p.cycles > 0 ? static_cast<double>(p.cycle) / p.cycles : 1.0;
    const double eta = frac > 0 ? wall * (1 - frac) / frac : NAN;
    if (tty_) {
        const int width = 30, fill = static_cast<int>(std::lround(frac * width));
        std::string bar(static_cast<std::size_t>(fill), '#');
        bar.resize(width, '.');
        std::fprintf(stderr, "\r[%s] cycle %ld/%ld  %.0f steps/s  ETA %s ", bar.c_str(), p.cycle,
                     p.cycles, rate, study::format_clock(eta).c_str());
        std::fflush(stderr);
        drawn_ = true;
    } else if (p.wall_seconds - last_print_ >= 10.0 || p.cycle == p.cycles) {
        std::fprintf(stderr, "cycle %ld/%ld (%.0f%%), %.0f steps/s, elapsed %s, ETA %s\n", p.cycle,
                     p.cycles, 100 * frac, rate, study::format_clock(p.wall_seconds).c_str(),
                     study::format_clock(eta).c_str());
        last_print_ = p.wall_seconds;
    }
}

void Progress::finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
}

} // namespace gs
