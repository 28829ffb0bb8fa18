// Distributed executor (README, "Study runner", "Executors"): under mpirun, rank 0 hands out runs
// one at a time to ranks 1..N-1 as they finish (dynamic balance) and writes index.csv and the
// summary; every worker forks one child per run (a crashing run loses only itself) into the shared
// folder.
#pragma once

#include "study/exec/session.hpp"

namespace gs::study {

/// World size and rank announced by an MPI launcher (OMPI_COMM_WORLD_SIZE/_RANK, PMI_SIZE/_RANK);
/// 1 and 0 when the process was not started by one.
int launcher_size();
int launcher_rank();

/// True when built with MPI support (GS_HAVE_MPI).
bool have_mpi();

/// `study run <sweep>` on every rank of an MPI job of launcher_size() > 1 ranks; the exit status.
/// Input errors are printed once (by rank 0 when it has one) and give 2 on every rank.
int run_mpi(const RunRequest& req);

} // namespace gs::study
