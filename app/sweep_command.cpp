// shellfrag sweep SWEEP.toml -o DIR [--jobs N|auto] [--shard I/N] [--mpi] [--retry-failed]:
// runs the grid of a load sweep (control values x seeds), one run file per task, skipping
// the tasks already done; locally over N worker threads (auto: one task per core), one shard
// of a job array, or farmed out over MPI ranks.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sweep/job_count.hpp"
#include "shellfrag/sweep/mpi_farm.hpp"
#include "shellfrag/sweep/sweep_runner.hpp"
#include "shellfrag/sweep/sweep_spec.hpp"
#include "shellfrag/sweep/sweep_summary_text.hpp"
#include "shellfrag/sweep/sweep_task.hpp"
#include "task_progress.hpp"

namespace shellfrag::app {
namespace {

struct SweepOptions {
  std::string spec;
  std::string output;
  std::string jobs = "auto";
  std::string shard = "1/1";
  bool mpi = false;
  bool retry_failed = false;
};

void run_sweep_command(const SweepOptions& options) {
  const int jobs = sweep::parse_jobs(options.jobs);
  if (options.mpi && jobs > 1) {
    throw UsageError("--jobs with --mpi: each MPI rank runs one task at a time; start more ranks instead");
  }
  if (options.mpi && !sweep::mpi_available()) sweep::run_sweep_mpi({}, {}, {});  // throws the clear error
  const sweep::SweepSpec spec = sweep::read_sweep_spec(options.spec);
  const std::vector<sweep::SweepTask> tasks = sweep::plan_tasks(spec);
  sweep::RunOptions run;
  run.output_dir = options.output;
  run.shard = sweep::parse_shard(options.shard);
  run.jobs = jobs;
  run.retry_failed = options.retry_failed;
  run.command = command_line();
  const auto start = std::chrono::steady_clock::now();
  run.on_finished = [start](const sweep::SweepTask& task, const sweep::TaskRecord& r, std::size_t finished,
                            std::size_t to_run) {
    print_finished_task(task, r, finished, to_run,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };

  sweep::SweepSummary summary;
  if (options.mpi) {
    const sweep::MpiSummary mpi = sweep::run_sweep_mpi(spec, tasks, run);
    if (mpi.rank != 0) return;
    summary = mpi.summary;
    std::cout << "MPI: " << mpi.size << " ranks (rank 0 hands out tasks";
    std::cout << (mpi.size > 1 ? ", " + std::to_string(mpi.size - 1) + " run them)\n" : " and runs them)\n");
  } else {
    summary = sweep::run_sweep(spec, tasks, run);
  }
  sweep::write_sweep_summary_text(std::cout, summary, spec,
                                  {options.spec, options.output, options.shard, run.shard, options.mpi});
  // A job array or CI must see a failure: non-zero exit when a task of THIS run failed.
  if (summary.failed > 0) {
    throw NumericalError(std::to_string(summary.failed) + " task(s) of this run failed (see <name>.failed in " +
                         options.output + ")");
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* sub =
      app.add_subcommand("sweep", "Run a load sweep (P0 or E0 grid x seeds) into run files, resuming finished tasks");
  sub->add_option("spec", options->spec, "Sweep file (TOML; see data/sweeps/)")->required();
  sub->add_option("-o,--output", options->output, "Folder for the run files and the index sweep.json")->required();
  sub->add_option("--jobs", options->jobs,
                  "Tasks run at once on this machine; auto: the cores / run.threads (one per core when that is auto)")
      ->capture_default_str();
  sub->add_option("--shard", options->shard, "Run only share I of N (1-based, round robin), for job arrays")
      ->capture_default_str();
  sub->add_flag("--mpi", options->mpi, "Farm tasks out over MPI ranks (mpirun -np K shellfrag sweep --mpi ...)");
  sub->add_flag("--retry-failed", options->retry_failed, "Run failed tasks again (default: they stay failed)");
  sub->callback([options] { run_sweep_command(*options); });
}

}  // namespace shellfrag::app
