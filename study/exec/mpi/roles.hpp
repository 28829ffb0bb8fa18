// The two roles of an MPI job of `study run <sweep>` (study/exec/mpi.cpp): rank 0 dispatches
// (master.cpp), every other rank runs what it is given (worker.cpp). Both receive the rank's own
// expansion of the sweep (or its input error) and the digest of its run ids, and return the exit
// status or end the process. Built only with MPI.
#pragma once

#include <optional>
#include <string>

#include "study/exec/session.hpp"

namespace gs::study::mpi {

/// Rank 0: collects the workers' kHello, checks that every rank expanded the same runs, prepares
/// the folder, dispatches and writes the summary. Liveness (docs/studies.md, "Executors"): a worker
/// it has heard nothing from for the timeout is taken as dead and its run recorded as lost.
int run_master(std::optional<Prepared>& p, const std::string& error, unsigned long long digest,
               const RunRequest& req, int size);

/// A worker rank: reports its expansion, waits for rank 0's answer, then runs what it is given, one
/// child process per run. Its heartbeat completes only once rank 0 has received it: a worker whose
/// heartbeat has waited for the timeout takes rank 0 as dead and stops.
int run_worker(std::optional<Prepared>& p, const std::string& error, unsigned long long digest,
               const RunRequest& req, int rank, int size);

} // namespace gs::study::mpi
