// The calibrate study kind (docs/calibration.md, "The calibrate study kind"): a sweep's
// `calibrate:` block run as history matching in waves (analysis/emulate/history_match.hpp), each
// wave's points ordinary runs of the sweep's results folder. The waves are replayed from the runs
// on disk on every `study run` (the design is deterministic given them), so a calibration is
// cached, resumable, shardable and runs under MPI as any sweep. Lives in the binary: it uses the
// analysis (the emulators, the per-run responses), which the study library does not link.
#pragma once

#include "study/exec/session.hpp"

namespace gs::study {

/// Registers the replayer and the response check of `calibrate:` blocks (sweep.hpp).
void register_calibration_kind();

/// `study run` of a calibrate sweep: wave after wave until the waves stop, a wave cannot finish
/// here (its runs belong to other shards or runners) or a run is interrupted; writes
/// <output>/waves/. Exit status as run_sweep's.
int run_calibration(const RunRequest& req);

/// `study run --dry-run` of a calibrate sweep: the waves so far and the runs of the current one.
int dry_run_calibration(const RunRequest& req);

} // namespace gs::study
