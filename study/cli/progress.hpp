// Progress display for one run: a redrawn bar (cycles, steps/s, ETA) on a terminal, plain
// periodic lines otherwise (logs, CI). Called at cycle ends only.
#pragma once

#include "engine/run/simulation.hpp"

namespace gs {

class Progress {
  public:
    explicit Progress(bool enabled);
    void update(const engine::RunProgress& p);
    void finish();

  private:
    bool enabled_, tty_;
    double last_print_ = -1e9;
    bool drawn_ = false;
    long shake_steps0_ = -1;
    double shake_wall0_ = 0;
};

} // namespace gs
