// One run of one scene, end to end: build, settle, shake through the schedule with the
// observers (engine/observe: displacement field, energy ledger, particle frames) and write the
// run file (engine/io/run_file.hpp). A guard stop writes what was computed to run.failed.h5 beside
// the target and rethrows, so nothing computed is lost and nothing looks complete. With
// schedule.checkpoint_every = N > 0 the whole state is written to <out>.ckpt every N cycles
// (engine/io/checkpoint.hpp), a run finding one resumes from it, and it is removed at the end.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/run_file.hpp"
#include "engine/scene/scene.hpp"

namespace gs::engine {

struct RunProgress {
    const char* phase;   // "settle" or "shake"
    long cycle = 0;      // cycles done (shake)
    long cycles = 0;     // cycles in the schedule
    long steps = 0;      // steps done in this run so far
    double sim_time = 0; // s
    double wall_seconds = 0;
};

struct RunOptions {
    std::string out_file;  // e.g. DIR/run.h5
    Provenance provenance; // extra /provenance attributes (sweep, replica, run id, ...)
    std::function<void(const RunProgress&)> progress; // called at cycle ends (never in the loop)
    /// Warnings (a damaged checkpoint ignored, a checkpoint that could not be written); empty:
    /// printed to stderr.
    std::function<void(const std::string&)> warn;
    /// Test hook: stop after this many shaking cycles (after their checkpoint, if one is due) as
    /// a killed run would, writing no run file; RunSummary::stopped is then set. 0: off.
    long stop_after_cycles = 0;
};

struct RunSummary {
    long steps = 0;
    double wall_seconds = 0;
    double settle_time = 0;
    long rebuilds = 0;
    double ledger_relative_residual = 0; // |residual| / wall work at the end (NaN without ledger)
    std::string xdmf_error; // why the XDMF sidecar (engine/io/xdmf.hpp) was not written, or ""
    long resumed_at = -1;   // cycles done when resumed from a checkpoint; -1: started afresh
    long checkpoints = 0;   // checkpoints written by this call
    double checkpoint_seconds = 0;    // wall time spent writing them (serialise, write, fsync)
    std::size_t checkpoint_bytes = 0; // size of the last one
    bool stopped = false;             // stopped by RunOptions::stop_after_cycles (no run file)
};

/// Run a scene and write opts.out_file. Throws RunError (after writing <out>.failed.h5 next to
/// it, containing the data up to the stop and the diagnosis) or InputError (also for a
/// checkpoint of another model version or scene, which is never used).
RunSummary run_scene(const Scene& scene, const RunOptions& opts);

} // namespace gs::engine
