// One run of one scene, end to end: build, settle, shake through the schedule with the
// observers (engine/observe: displacement field, energy ledger, particle frames) and write the
// run file (engine/io/run_file.hpp). A guard stop writes what was computed to run.failed.h5 beside
// the target and rethrows, so nothing computed is lost and nothing looks complete.
#pragma once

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
};

struct RunSummary {
    long steps = 0;
    double wall_seconds = 0;
    double settle_time = 0;
    long rebuilds = 0;
    double ledger_relative_residual = 0; // |residual| / wall work at the end (NaN without ledger)
    std::string xdmf_error; // why the XDMF sidecar (engine/io/xdmf.hpp) was not written, or ""
};

/// Run a scene and write opts.out_file. Throws RunError (after writing <out>.failed.h5 next to
/// it, containing the data up to the stop and the diagnosis) or InputError.
RunSummary run_scene(const Scene& scene, const RunOptions& opts);

} // namespace gs::engine
