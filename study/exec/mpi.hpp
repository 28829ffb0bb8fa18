// Distributed executor (README, "Study runner", "Executors"): under mpirun, rank 0 hands out runs
// one at a time to ranks 1..N-1 as they finish (dynamic balance) and writes index.csv and the
// summary; every worker forks one child per run (a crashing run loses only itself) into the shared
// folder. Under `mpirun --enable-recovery` a worker rank that dies loses only its run: rank 0 takes
// a worker silent for --mpi-timeout seconds as dead, records its run as lost and goes on.
#pragma once

#include "study/exec/session.hpp"

namespace gs::study {

/// World size and rank announced by an MPI launcher (OMPI_COMM_WORLD_SIZE/_RANK, PMI_SIZE/_RANK);
/// 1 and 0 when the process was not started by one.
int launcher_size();
int launcher_rank();

/// True when the launcher is OpenMPI's (OMPI_COMM_WORLD_SIZE is set).
bool launcher_is_openmpi();

/// True when OpenMPI's mpirun keeps the job going after a rank dies: started with
/// --enable-recovery (or --mca orte_enable_recovery 1), which it passes to the ranks as
/// OMPI_MCA_orte_enable_recovery (1, true, yes, on or enabled; any case).
bool launcher_recovery();

/// True when built with MPI support (GS_HAVE_MPI).
bool have_mpi();

/// `study run <sweep>` on every rank of an MPI job of launcher_size() > 1 ranks; the exit status.
/// Input errors are printed once (by rank 0) and give 2 on every rank. A build without MPI refuses:
/// rank 0 prints why and returns 2, the other ranks return 0.
int run_mpi(const RunRequest& req);

} // namespace gs::study
