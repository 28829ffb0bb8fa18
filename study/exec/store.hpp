// A sweep's results folder (docs/studies.md, "Results folder"): sweep.yaml, index.csv, .lock
// and runs/<id>/{run.h5, run.failed.h5, failure.yaml, scene.yaml, run.log, .lock}. The state of a
// run is read from disk, so several runners (shards, a second `study run`, MPI ranks) can share one
// folder: a run is claimed by an flock on its own .lock, and index.csv and sweep.yaml are written
// under the folder's .lock, each atomically (tmp + rename).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "study/sweep/sweep.hpp"

namespace gs::study {

enum class RunState { pending, running, done, failed };

/// "pending", "running", "done", "failed".
const char* state_name(RunState s);

struct RunRecord {
    RunState state = RunState::pending;
    double wall_seconds = NAN; // the run's wall time (done: from the run file)
    std::string error;         // failed: the reason
};

/// An exclusive flock on a file (created if missing), released when destroyed. Not inherited
/// usefully across fork: children must not rely on it.
class FileLock {
  public:
    /// Non-blocking; nullopt if another open file holds it.
    static std::optional<FileLock> try_lock(const std::string& path);
    /// Blocks until the lock is free.
    static FileLock lock(const std::string& path);
    FileLock(FileLock&& o) noexcept
        : fd_(o.fd_) {
        o.fd_ = -1;
    }
    FileLock& operator=(FileLock&& o) noexcept;
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;
    ~FileLock();
    int fd() const { return fd_; }

  private:
    explicit FileLock(int fd)
        : fd_(fd) {}
    int fd_ = -1;
};

/// Creates the output folder dir (and its parents) if missing and checks that files can be
/// created in it; throws InputError "<where>: ..." naming the folder and what is wrong (cannot
/// be created and why, exists and is not a folder, not writable) otherwise.
void ensure_output_folder(const std::string& dir, const std::string& where);

/// Writes text to path via "<path>.tmp.<pid>" and rename (the directory must exist).
void write_file_atomic(const std::string& path, const std::string& text);

class ResultsDir {
  public:
    explicit ResultsDir(std::string root)
        : root_(std::move(root)) {}

    const std::string& root() const { return root_; }
    std::string run_dir(const std::string& id) const;
    std::string run_file(const std::string& id) const; // runs/<id>/run.h5

    /// Throws InputError "<where>: ..." if the folder exists and belongs to another sweep (its
    /// sweep.yaml names another), or holds files but no sweep.yaml. Writes nothing.
    void check_owner(const Sweep& sweep, const std::string& where) const;

    /// Creates the folder and, under its lock, checks ownership again and writes sweep.yaml.
    void adopt(const Sweep& sweep, const std::string& where) const;

    /// The partial files a run killed while writing can leave in runs/<id>/: the run file's and
    /// the failed run file's tmp names and those of their XDMF sidecars (the engine writes the
    /// sidecar before the run file's rename, so none of them belongs to a finished run).
    std::vector<std::string> partial_files(const std::string& id) const;

    /// Removes the partial_files of runs nobody is running now; returns how many it removed.
    int remove_stale(const std::vector<RunSpec>& runs) const;

    /// Removes the partial_files of one run (the caller holds its claim).
    void remove_partial(const std::string& id) const;

    /// The state on disk: done (complete run.h5) > running (its lock is held) > failed
    /// (failure.yaml, or run.failed.h5 alone) > pending. A run.h5 without the completion marker
    /// counts as not there. check_lock = false skips the running test (for the holder of the run's
    /// lock).
    RunRecord probe(const std::string& id, bool check_lock = true) const;

    /// Claims a run for this process (creates runs/<id>/); nullopt if someone else holds it.
    std::optional<FileLock> claim(const std::string& id) const;

    /// Writes runs/<id>/scene.yaml (the resolved scene, a valid scene file).
    void write_scene(const RunSpec& run) const;
    /// Records a failure in runs/<id>/failure.yaml.
    void write_failure(const std::string& id, const std::string& error, double wall) const;
    /// Removes failure.yaml after a successful retry (run.failed.h5 is kept).
    void clear_failure(const std::string& id) const;
    /// Latest modification time of failure.yaml and run.failed.h5 (s since the epoch), or -1.
    double failure_time(const std::string& id) const;

    /// Rewrites index.csv (under the folder lock): one row per run, in expansion order.
    void write_index(const Sweep& sweep, const std::vector<RunSpec>& runs,
                     const std::vector<RunRecord>& records) const;

  private:
    std::string root_;
};

/// index.csv as read back by `study status`.
struct IndexRow {
    std::string id;
    std::vector<std::string> params; // display values, in Index::keys order
    std::string replica, seed;
    RunRecord record;
};

struct Index {
    std::vector<std::string> keys;
    std::vector<IndexRow> rows;
};

/// Reads <root>/index.csv; throws InputError if it is missing or malformed.
Index read_index(const std::string& root);

/// The sweep name in <root>/sweep.yaml, or "" if there is none.
std::string owner_name(const std::string& root);

} // namespace gs::study
