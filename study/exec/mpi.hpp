// Distributed executor (docs/studies.md, "Executors"): under mpirun, rank 0 hands out runs
// one at a time to ranks 1..N-1 and writes index.csv and the summary; every worker forks one child
// per run into the shared folder. Under `mpirun --enable-recovery` a worker rank that dies (silent
// for --mpi-timeout seconds) loses only its run.
#pragma once

#include "study/exec/launcher.hpp" // the launcher environment run_mpi is chosen by
#include "study/exec/session.hpp"

namespace gs::study {

/// True when built with MPI support (GS_HAVE_MPI).
bool have_mpi();

/// `study run <sweep>` on every rank of an MPI job of launcher_size() > 1 ranks; the exit status.
/// Input errors are printed once (by rank 0) and give 2 on every rank. A build without MPI refuses:
/// rank 0 prints why and returns 2, the other ranks return 0.
int run_mpi(const RunRequest& req);

} // namespace gs::study
