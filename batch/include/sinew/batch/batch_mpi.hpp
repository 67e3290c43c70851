// `mpirun -np K sinew batch ...`: trials split across MPI ranks (built with SINEW_WITH_MPI).
#pragma once

#include <sinew/batch/batch.hpp>

#include <vector>

namespace sinew::batch {

/// True when this process was started by mpirun (OpenMPI / PMIx environment).
bool launchedByMpirun();

/// MPI_Init, then rank r of K runs trials r, r+K, r+2K, ... in its own process
/// (in-process, sequentially: fork() after MPI_Init is unsafe with OpenMPI, so
/// one rank = one worker; start K ranks for K cores). Each rank writes its
/// OUT/<trial>/ directly (shared file system); rank 0 gathers status, error and
/// times over MPI, reads the metrics back and writes summary.csv/json and
/// report.html. MPI_Finalize before returning. `rank` receives this rank.
/// The returned summary is complete on rank 0 (this rank's share elsewhere).
BatchSummary runBatchMpi(const std::vector<BatchTrial>& trials, BatchOptions options,
                         int& rank, int& ranks);

}  // namespace sinew::batch
