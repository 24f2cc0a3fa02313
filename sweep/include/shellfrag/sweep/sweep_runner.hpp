#pragma once
// Runs the tasks of a sweep into one folder and keeps its index.
//
// A task is finished when its run file and its XDMF sidecar exist under their final names (both
// are written to temporary names and renamed, so a killed run leaves no file there) and the file's
// /parameters@scene and @seed match the task's resolved scene and seed. A finished task is
// skipped, so a killed sweep resumes losing nothing but the tasks that were running. A file that
// does not match (another scene under the same name) or cannot be read is run again.
//
// A task whose simulation throws is recorded as failed in "<name>.failed" (the error, then the
// resolved scene) and not retried by later runs of the same sweep unless `retry_failed`.
//
// The index DIR/sweep.json (written atomically after every finished task) lists every task:
// name, control value, seed, status ("done", "failed", "pending"), and for done tasks the
// fragment count, Mmax/Mtot and wall time. It is a snapshot of what this process saw: shards
// running at once in one folder each write their own view; rerunning the sweep (nothing left
// to do) rewrites it from the files.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shellfrag/sweep/sweep_spec.hpp"
#include "shellfrag/sweep/sweep_task.hpp"

namespace shellfrag::sweep {

enum class TaskStatus { pending, done, failed };
std::string_view status_name(TaskStatus status);

struct TaskRecord {
  TaskStatus status = TaskStatus::pending;
  bool ran_now = false;  // run by this invocation
  int runner = 0;        // MPI rank that ran it (0 for local runs)
  std::string error;     // failed tasks
  std::int64_t fragments = 0;
  double largest_fraction = 0.0;  // Mmax / Mtot
  double wall_seconds = 0.0;      // the simulation's own wall time
  std::string stop_reason;        // the run's /run@stop_reason ("final", "max_time", ...)
  double end_time = 0.0;          // simulated time at the stop [s]
};

struct RunOptions {
  std::filesystem::path output_dir;
  Shard shard;
  // Tasks at once (local std::thread workers); 0: "auto", the cores divided by the spec's
  // run.threads (1 when that is "auto"). Tasks in parallel beat threads in one task: on 2
  // cores two N = 21000 runs side by side finish in 0.78 of the time of the same two one after
  // the other on 2 threads each (README, "Load sweeps").
  int jobs = 0;
  int cores = 0;  // cores to fill; 0: those this process may run on
  bool retry_failed = false;
  std::string command;  // stored in run files and the index
  // Called once the folder is inspected, before any task starts, with the tasks this
  // invocation will run (the done ones, and the failed ones without retry, excluded).
  std::function<void(std::size_t to_run)> on_start;
  // Called (serialised) once per task this invocation finishes, for progress lines.
  std::function<void(const SweepTask&, const TaskRecord&, std::size_t finished, std::size_t to_run)> on_finished;
};

struct SweepSummary {
  std::size_t tasks = 0;     // in the spec
  std::size_t selected = 0;  // in this shard
  std::size_t skipped = 0;   // already done (or failed, without retry) before this run
  std::size_t ran = 0;
  std::size_t failed = 0;               // of those that ran now
  std::size_t removed_temporaries = 0;  // ".tmp-*" files of this host's dead writers, removed
  std::size_t stale_temporaries = 0;    // ".tmp-*" files left: other hosts' or live writers' ones
  double wall_seconds = 0.0;
  int cores = 0;                    // the cores the run filled
  int jobs = 0;                     // the tasks it ran at once
  int most_threads = 0;             // the most threads a task got
  std::vector<TaskRecord> records;  // one per task of the spec
};

// The state of one task on disk (done / failed / pending) with what its run file says.
TaskRecord inspect_task(const std::filesystem::path& dir, const SweepTask& task);

// Runs one task and writes its run file (or its .failed record). Never throws for a failed
// simulation: the record says so.
// `threads` > 0 replaces the task's scene.threads (the same results with any count).
TaskRecord run_task(const std::filesystem::path& dir, const SweepTask& task, const std::string& command,
                    int threads = 0);

// The cores this process may run on (its CPU affinity), at least 1.
int available_cores();

// Threads for a task that starts now: with a fixed run.threads, that; with "auto", the cores
// the running tasks do not use, shared among the tasks that can start with it:
// max(1, (cores - busy_threads) / min(unstarted, jobs - running)).
int threads_for_next_task(std::int64_t fixed, int cores, int jobs, int running, int busy_threads,
                          std::size_t unstarted);

// Writes DIR/sweep.json atomically.
void write_index(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<SweepTask>& tasks,
                 const std::vector<TaskRecord>& records, const std::string& command);

// Local run over `jobs` threads.
SweepSummary run_sweep(const SweepSpec& spec, const std::vector<SweepTask>& tasks, const RunOptions& options);

// What the runner does before any task starts: creates the folder, inspects every task,
// counts stale temporaries. Shared by the local and MPI runners.
struct SweepStart {
  SweepSummary summary;
  std::vector<std::size_t> to_run;  // task indices, in order
};
SweepStart prepare_sweep(const std::vector<SweepTask>& tasks, const RunOptions& options);

}  // namespace shellfrag::sweep
