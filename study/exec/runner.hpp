// Entry points of the study runner behind the command line: `study run <sweep>` (local or MPI
// executor), `study run <sweep> --dry-run` and `study status [DIR]`. docs/studies.md
// describes them.
#pragma once

#include <string>

#include "study/exec/session.hpp"

namespace gs::study {

/// Runs the sweep's runs of the shard that are not done (failed ones only with retry_failed),
/// under mpirun with the MPI executor. Exit status: 0 every run of the shard done, 1 a run failed,
/// 2 bad input (InputError thrown, or printed under MPI), 128 + signal when interrupted.
int run_sweep(const RunRequest& req);

/// Lists the runs of the sweep (shard) with index, id, seed, parameters and state on disk;
/// writes nothing. Returns 0.
int dry_run(const RunRequest& req);

/// Summary of a results folder (counts per state, failed and lost runs with their errors, total
/// wall time), or of each results folder directly inside `dir`. Throws InputError if there is
/// none. Returns 0, or with `check` 1 if some run listed in an index.csv is not done.
int show_status(const std::string& dir, bool check = false);

} // namespace gs::study
