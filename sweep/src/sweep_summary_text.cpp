#include "shellfrag/sweep/sweep_summary_text.hpp"

#include <filesystem>

#include "shellfrag/core/number_text.hpp"

namespace shellfrag::sweep {

void write_sweep_summary_text(std::ostream& out, const SweepSummary& summary, const SweepSpec& spec,
                              const SweepSummaryContext& c) {
  out << "sweep " << c.spec_file << ": " << summary.tasks << " tasks (" << control_values(spec.grid).size() << " "
      << parameter_name(spec.grid.parameter) << " values x " << spec.seed_count << " seeds)";
  if (c.shard.count > 1) out << ", shard " << c.shard_text << ": " << summary.selected;
  out << "; ran " << summary.ran << " (" << summary.failed << " failed), skipped " << summary.skipped
      << " already finished; wall " << significant(summary.wall_seconds, 3) << " s\n";
  if (!c.mpi && summary.ran > 0) {
    out << "ran " << summary.jobs << " task(s) at once on " << summary.cores << " core(s), up to "
        << summary.most_threads << " thread(s) per task"
        << (spec.threads > 0 ? " (run.threads)" : " (run.threads = auto)") << "\n";
  }
  if (summary.removed_temporaries > 0) {
    out << "removed " << summary.removed_temporaries << " temporary file(s) .tmp-* in " << c.output_dir
        << " left by killed writers of this machine\n";
  }
  if (summary.stale_temporaries > 0) {
    out << "note: " << summary.stale_temporaries << " temporary file(s) .tmp-* in " << c.output_dir
        << " of other machines or live processes; delete them when no sweep is running there\n";
  }
  out << "wrote " << (std::filesystem::path(c.output_dir) / "sweep.json").string() << "\n";
  const std::size_t failed = failed_tasks(summary);
  if (failed > 0) {
    out << "note: " << failed << " task(s) failed (see <name>.failed); --retry-failed runs them again\n";
  }
}

std::size_t failed_tasks(const SweepSummary& summary) {
  std::size_t failed = 0;
  for (const auto& r : summary.records) failed += r.status == TaskStatus::failed;
  return failed;
}

}  // namespace shellfrag::sweep
