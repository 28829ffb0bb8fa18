// Progress of a study on stderr: on a terminal one redrawn line (a bar over the runs in scope,
// done / failed / running with each running run's progress, ETA from the runs finished so far);
// otherwise one plain line per finished run and a status line every minute (logs, batch jobs).
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <string>

#include "study/exec/child.hpp"

namespace gs::study {

class Monitor {
  public:
    /// `total` runs in scope, of which `done` and `failed` are already so; `workers` run at once.
    Monitor(bool enabled, std::size_t total, std::size_t done, std::size_t failed, int workers);
    void started(const RunSpec& run);
    void progress(std::size_t index, double fraction);
    /// A run ended; `computed` is false for one found done or failed by another runner.
    void finished(const RunSpec& run, const Outcome& o, bool computed);
    /// A started run that turned out to be held by another runner.
    void cancelled(std::size_t index) { running_.erase(index); }
    /// A run lost with its worker (an MPI rank that died): one line saying why.
    void lost(const RunSpec& run, const std::string& why);
    /// Redraws (at most 5 times a second) or prints the periodic line.
    void tick();
    /// Clears the bar line.
    void finish();
    /// Estimated seconds to go (NaN when unknown).
    double eta() const;

  private:
    void draw();
    double now() const;

    bool enabled_, tty_;
    std::size_t total_, done_, failed_, lost_ = 0;
    int workers_;
    std::size_t computed_ = 0;
    double computed_wall_ = 0;
    struct Running {
        double start;
        double fraction;
    };
    std::map<std::size_t, Running> running_;
    std::chrono::steady_clock::time_point t0_;
    double last_draw_ = -1e9, last_line_ = 0;
    bool drawn_ = false;
};

/// "mm:ss" or "h:mm:ss"; "--:--" when unknown.
std::string format_clock(double seconds);

} // namespace gs::study
