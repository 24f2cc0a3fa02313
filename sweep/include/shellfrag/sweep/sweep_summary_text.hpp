#pragma once
// What `shellfrag sweep` says when it is done: the tasks run, skipped and failed, how they
// shared the machine, the temporary files found, and where the index is.
#include <ostream>
#include <string>

#include "shellfrag/sweep/sweep_runner.hpp"
#include "shellfrag/sweep/sweep_spec.hpp"

namespace shellfrag::sweep {

struct SweepSummaryContext {
  std::string spec_file;   // as given
  std::string output_dir;  // as given
  std::string shard_text;  // "I/N" as given
  Shard shard;
  bool mpi = false;  // ranks ran the tasks: no line about local jobs and threads
};

void write_sweep_summary_text(std::ostream& out, const SweepSummary& summary, const SweepSpec& spec,
                              const SweepSummaryContext& context);

// Tasks of the folder that are failed, whether they ran now or before.
std::size_t failed_tasks(const SweepSummary& summary);

}  // namespace shellfrag::sweep
