// The MPI launcher's environment: whether this process was started by mpirun (or another PMI
// launcher), with how many ranks, as which rank, and whether OpenMPI keeps the job going after a
// rank dies. Read from environment variables only, so a build without MPI answers the same.
#pragma once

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

} // namespace gs::study
