#include "shellfrag/sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/io/h5.hpp"
#include "shellfrag/sim/run_file.hpp"
#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::sweep {
namespace {

namespace fs = std::filesystem;

// HDF5 calls of this process go through one lock: correct also with an HDF5 built without
// its thread-safety option (Debian's serial build has it; others may not).
std::mutex& hdf5_lock() {
  static std::mutex m;
  return m;
}

constexpr std::string_view kFailedHeader = "# shellfrag sweep: this task failed; the error, then its resolved scene\n";

fs::path failed_path(const fs::path& dir, const SweepTask& task) { return dir / (task.name + ".failed"); }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void fill_from_run_file(TaskRecord& record, const h5::File& file) {
  const MassSample sample = read_mass_sample(file.open_group("fragments"));
  record.fragments = static_cast<std::int64_t>(sample.masses.size());
  record.largest_fraction = *std::max_element(sample.masses.begin(), sample.masses.end()) / sample.total_mass;
  const h5::Group run = file.open_group("run");
  record.wall_seconds = run.number_attribute("wall_time_s").value_or(0.0);
  record.stop_reason = run.string_attribute("stop_reason").value_or("");
  record.end_time = run.number_attribute("end_time").value_or(0.0);
}

}  // namespace

std::string_view status_name(TaskStatus status) {
  constexpr EnumNames<TaskStatus, 3> names{
      {{"pending", TaskStatus::pending}, {"done", TaskStatus::done}, {"failed", TaskStatus::failed}}};
  return name_in(names, status);
}

TaskRecord inspect_task(const fs::path& dir, const SweepTask& task) {
  TaskRecord record;
  const fs::path run = dir / task.name;
  // The sidecar is renamed into place after the run file: both, or the task runs again.
  if (fs::exists(run) && fs::exists(sim::xdmf_path(run))) {
    try {
      const std::lock_guard lock(hdf5_lock());
      const h5::File file = h5::File::open_read(run);
      const h5::Group parameters = file.open_group("parameters");
      const auto scene = parameters.string_attribute("scene");
      const auto seed = parameters.int64_attribute_values("seed");
      if (scene && *scene == task.resolved_scene && seed && seed->size() == 1 &&
          static_cast<std::uint64_t>(seed->front()) == task.seed) {
        fill_from_run_file(record, file);
        record.status = TaskStatus::done;
        return record;
      }
    } catch (const Error&) {
      // unreadable or foreign: run again (the rename of the new file replaces it)
    }
  }
  const fs::path failed = failed_path(dir, task);
  if (fs::exists(failed)) {
    const std::string text = read_text(failed);
    // Layout: header line, "error: ..." line, then the scene.
    const auto first = text.find('\n');
    const auto second = first == std::string::npos ? first : text.find('\n', first + 1);
    if (second != std::string::npos && text.substr(second + 1) == task.resolved_scene) {
      record.status = TaskStatus::failed;
      record.error = text.substr(first + 1, second - first - 1);
      if (record.error.rfind("error: ", 0) == 0) record.error = record.error.substr(7);
    }
  }
  return record;
}

int available_cores() {
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int threads_for_next_task(std::int64_t fixed, int cores, int jobs, int running, int busy_threads,
                          std::size_t unstarted) {
  if (fixed > 0) return static_cast<int>(fixed);
  const auto sharing =
      std::max<std::size_t>(1, std::min<std::size_t>(unstarted, static_cast<std::size_t>(std::max(1, jobs - running))));
  return std::max(1, (cores - busy_threads) / static_cast<int>(sharing));
}

TaskRecord run_task(const fs::path& dir, const SweepTask& task, const std::string& command, int threads) {
  sim::Scene scene = task.scene;
  if (threads > 0) scene.threads = threads;
  TaskRecord record;
  record.ran_now = true;
  // Only the simulation's own failure makes a .failed record. Output errors (disk full, quota,
  // permission) propagate: the sweep stops, and the task stays pending for the next run.
  std::optional<sim::SimulationResult> result;
  try {
    result = sim::simulate(scene);
  } catch (const std::exception& e) {
    record.status = TaskStatus::failed;
    record.error = e.what();
    std::string line = record.error;
    std::replace(line.begin(), line.end(), '\n', ' ');
    write_text_atomically(failed_path(dir, task),
                          std::string(kFailedHeader) + "error: " + line + "\n" + task.resolved_scene);
    return record;
  }
  const sim::RunInfo info{task.resolved_scene, task.scene_file, command, task.seed, static_cast<int>(scene.threads)};
  {
    const std::lock_guard lock(hdf5_lock());
    sim::write_run_file(dir / task.name, *result, info);
  }
  record.status = TaskStatus::done;
  record.fragments = static_cast<std::int64_t>(result->fragments.mass.size());
  record.largest_fraction = result->fragments.mass.front() / result->total_mass;
  record.wall_seconds = result->wall_seconds;
  record.stop_reason = result->stop_reason;
  record.end_time = result->end_time;
  std::error_code ignored;
  fs::remove(failed_path(dir, task), ignored);  // a retried task that now succeeded
  return record;
}

void write_index(const fs::path& dir, const SweepSpec& spec, const std::vector<SweepTask>& tasks,
                 const std::vector<TaskRecord>& records, const std::string& command) {
  std::ostringstream text;
  JsonWriter json(text);
  std::size_t done = 0, failed = 0;
  for (const auto& r : records) {
    done += r.status == TaskStatus::done;
    failed += r.status == TaskStatus::failed;
  }
  json.begin_object();
  json.key("written_by").value(written_by());
  json.key("command").value(command);
  json.key("spec_file").value(spec.spec_file.string());
  json.key("spec").value(spec.resolved);
  json.key("base_scene").value(spec.base_scene.string());
  json.key("parameter").value(parameter_name(spec.grid.parameter));
  json.key("scene_key").value(parameter_scene_key(spec.grid.parameter));
  json.key("unit").value(spec.grid.parameter == ControlParameter::pressure ? "Pa" : "J");
  json.key("tasks_total").value(tasks.size());
  json.key("done").value(done);
  json.key("failed").value(failed);
  json.key("pending").value(tasks.size() - done - failed);
  json.key("tasks").begin_array();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto& t = tasks[i];
    const auto& r = records[i];
    json.begin_object();
    json.key("name").value(t.name);
    json.key("control").value(t.control);
    json.key("seed").value(static_cast<std::int64_t>(t.seed));
    json.key("status").value(status_name(r.status));
    if (r.status == TaskStatus::done) {
      json.key("fragments").value(r.fragments);
      json.key("largest_fraction").value(r.largest_fraction);
      json.key("wall_time_s").value(r.wall_seconds);
      json.key("stop_reason").value(r.stop_reason);
      json.key("end_time_s").value(r.end_time);
    }
    if (r.status == TaskStatus::failed) json.key("error").value(r.error);
    json.end_object();
  }
  json.end_array();
  json.end_object();
  text << '\n';
  write_text_atomically(dir / "sweep.json", text.str());
}

SweepStart prepare_sweep(const std::vector<SweepTask>& tasks, const RunOptions& options) {
  std::error_code error;
  fs::create_directories(options.output_dir, error);
  if (error || !fs::is_directory(options.output_dir)) {
    throw InputError(options.output_dir.string() + ": cannot create the output folder: " + error.message());
  }
  SweepStart start;
  auto& s = start.summary;
  s.tasks = tasks.size();
  s.records.resize(tasks.size());
  for (const auto& t : tasks) {
    s.records[t.index] = inspect_task(options.output_dir, t);
    if (!in_shard(t, options.shard)) continue;
    ++s.selected;
    const TaskStatus st = s.records[t.index].status;
    if (st == TaskStatus::done || (st == TaskStatus::failed && !options.retry_failed)) {
      ++s.skipped;
    } else {
      start.to_run.push_back(t.index);
    }
  }
  // What killed writers of this host left is removed; others' (a live sweep, another machine
  // on a shared folder) only counted.
  s.removed_temporaries = remove_dead_writers_temporaries(options.output_dir);
  for (const auto& entry : fs::directory_iterator(options.output_dir)) {
    if (entry.path().filename().string().rfind(".tmp-", 0) == 0) ++s.stale_temporaries;
  }
  return start;
}

SweepSummary run_sweep(const SweepSpec& spec, const std::vector<SweepTask>& tasks, const RunOptions& options) {
  if (options.jobs < 0) throw UsageError("--jobs " + std::to_string(options.jobs) + ": must be >= 1 or auto");
  const auto wall_start = std::chrono::steady_clock::now();
  SweepStart start = prepare_sweep(tasks, options);
  SweepSummary& summary = start.summary;
  write_index(options.output_dir, spec, tasks, summary.records, options.command);
  if (options.on_start) options.on_start(start.to_run.size());

  const int cores = options.cores > 0 ? options.cores : available_cores();
  const int wanted =
      options.jobs > 0 ? options.jobs : std::max(1, spec.threads > 0 ? cores / static_cast<int>(spec.threads) : cores);
  const int jobs = std::min<int>(wanted, static_cast<int>(std::max<std::size_t>(start.to_run.size(), 1)));
  summary.cores = cores;
  summary.jobs = jobs;

  std::size_t next = 0;  // the next task of start.to_run to hand out (under `results`)
  int running = 0, busy_threads = 0;
  std::mutex results;
  std::exception_ptr index_error;
  const auto worker = [&] {
    for (;;) {
      std::size_t k = 0;
      int threads = 0;
      {
        const std::lock_guard lock(results);
        if (next >= start.to_run.size()) return;
        k = next++;
        threads = threads_for_next_task(spec.threads, cores, jobs, running, busy_threads, start.to_run.size() - k);
        ++running;
        busy_threads += threads;
        summary.most_threads = std::max(summary.most_threads, threads);
      }
      try {
        const SweepTask& task = tasks[start.to_run[k]];
        TaskRecord record = run_task(options.output_dir, task, options.command, threads);
        const std::lock_guard lock(results);
        --running;
        busy_threads -= threads;
        summary.records[task.index] = record;
        ++summary.ran;
        summary.failed += record.status == TaskStatus::failed;
        write_index(options.output_dir, spec, tasks, summary.records, options.command);
        if (options.on_finished) options.on_finished(task, record, summary.ran, start.to_run.size());
      } catch (...) {  // an output error (disk full): stop handing out tasks, report it
        const std::lock_guard lock(results);
        if (!index_error) index_error = std::current_exception();
        next = start.to_run.size();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < jobs; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (index_error) std::rethrow_exception(index_error);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace shellfrag::sweep
