#pragma once
// Dynamic farming of sweep tasks over MPI ranks (`mpirun -np K shellfrag sweep --mpi ...`):
// rank 0 inspects the folder, hands out one pending task at a time to whichever rank asks,
// and keeps the index; ranks 1..K-1 run tasks (every rank builds the same task list from the
// spec, so only indices travel). With one rank, rank 0 runs the tasks itself. MPI is an
// optional build component (SHELLFRAG_WITH_MPI); this header is all the rest of the code sees.
#include "shellfrag/sweep/sweep_runner.hpp"

namespace shellfrag::sweep {

// True when this build has MPI.
bool mpi_available();

// Initialises and finalises MPI around the run. On rank 0 the summary of the whole sweep; on
// other ranks a summary with only `ran`/`failed` of that rank. Throws UsageError when the build
// has no MPI.
struct MpiSummary {
  SweepSummary summary;
  int rank = 0;
  int size = 1;
};
MpiSummary run_sweep_mpi(const SweepSpec& spec, const std::vector<SweepTask>& tasks, const RunOptions& options);

}  // namespace shellfrag::sweep
