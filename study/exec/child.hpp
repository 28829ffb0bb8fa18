// One run in a forked child process, so that a crash (signal, abort, exception) loses only that
// run. The child reports progress and its error message through a pipe, writes its output and
// HDF5 messages to runs/<id>/run.log, and dies with its parent (PR_SET_PDEATHSIG). Also: the
// SIGINT/SIGTERM/SIGHUP handling shared by the executors.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "study/exec/store.hpp"
#include "study/sweep/sweep.hpp"

namespace gs::study {

using Provenance = std::vector<std::pair<std::string, std::string>>;

/// How a run ended, as the runner records it.
struct Outcome {
    RunState state = RunState::pending; // done, failed, or pending when interrupted
    double wall_seconds = 0;
    std::string error;
};

/// Provenance pairs written into a run file: `common` (sweep, sweep_file, master_seed, executor,
/// rank, shard) followed by run_id, replica and parameters.
Provenance run_provenance(const RunSpec& run, const Provenance& common);

class ChildRun {
  public:
    /// Forks; the child runs `run` into dir.run_file(run.id) and _exit()s: 0 complete, 1 run
    /// failure (RunError), 2 bad input, 3 other exception. The child closes `close_fds` first.
    ChildRun(const RunSpec& run, const ResultsDir& dir, const Provenance& common,
             const std::vector<int>& close_fds);
    ChildRun(ChildRun&& o) noexcept;
    ChildRun& operator=(ChildRun&&) = delete;
    ChildRun(const ChildRun&) = delete;
    ChildRun& operator=(const ChildRun&) = delete;
    ~ChildRun();

    /// Read end of the child's pipe (poll it for POLLIN/POLLHUP).
    int fd() const { return fd_; }
    pid_t pid() const { return pid_; }
    const RunSpec& run() const { return *run_; }
    /// Reads what the child sent; false once the child closed its end (it is exiting).
    bool pump();
    /// Fraction of the run's cycles done (0 while settling).
    double fraction() const { return fraction_; }
    double elapsed() const;
    /// SIGKILL; the outcome of wait() is then "interrupted" (pending), not a failure.
    void kill();
    /// Waits for the child and classifies its end; removes the run's partial files
    /// (ResultsDir::partial_files). Call once.
    Outcome wait(const ResultsDir& dir);

  private:
    const RunSpec* run_;
    pid_t pid_ = -1;
    int fd_ = -1;
    bool killed_ = false;
    std::string buf_, error_;
    double fraction_ = 0;
    std::chrono::steady_clock::time_point start_;
};

/// Catches SIGINT, SIGTERM and SIGHUP while alive: the executors poll interrupted() (or the fd()
/// of its self-pipe) and stop cleanly; the previous handlers are restored on destruction.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    static bool interrupted();
    /// The signal received (0 if none).
    static int signal_number();
    /// Read end of the self-pipe: readable once a signal arrived.
    static int fd();
};

/// Exit status for an interrupted invocation: 128 + signal (130 for SIGINT, 143 for SIGTERM).
int interrupted_exit_code();

} // namespace gs::study
