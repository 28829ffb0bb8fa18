// One `study run` of a sweep, shared by the executors: preparation (load, expand, shard, check the
// output folder), claiming runs, recording outcomes, index.csv, progress and the final summary.
// The executors (local.hpp, mpi.hpp) only decide who runs what, and when.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "study/exec/child.hpp"
#include "study/exec/monitor.hpp"
#include "study/exec/refine_rounds.hpp"
#include "study/exec/store.hpp"
#include "study/sweep/sweep.hpp"

namespace gs::study {

/// What the command line asked for.
struct RunRequest {
    std::string input; // sweep file (already looked up under studies/)
    std::string out;   // --out, or "" for the sweep's output
    int jobs = 0;      // --jobs; 0: one per core
    int shard_k = 0;   // --shard K/N
    int shard_n = 1;   //
    bool retry_failed = false;
    bool quiet = false;
    double mpi_timeout = 60; // --mpi-timeout: seconds of silence after which an MPI rank is dead
};

/// Parses "K/N" with 0 <= K < N; throws InputError naming --shard.
void parse_shard(const std::string& text, int& k, int& n);

/// Number of CPUs this process may run on.
int available_cores();

struct Prepared {
    Sweep sweep;
    std::vector<RunSpec> runs;      // the whole expansion
    std::vector<DesignRow> design;  // its design rows (runs that sample points share: once)
    std::vector<std::size_t> scope; // indices of this shard's runs
    ResultsDir dir{""};
    std::string where; // names the output setting in messages ("--out", "sweep.yaml:5: key ...")
    std::string shard; // "K/N", or "" without --shard
    std::optional<RefineRounds> refine; // a refined sweep: its rounds replayed from the folder
    std::optional<CalibrationReplay> calibrate; // a calibration: its waves replayed from it
};

/// The header's description of the runs: "N runs (P points x R replicas[, T topped up to R'])",
/// or for a calibration "N runs (calibration, W waves so far, R replicas per point and gamma_n)".
std::string runs_text(const Prepared& p);

/// Loads and expands the sweep, selects the shard and checks (read-only) that the output folder
/// is this sweep's or new. A refined sweep's runs are those of its rounds so far, replayed from
/// the folder (refine_rounds.hpp). Throws InputError.
Prepared prepare(const RunRequest& req);

enum class Claimed { run, busy, done, failed };

struct ClaimResult {
    Claimed what = Claimed::busy;
    std::optional<FileLock> lock; // held while the run is computed (Claimed::run)
    RunRecord record;             // for done and failed
};

/// Takes a run's lock and decides: done (complete file) and failed (unless retry_failed and the
/// failure is older than `since`, epoch seconds) are not run; otherwise the stale tmp file is
/// removed, scene.yaml written and the run is ours.
ClaimResult claim_run(const ResultsDir& dir, const RunSpec& run, bool retry_failed, double since);

/// Records a computed run's outcome on disk while its claim is held: failure.yaml written for a
/// failure, removed after a success.
void record_outcome(const ResultsDir& dir, const RunSpec& run, const Outcome& o);

/// Seconds since the epoch.
double epoch_now();

/// Runs still to hand out, shared by the executors: fresh runs in order first, then runs that
/// another runner held when they were tried, each retried one second after its last attempt.
class RunQueue {
  public:
    explicit RunQueue(const std::vector<std::size_t>& todo)
        : fresh_(todo.begin(), todo.end()) {}
    /// The next run that can be tried now, if any.
    std::optional<std::size_t> next();
    /// Another runner holds this run: try it again in a second.
    void retry_later(std::size_t index);
    /// Hand this run out again first (its worker stopped before running it).
    void put_back(std::size_t index) { fresh_.push_front(index); }
    bool empty() const { return fresh_.empty() && held_.empty(); }

  private:
    std::deque<std::size_t> fresh_;
    std::deque<std::pair<std::size_t, double>> held_; // index, steady-clock time to retry
};

class Session {
  public:
    Session(Prepared& p, const RunRequest& req, std::string executor, int workers);

    /// Adopts the output folder (InputError if it is another sweep's), removes stale tmp files,
    /// reads every run's state, writes index.csv and starts the progress display. Returns the runs
    /// of the scope to compute, in order.
    std::vector<std::size_t> begin();

    void started(std::size_t index);
    void progress(std::size_t index, double fraction);
    /// A run of the scope ended (how: run = computed here; done/failed = found so; busy = held by
    /// another runner after all, so it goes back to waiting).
    void finished(std::size_t index, Claimed how, const Outcome& o);
    /// A run handed out to a worker that died (an MPI rank): not done here, and not a failure on
    /// disk, so the next `study run` computes it; index.csv and the summary give `why`.
    void lost(std::size_t index, const std::string& why);
    /// Redraws progress; rewrites index.csv if it changed and 2 s have passed.
    void tick();
    /// Final index.csv and summary on stdout; the exit status (0, 1, or 128 + signal).
    int end(bool interrupted);

    /// Provenance pairs common to all runs of this process (rank: the MPI rank, 0 locally).
    Provenance common(int rank) const;
    bool retry_failed() const { return req_.retry_failed; }
    double since() const { return since_; }
    const Prepared& prepared() const { return p_; }

  private:
    void write_index(bool force);

    Prepared& p_;
    RunRequest req_;
    std::string executor_;
    int workers_;
    double since_;
    std::vector<RunRecord> records_;
    std::vector<bool> in_scope_;
    std::vector<bool> busy_;        // running in this invocation
    std::vector<std::string> lost_; // why a run was lost in this invocation ("" if it was not)
    std::unique_ptr<Monitor> monitor_;
    std::size_t cached_done_ = 0, cached_failed_ = 0, computed_done_ = 0, computed_failed_ = 0,
                found_done_ = 0, found_failed_ = 0;
    bool index_dirty_ = false;
    double last_index_ = 0;
    std::chrono::steady_clock::time_point t0_;
};

} // namespace gs::study
