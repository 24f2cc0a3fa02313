// The sweep runner: every task once, the same files serially, threaded and sharded, resume
// after lost or broken files, failed tasks recorded once.
#include "shellfrag/sweep/sweep_runner.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <vector>

#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/io/h5.hpp"
#include "shellfrag/sweep/mpi_farm.hpp"
#include "shellfrag/sweep/sweep_results.hpp"
#include "support/temp_dir.hpp"
#include "sweep/sweep_support.hpp"

namespace shellfrag::sweep {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

struct Planned {
  SweepSpec spec;
  std::vector<SweepTask> tasks;
};

Planned plan(const TempDir& dir, const std::string& toml) {
  write_file(dir / "s.toml", toml);
  Planned p;
  p.spec = read_sweep_spec(dir / "s.toml");
  p.tasks = plan_tasks(p.spec);
  return p;
}

SweepSummary run(const Planned& p, const std::filesystem::path& out, int jobs = 1, Shard shard = {}) {
  RunOptions o;
  o.output_dir = out;
  o.jobs = jobs;
  o.shard = shard;
  o.command = "test";
  return run_sweep(p.spec, p.tasks, o);
}

TEST(SweepRunner, EveryTaskRunsOnceAndARerunSkipsThemAll) {
  TempDir dir;
  const Planned p = plan(dir, testing::tiny_sweep_toml());
  const SweepSummary first = run(p, dir / "out", 3);
  EXPECT_EQ(first.tasks, 8u);
  EXPECT_EQ(first.ran, 8u);
  EXPECT_EQ(first.skipped, 0u);
  EXPECT_EQ(first.failed, 0u);
  for (const auto& r : first.records) {
    EXPECT_TRUE(r.ran_now);
    EXPECT_EQ(r.status, TaskStatus::done);
  }
  EXPECT_EQ(run_contents(dir / "out").size(), 8u);
  const SweepSummary second = run(p, dir / "out", 2);
  EXPECT_EQ(second.ran, 0u);
  EXPECT_EQ(second.skipped, 8u);
  for (std::size_t i = 0; i < second.records.size(); ++i) {
    const auto& r = second.records[i];
    EXPECT_FALSE(r.ran_now);
    // What the run file says, read back for skipped tasks: the same stop and end time.
    EXPECT_EQ(r.stop_reason, first.records[i].stop_reason);
    EXPECT_FALSE(r.stop_reason.empty());
    EXPECT_DOUBLE_EQ(r.end_time, first.records[i].end_time);
    EXPECT_GT(r.end_time, 0.0);
  }
  // The index lists every task as done.
  const std::string index = testing::read_file(dir / "out" / "sweep.json");
  EXPECT_NE(index.find("\"done\": 8"), std::string::npos) << index;
  EXPECT_NE(index.find("\"pending\": 0"), std::string::npos);
  EXPECT_NE(index.find("\"stop_reason\": \"" + first.records[0].stop_reason + "\""), std::string::npos) << index;
}

TEST(SweepRunner, SerialThreadedAndShardedRunsGiveTheSameFiles) {
  TempDir dir;
  const Planned p = plan(dir, testing::tiny_sweep_toml());
  run(p, dir / "serial", 1);
  run(p, dir / "threaded", 4);
  // Each shard into its own folder: the shares are disjoint and together the serial run.
  const auto a = run(p, dir / "shard1", 1, {1, 3});
  const auto b = run(p, dir / "shard2", 2, {2, 3});
  const auto c = run(p, dir / "shard3", 1, {3, 3});
  EXPECT_EQ(a.selected, 3u);
  EXPECT_EQ(b.selected, 3u);
  EXPECT_EQ(c.selected, 2u);
  EXPECT_EQ(a.ran + b.ran + c.ran, 8u);
  const auto serial = run_contents(dir / "serial");
  ASSERT_EQ(serial.size(), 8u);
  EXPECT_EQ(run_contents(dir / "threaded"), serial);
  std::map<std::string, testing::RunContent> together;
  for (const char* folder : {"shard1", "shard2", "shard3"}) {
    for (auto& [name, content] : run_contents(dir / folder)) {
      EXPECT_TRUE(together.emplace(name, content).second) << name << " ran in two shards";
    }
  }
  EXPECT_EQ(together, serial);
  // The runs are real break-ups (several fragments), so equal contents are not trivially equal.
  EXPECT_GT(serial.begin()->second.masses.size(), 1u);
}

// run.threads = "auto": the cores the running tasks leave, shared among those that can start.
TEST(SweepRunner, AutomaticThreadsFillTheCoresTheRunningTasksLeave) {
  EXPECT_EQ(threads_for_next_task(3, 2, 2, 0, 0, 800), 3);  // fixed run.threads
  EXPECT_EQ(threads_for_next_task(0, 2, 2, 0, 0, 800), 1);  // many tasks: one per core
  EXPECT_EQ(threads_for_next_task(0, 2, 2, 1, 1, 799), 1);
  EXPECT_EQ(threads_for_next_task(0, 2, 2, 0, 0, 1), 2);      // a task alone gets both cores
  EXPECT_EQ(threads_for_next_task(0, 2, 1, 0, 0, 800), 2);    // --jobs 1
  EXPECT_EQ(threads_for_next_task(0, 16, 4, 0, 0, 800), 4);   // --jobs 4 on 16 cores
  EXPECT_EQ(threads_for_next_task(0, 16, 16, 13, 13, 3), 1);  // the tail: 3 cores for 3 tasks
  EXPECT_EQ(threads_for_next_task(0, 16, 16, 14, 14, 1), 2);  // the last one takes what is left
  EXPECT_EQ(threads_for_next_task(0, 2, 2, 1, 2, 1), 1);      // never below one
  EXPECT_GE(available_cores(), 1);
}

// What the run files and the summary say the runner chose.
TEST(SweepRunner, AutomaticJobsRunOneTaskPerCoreAndAloneTasksGetEveryCore) {
  TempDir dir;
  auto threads_of = [](const std::filesystem::path& folder) {
    std::vector<std::int64_t> threads;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.path().extension() != ".h5") continue;
      const h5::File file = h5::File::open_read(entry.path());
      threads.push_back(file.open_group("run").int64_attribute_values("threads").value().at(0));
    }
    return threads;
  };
  const Planned many = plan(dir, testing::tiny_sweep_toml());  // run.threads absent: auto
  EXPECT_EQ(many.spec.threads, 0);
  RunOptions o;
  o.output_dir = dir / "auto";
  o.cores = 2;
  o.command = "test";
  const SweepSummary a = run_sweep(many.spec, many.tasks, o);
  EXPECT_EQ(a.cores, 2);
  EXPECT_EQ(a.jobs, 2);  // 8 tasks: two at once
  EXPECT_EQ(a.ran, 8u);
  o.output_dir = dir / "serial";
  o.jobs = 1;  // one at a time: each gets both cores
  const SweepSummary b = run_sweep(many.spec, many.tasks, o);
  EXPECT_EQ(b.jobs, 1);
  EXPECT_EQ(b.most_threads, 2);
  for (const std::int64_t t : threads_of(dir / "serial")) EXPECT_EQ(t, 2);
  EXPECT_EQ(run_contents(dir / "auto"), run_contents(dir / "serial"));  // the same bits
  std::string single = testing::tiny_sweep_toml("", 1, 1) + "[run]\nthreads = 'auto'\n";
  single.replace(single.find("max = 2000.0"), 12, "max = 200.0");  // one task
  const Planned one = plan(dir, single);
  o.output_dir = dir / "one";
  o.jobs = 0;
  const SweepSummary c = run_sweep(one.spec, one.tasks, o);
  EXPECT_EQ(c.jobs, 1);
  EXPECT_EQ(threads_of(dir / "one"), std::vector<std::int64_t>{2});
  const Planned fixed = plan(dir, testing::tiny_sweep_toml() + "[run]\nthreads = 1\n");
  o.output_dir = dir / "fixed";
  const SweepSummary d = run_sweep(fixed.spec, fixed.tasks, o);
  EXPECT_EQ(d.jobs, 2);
  EXPECT_EQ(d.most_threads, 1);
  for (const std::int64_t t : threads_of(dir / "fixed")) EXPECT_EQ(t, 1);
}

TEST(SweepRunner, ResumesAfterLostAndBrokenFilesToTheSameResult) {
  TempDir dir;
  const Planned p = plan(dir, testing::tiny_sweep_toml());
  run(p, dir / "ref");
  run(p, dir / "out");
  // A killed sweep: one run file never written, one truncated file under a final name (as a
  // copy by hand could leave), one left-over temporary, and a stale file from another scene.
  std::filesystem::remove(dir / "out" / p.tasks[1].name);
  // Killed between the two renames: the run file without its sidecar.
  std::filesystem::remove(dir / "out" / std::filesystem::path(p.tasks[2].name).replace_extension(".xdmf"));
  std::filesystem::resize_file(dir / "out" / p.tasks[4].name, 100);
  write_file(dir / "out" / ".tmp-99999-0-energy-200_seed-1.h5", "partial");  // not ours to judge: stays
  // What a SIGKILLed writer of this host left: removed by the resumed sweep.
  std::string dead_writer;
  {
    const AtomicFile probe(dir / "out" / "x.h5");
    const std::string own = probe.temp_path().filename().string();
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    dead_writer = own.substr(0, own.find('~') + 1) + std::to_string(child) + "-0-" + p.tasks[3].name;
  }
  write_file(dir / "out" / dead_writer, "partial");
  std::filesystem::copy_file(dir / "out" / p.tasks[0].name, dir / "out" / p.tasks[6].name,
                             std::filesystem::copy_options::overwrite_existing);
  const SweepSummary s = run(p, dir / "out", 2);
  EXPECT_EQ(s.ran, 4u);
  EXPECT_EQ(s.skipped, 4u);
  EXPECT_EQ(s.stale_temporaries, 1u);
  EXPECT_EQ(s.removed_temporaries, 1u);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / dead_writer));
  EXPECT_TRUE(s.records[1].ran_now && s.records[2].ran_now && s.records[4].ran_now && s.records[6].ran_now);
  EXPECT_FALSE(s.records[0].ran_now);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / std::filesystem::path(p.tasks[2].name).replace_extension(".xdmf")));
  std::filesystem::remove(dir / "out" / ".tmp-99999-0-energy-200_seed-1.h5");
  EXPECT_EQ(run_contents(dir / "out"), run_contents(dir / "ref"));
}

TEST(SweepRunner, AFailedTaskIsRecordedAndNotRetriedUnlessAsked) {
  TempDir dir;
  // dt far above the stable limit: the simulation refuses to start (NumericalError).
  const Planned p = plan(dir, testing::tiny_sweep_toml("; time.dt=0.01", 2, 1));
  const SweepSummary first = run(p, dir / "out");
  EXPECT_EQ(first.ran, 2u);
  EXPECT_EQ(first.failed, 2u);
  EXPECT_EQ(first.records[0].status, TaskStatus::failed);
  EXPECT_NE(first.records[0].error.find("exceeds the stable limit"), std::string::npos) << first.records[0].error;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / (p.tasks[0].name + ".failed")));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / p.tasks[0].name));
  const SweepSummary second = run(p, dir / "out");
  EXPECT_EQ(second.ran, 0u);
  EXPECT_EQ(second.skipped, 2u);
  EXPECT_EQ(second.records[1].status, TaskStatus::failed);
  EXPECT_NE(second.records[1].error.find("exceeds the stable limit"), std::string::npos);
  EXPECT_NE(testing::read_file(dir / "out" / "sweep.json").find("\"failed\": 2"), std::string::npos);
  // on_start counts what this invocation will run: nothing without retry, both with it.
  std::vector<std::size_t> announced;
  RunOptions again;
  again.output_dir = dir / "out";
  again.on_start = [&](std::size_t to_run) { announced.push_back(to_run); };
  EXPECT_EQ(run_sweep(p.spec, p.tasks, again).ran, 0u);
  RunOptions retry = again;
  retry.retry_failed = true;
  EXPECT_EQ(run_sweep(p.spec, p.tasks, retry).ran, 2u);
  EXPECT_EQ(announced, (std::vector<std::size_t>{0, 2}));
}

// An output error (here the run file's name is taken by a folder, as a permission or full-disk
// error would fail the write) stops the sweep with that error; it is not a task failure, so no
// .failed record keeps the task from running next time.
TEST(SweepRunner, AWriteErrorStopsTheSweepAndWritesNoFailedRecord) {
  TempDir dir;
  const Planned p = plan(dir, testing::tiny_sweep_toml("", 2, 1));
  std::filesystem::create_directories(dir / "out" / p.tasks[0].name / "blocker");
  EXPECT_THROW(run(p, dir / "out"), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / (p.tasks[0].name + ".failed")));
  std::filesystem::remove_all(dir / "out" / p.tasks[0].name);
  const SweepSummary again = run(p, dir / "out");
  EXPECT_EQ(again.failed, 0u);
  EXPECT_EQ(again.records[0].status, TaskStatus::done);
}

// Shards running at the same time each write an index that lists the others' tasks as
// pending: criticality must still count every listed task whose run file is complete.
TEST(SweepResults, CountsEveryListedCompleteFileWhateverTheIndexSays) {
  TempDir dir;
  const Planned p = plan(dir, testing::tiny_sweep_toml());
  run(p, dir / "out", 1, {1, 2});
  const std::string stale = testing::read_file(dir / "out" / "sweep.json");  // shard 2's tasks pending
  run(p, dir / "out", 1, {2, 2});
  write_file(dir / "out" / "sweep.json", stale);
  ASSERT_NE(stale.find("\"pending\": 4"), std::string::npos) << stale;
  SweepResults r = read_sweep_results(dir / "out");
  EXPECT_TRUE(r.from_index);
  EXPECT_EQ(r.events.size(), 8u);
  EXPECT_EQ(r.missing_tasks, 0u);
  EXPECT_EQ(r.skipped_files, 0u);
  // E0 read from the stored scene, sorted by control then seed.
  EXPECT_EQ(r.events.front().control, 200.0);
  EXPECT_EQ(r.events.front().seed, 1u);
  EXPECT_LT(r.events[0].control, r.events[2].control);
  // A run file without its sidecar (killed between the renames) is missing, not counted; an
  // unlisted .h5 is left out and counted.
  std::filesystem::remove(dir / "out" / std::filesystem::path(p.tasks[3].name).replace_extension(".xdmf"));
  std::filesystem::copy_file(dir / "out" / p.tasks[0].name, dir / "out" / "other.h5");
  r = read_sweep_results(dir / "out");
  EXPECT_EQ(r.events.size(), 7u);
  EXPECT_EQ(r.missing_tasks, 1u);
  EXPECT_EQ(r.skipped_files, 2u);  // other.h5 and the incomplete one
  // A listed name holding another task's scene is not taken for that task.
  std::filesystem::copy_file(dir / "out" / p.tasks[0].name, dir / "out" / p.tasks[5].name,
                             std::filesystem::copy_options::overwrite_existing);
  r = read_sweep_results(dir / "out");
  EXPECT_EQ(r.events.size(), 6u);
  EXPECT_EQ(r.mismatched_files, 1u);
}

TEST(SweepResults, WithoutAnIndexEveryRunFileAndMixedSweepsAreAnError) {
  TempDir dir;
  const Planned p = plan(dir, testing::tiny_sweep_toml("", 2, 1));
  run(p, dir / "out");
  std::filesystem::remove(dir / "out" / "sweep.json");
  write_file(dir / "out" / "notes.h5", "not hdf5");
  EXPECT_THROW(read_sweep_results(dir / "out"), Error);  // an unreadable .h5 is named, not skipped silently
  std::filesystem::remove(dir / "out" / "notes.h5");
  SweepResults r = read_sweep_results(dir / "out");
  EXPECT_FALSE(r.from_index);
  EXPECT_EQ(r.events.size(), 2u);
  const Planned q = plan(dir, testing::tiny_sweep_toml("; mesh.nodes=80", 2, 1));
  run(q, dir / "other");
  std::filesystem::copy_file(dir / "other" / q.tasks[0].name, dir / "out" / "mesh80.h5");
  EXPECT_THROW(read_sweep_results(dir / "out"), InputError);
  EXPECT_THROW(read_sweep_results(dir / "nowhere"), InputError);
}

TEST(SweepRunner, MpiIsAvailableExactlyWhenBuiltWithIt) {
#ifdef SHELLFRAG_TEST_WITH_MPI
  EXPECT_TRUE(mpi_available());
#else
  EXPECT_FALSE(mpi_available());
  EXPECT_THROW(run_sweep_mpi({}, {}, {}), UsageError);
#endif
}

}  // namespace
}  // namespace shellfrag::sweep
