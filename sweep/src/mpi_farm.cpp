// Built only with SHELLFRAG_WITH_MPI: the one file that sees mpi.h.
#include "shellfrag/sweep/mpi_farm.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::sweep {
namespace {

constexpr int kTagResult = 1;  // worker -> rank 0: the result of the last task (or none) = a request
constexpr int kTagTask = 2;    // rank 0 -> worker: the next task index, or -1: stop

// Fixed-size message: no serialisation library, the same layout on every rank (one binary).
struct ResultMessage {
  std::int64_t task = -1;  // -1: first request, nothing to report
  std::int32_t status = 0;
  std::int64_t fragments = 0;
  double largest_fraction = 0.0;
  double wall_seconds = 0.0;
  double end_time = 0.0;
  char stop_reason[32] = {};
  char error[480] = {};
};

ResultMessage to_message(std::int64_t task, const TaskRecord& r) {
  ResultMessage m;
  m.task = task;
  m.status = static_cast<std::int32_t>(r.status);
  m.fragments = r.fragments;
  m.largest_fraction = r.largest_fraction;
  m.wall_seconds = r.wall_seconds;
  m.end_time = r.end_time;
  std::strncpy(m.stop_reason, r.stop_reason.c_str(), sizeof m.stop_reason - 1);
  std::strncpy(m.error, r.error.c_str(), sizeof m.error - 1);
  return m;
}

TaskRecord from_message(const ResultMessage& m, int rank) {
  TaskRecord r;
  r.status = static_cast<TaskStatus>(m.status);
  r.ran_now = true;
  r.runner = rank;
  r.fragments = m.fragments;
  r.largest_fraction = m.largest_fraction;
  r.wall_seconds = m.wall_seconds;
  r.end_time = m.end_time;
  r.stop_reason = m.stop_reason;
  r.error = m.error;
  return r;
}

struct MpiSession {
  MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(nullptr, nullptr);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

}  // namespace

bool mpi_available() { return true; }

MpiSummary run_sweep_mpi(const SweepSpec& spec, const std::vector<SweepTask>& tasks, const RunOptions& options) {
  const MpiSession session;
  MpiSummary out;
  MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &out.size);
  if (out.size == 1) {  // nobody to farm out to
    out.summary = run_sweep(spec, tasks, options);
    return out;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  if (out.rank != 0) {
    ResultMessage message;  // the first one is a plain request
    try {
      for (;;) {
        MPI_Send(&message, sizeof message, MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
        std::int64_t task = -1;
        MPI_Recv(&task, 1, MPI_INT64_T, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (task < 0) break;
        const TaskRecord record =
            run_task(options.output_dir, tasks.at(static_cast<std::size_t>(task)), options.command);
        ++out.summary.ran;
        out.summary.failed += record.status == TaskStatus::failed;
        message = to_message(task, record);
      }
    } catch (const std::exception& e) {  // rank 0 would wait for this rank forever
      std::fprintf(stderr, "shellfrag: error: MPI rank %d: %s\n", out.rank, e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    out.summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    MPI_Barrier(MPI_COMM_WORLD);
    return out;
  }

  // Rank 0: inspect, then answer every request with the next pending task until none is left.
  // An error here (folder not writable) must not leave the workers waiting: they get -1 first.
  SweepStart start;
  std::exception_ptr error;
  try {
    start = prepare_sweep(tasks, options);
    write_index(options.output_dir, spec, tasks, start.summary.records, options.command);
    if (options.on_start) options.on_start(start.to_run.size());
  } catch (...) {
    error = std::current_exception();
    start.to_run.clear();
  }
  SweepSummary& summary = start.summary;
  std::size_t next = 0;
  int active = out.size - 1;
  while (active > 0) {
    ResultMessage message;
    MPI_Status status;
    MPI_Recv(&message, sizeof message, MPI_BYTE, MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &status);
    if (message.task >= 0) {
      const auto index = static_cast<std::size_t>(message.task);
      summary.records.at(index) = from_message(message, status.MPI_SOURCE);
      ++summary.ran;
      summary.failed += message.status == static_cast<std::int32_t>(TaskStatus::failed);
      if (!error) {
        try {
          write_index(options.output_dir, spec, tasks, summary.records, options.command);
        } catch (...) {
          error = std::current_exception();
          next = start.to_run.size();  // stop handing out work
        }
      }
      if (options.on_finished)
        options.on_finished(tasks[index], summary.records[index], summary.ran, start.to_run.size());
    }
    std::int64_t task = -1;
    if (next < start.to_run.size()) {
      task = static_cast<std::int64_t>(start.to_run[next++]);
    } else {
      --active;
    }
    MPI_Send(&task, 1, MPI_INT64_T, status.MPI_SOURCE, kTagTask, MPI_COMM_WORLD);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (error) std::rethrow_exception(error);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  out.summary = std::move(summary);
  return out;
}

}  // namespace shellfrag::sweep
