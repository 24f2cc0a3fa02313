// Built when SHELLFRAG_WITH_MPI is OFF: --mpi says so instead of running serially unasked.
#include "shellfrag/core/errors.hpp"
#include "shellfrag/sweep/mpi_farm.hpp"

namespace shellfrag::sweep {

bool mpi_available() { return false; }

MpiSummary run_sweep_mpi(const SweepSpec&, const std::vector<SweepTask>&, const RunOptions&) {
  throw UsageError(
      "--mpi: this shellfrag was built without MPI (SHELLFRAG_WITH_MPI=OFF or no MPI found at configure time); "
      "install libopenmpi-dev and reconfigure, or run without --mpi (--jobs N, --shard I/N)");
}

}  // namespace shellfrag::sweep
