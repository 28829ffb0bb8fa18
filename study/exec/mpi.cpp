// MPI executor (mpi.hpp): every rank expands the sweep, then rank 0 is the master and the others
// workers (mpi/roles.hpp, mpi/protocol.hpp; built only with MPI). The only source GS_HAVE_MPI
// changes: without it (a build without MPI, tests/study's study_nompi) it refuses to run under a
// launcher.
#include "study/exec/mpi.hpp"

#include <cstdio>
#include <optional>
#include <string>

#include "engine/core/errors.hpp"
#include "study/design/hash.hpp"

#if GS_HAVE_MPI
#include "study/exec/mpi/protocol.hpp"
#include "study/exec/mpi/roles.hpp"
#endif

namespace gs::study {

#if GS_HAVE_MPI

bool have_mpi() {
    return true;
}

int run_mpi(const RunRequest& req) {
    MPI_Init(nullptr, nullptr);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size < 2) return mpi::finish(2, req.mpi_timeout);

    // Every rank expands the sweep itself; all must succeed and agree (rank 0 checks).
    std::optional<Prepared> p;
    std::string error;
    try {
        p = prepare(req);
    } catch (const InputError& e) {
        error = e.what();
    }
    unsigned long long digest = 0;
    if (p) {
        std::string ids;
        for (const RunSpec& r : p->runs)
            ids += r.id;
        digest = stable_hash(ids);
    }
    if (rank == 0) return mpi::run_master(p, error, digest, req, size);
    return mpi::run_worker(p, error, digest, req, rank, size);
}

#else

bool have_mpi() {
    return false;
}

int run_mpi(const RunRequest&) {
    // Only rank 0 reports and exits 2: a non-zero exit of another rank could make mpirun kill
    // rank 0 before it has printed why.
    if (launcher_rank() != 0) return 0;
    std::fprintf(stderr,
                 "study run: started by an MPI launcher with %d ranks, but this build has no "
                 "MPI support (MPI was not found at configure time); run without mpirun "
                 "(--jobs N), split with --shard K/N, or rebuild with MPI\n",
                 launcher_size());
    return 2;
}

#endif

} // namespace gs::study
