// End-to-end runs of `shellfrag sweep` (threads, shards, MPI, a killed sweep resumed) and
// `shellfrag criticality` on tiny meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/compare/critical_point.hpp"
#include "shellfrag/compare/critical_point_bootstrap.hpp"
#include "shellfrag/sweep/sweep_results.hpp"
#include "support/json_parse.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"
#include "sweep/sweep_support.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

// The names of the tasks reported as finished ("[k/n] NAME: ..."), each once.
std::multiset<std::string> finished_names(const std::string& out) {
  std::multiset<std::string> names;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] != '[') continue;
    const auto start = line.find("] ") + 2;
    names.insert(line.substr(start, line.find(':', start) - start));
  }
  return names;
}

TEST(SweepCli, ThreadedSweepThenRerunSkipsEverything) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  const Result r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto names = finished_names(r.out);
  EXPECT_EQ(names.size(), 8u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 8u) << r.out;
  EXPECT_TRUE(contains(r.out, "8 tasks (4 energy values x 2 seeds); ran 8 (0 failed), skipped 0")) << r.out;
  EXPECT_TRUE(contains(r.out, "ran 2 task(s) at once on ")) << r.out;
  EXPECT_TRUE(contains(r.out, "(run.threads = auto)")) << r.out;
  const auto index = JsonParser::parse(testing::read_file(dir / "out" / "sweep.json"));
  EXPECT_EQ(index["tasks"].array().size(), 8u);
  EXPECT_EQ(index["done"].number(), 8.0);
  EXPECT_EQ(index["tasks"].array()[0]["name"].string(), "energy-200_seed-1.h5");
  EXPECT_EQ(index["parameter"].string(), "energy");
  const Result again = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(contains(again.out, "ran 0 (0 failed), skipped 8")) << again.out;
  EXPECT_TRUE(finished_names(again.out).empty());
}

// A task that fails makes the sweep exit non-zero (a job array or CI sees it); a rerun that
// only skips the recorded failures ran nothing that failed and exits 0.
TEST(SweepCli, FailedTasksOfThisRunGiveANonZeroExit) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml("; time.dt=0.01", 2, 1));
  const Result r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(contains(r.err, "2 task(s) of this run failed")) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "sweep.json"));
  const Result again = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out"));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(contains(again.out, "ran 0 (0 failed), skipped 2")) << again.out;
}

TEST(SweepCli, BadInputIsRefusedWithTheKeyOrValue) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml() + "[run]\nthreds = 2\n");
  Result r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "did you mean 'run.threads'")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") + " --shard 3/2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--shard 3/2")) << r.err;
  r = shellfrag("sweep " + q(dir / "missing.toml") + " -o " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "missing.toml")) << r.err;
  for (const char* jobs : {"0", "two", "2x", "2000"}) {
    r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") + " --jobs " + jobs);
    EXPECT_EQ(r.exit_code, 2) << jobs;
    EXPECT_TRUE(contains(r.err, std::string("--jobs ") + jobs + ": must be auto or an integer")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
}

TEST(SweepCli, ShardsOfAJobArrayTogetherGiveTheWholeSweep) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "serial")).exit_code, 0);
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const Result r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "sharded") + " --shard " + shard);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, std::string("shard ") + shard)) << r.out;
  }
  EXPECT_EQ(run_contents(dir / "sharded"), run_contents(dir / "serial"));
}

TEST(SweepCli, AKilledSweepResumesToTheSameResult) {
  TempDir dir;
  // Runs of ~0.1 s (N = 600 to t = 0.02 s), so that the kill lands while tasks remain.
  const std::string toml = "[scene]\nfile = '" + std::string(SHELLFRAG_SOURCE_DIR) +
                           "/data/scenes/impact-small.toml'\n"
                           "set = 'mesh.nodes=600; time.max_time=0.02; time.quiet_time=0.02'\n"
                           "[control]\nparameter = 'energy'\nmin = 300.0\nmax = 3000.0\npoints = 5\n"
                           "[seeds]\ncount = 2\n";
  write_file(dir / "s.toml", toml);
  const std::string exe = SHELLFRAG_EXE;
  const std::string script = "'" + exe + "' sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") +
                             " >/dev/null 2>&1 & pid=$!; "
                             "while ! ls " +
                             q(dir / "out") +
                             "/*.xdmf >/dev/null 2>&1; do sleep 0.005; done; "
                             "kill -9 $pid; wait $pid 2>/dev/null; exit 0";
  ASSERT_EQ(std::system(("bash -c " + q(script)).c_str()), 0);
  // Finished before the kill: run files with their sidecar (renamed last); a run file without
  // one runs again.
  std::size_t before = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir / "out")) {
    if (f.path().extension() == ".h5" && f.path().filename().string().rfind(".tmp-", 0) != 0 &&
        std::filesystem::exists(std::filesystem::path(f.path()).replace_extension(".xdmf"))) {
      ++before;
    }
  }
  EXPECT_GE(before, 1u);
  const Result resumed = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(finished_names(resumed.out).size(), 10u - before) << resumed.out;
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "ref") + " --jobs 2").exit_code, 0);
  EXPECT_EQ(run_contents(dir / "out"), run_contents(dir / "ref"));
}

#ifdef SHELLFRAG_TEST_WITH_MPI
TEST(SweepCli, MpiFarmingRunsEveryTaskOnceWithTheSameFiles) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "serial")).exit_code, 0);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  // Under the sanitizers, LeakSanitizer reports Open MPI's own allocations at exit (libmpi and
  // its dlopen'ed components, whose frames are unknown by then, so a suppression cannot name
  // them): leak checks are off for the MPI ranks only; every other test checks our code.
  const std::string command = "ASAN_OPTIONS=detect_leaks=0 mpirun -np 3 --oversubscribe '" +
                              std::string(SHELLFRAG_EXE) + "' sweep " + q(dir / "s.toml") + " -o " + q(dir / "mpi") +
                              " --mpi 2>" + q(dir / "mpi.err");
  std::string out;
  {
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    ASSERT_EQ(::pclose(pipe), 0) << out << testing::read_file(dir / "mpi.err");
  }
  const auto names = finished_names(out);
  EXPECT_EQ(names.size(), 8u) << out;
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 8u);
  // Two workers, both given tasks (dynamic farming), every name once.
  EXPECT_TRUE(contains(out, "(rank 1)")) << out;
  EXPECT_TRUE(contains(out, "(rank 2)")) << out;
  EXPECT_FALSE(contains(out, "(rank 0)")) << out;
  EXPECT_TRUE(contains(out, "MPI: 3 ranks")) << out;
  for (const auto& name : names) EXPECT_EQ(names.count(name), 1u) << name;
  EXPECT_EQ(run_contents(dir / "mpi"), run_contents(dir / "serial"));
}
#else
TEST(SweepCli, MpiOptionWithoutMpiBuildIsAClearError) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  const Result r = shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") + " --mpi");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "built without MPI")) << r.err;
}
#endif

// The Slurm recipes (scripts/slurm/), run as Slurm would run them: the array script's body for
// two shards at once, with the variables Slurm sets, then the analysis script. The union of
// the shards is the serial sweep, file for file.
TEST(SlurmRecipes, AJobArrayOfTwoShardsGivesTheSerialSweep) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "serial")).exit_code, 0);
  const std::string scripts = std::string(SHELLFRAG_SOURCE_DIR) + "/scripts/slurm/";
  const std::string env =
      "SHELLFRAG='" + std::string(SHELLFRAG_EXE) + "' SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0 ";
  const std::string shard =
      "bash " + q(scripts + "sweep-array.sbatch") + " " + q(dir / "s.toml") + " " + q(dir / "array");
  // Both shards at once, as two array tasks on two nodes would run.
  write_file(dir / "array.sh", env + "SLURM_ARRAY_TASK_ID=0 " + shard + " >" + q(dir / "a.out") + " 2>&1 &\n" + env +
                                   "SLURM_ARRAY_TASK_ID=1 " + shard + " >" + q(dir / "b.out") + " 2>&1 &\n" +
                                   "wait %1 && wait %2\n");
  ASSERT_EQ(std::system(("bash " + q(dir / "array.sh")).c_str()), 0)
      << testing::read_file(dir / "a.out") << testing::read_file(dir / "b.out");
  EXPECT_TRUE(contains(testing::read_file(dir / "a.out"), "shard 1/2")) << testing::read_file(dir / "a.out");
  EXPECT_TRUE(contains(testing::read_file(dir / "b.out"), "shard 2/2")) << testing::read_file(dir / "b.out");
  EXPECT_EQ(run_contents(dir / "array"), run_contents(dir / "serial"));
  const std::string analysis = "SHELLFRAG='" + std::string(SHELLFRAG_EXE) + "' bash " +
                               q(scripts + "criticality.sbatch") + " " + q(dir / "array") + " --bootstrap 10 >" +
                               q(dir / "c.out") + " 2>&1";
  ASSERT_EQ(std::system(analysis.c_str()), 0) << testing::read_file(dir / "c.out");
  EXPECT_TRUE(std::filesystem::exists(dir / "array" / "criticality.json"));
  // Outside a job array the shard script says so instead of sweeping everything.
  const Result outside =
      testing::run_command("SHELLFRAG='" + std::string(SHELLFRAG_EXE) + "' bash " + q(scripts + "sweep-array.sbatch") +
                           " " + q(dir / "s.toml") + " " + q(dir / "none"));
  EXPECT_NE(outside.exit_code, 0);
  EXPECT_TRUE(contains(outside.err, "not a task of a Slurm job array")) << outside.err;
}

// submit.sh queues the analysis after the whole array (afterok on the array's job id); a
// stand-in sbatch on PATH records what it was given.
TEST(SlurmRecipes, SubmitQueuesTheAnalysisAfterTheWholeArray) {
  TempDir dir;
  std::filesystem::create_directories(dir / "bin");
  write_file(dir / "bin" / "sbatch",
             "#!/usr/bin/env bash\necho \"$*\" >> " + q(dir / "calls") +
                 "\nif [[ \"$*\" == *--array* ]]; then echo '4242;cluster'; else echo 4243; fi\n");
  std::filesystem::permissions(dir / "bin" / "sbatch", std::filesystem::perms::owner_all);
  const Result r = testing::run_command("PATH=" + q(dir / "bin") + ":$PATH bash " +
                                        q(std::string(SHELLFRAG_SOURCE_DIR) + "/scripts/slurm/submit.sh") +
                                        " sweep.toml out 20 --bootstrap 500");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "sweep array: job 4242;cluster (20 shards); criticality: job 4243")) << r.out;
  const std::string calls = testing::read_file(dir / "calls");
  EXPECT_TRUE(contains(calls, "--parsable --array=1-20 ")) << calls;
  EXPECT_TRUE(contains(calls, "sweep-array.sbatch sweep.toml out\n")) << calls;
  EXPECT_TRUE(contains(calls, "--parsable --dependency=afterok:4242 ")) << calls;
  EXPECT_TRUE(contains(calls, "criticality.sbatch out --bootstrap 500\n")) << calls;
}

TEST(CriticalityCli, AnalysesATinySweepIntoJsonAndCsv) {
  TempDir dir;
  write_file(dir / "s.toml", "[scene]\nfile = '" + std::string(SHELLFRAG_SOURCE_DIR) +
                                 "/data/scenes/impact-small.toml'\n"
                                 "set = 'mesh.nodes=200; time.max_time=0.005; time.quiet_time=0.002'\n"
                                 "[control]\nparameter = 'energy'\nmin = 100.0\nmax = 3000.0\npoints = 6\n"
                                 "[seeds]\ncount = 2\n");
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") + " --jobs 2").exit_code, 0);
  const Result r = shellfrag("criticality " + q(dir / "out") + " --bootstrap 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "impact sweep, N = 200, 12 run files, 6 control values")) << r.out;
  EXPECT_TRUE(contains(r.out, "critical point: Ec = ")) << r.out;
  const auto j = JsonParser::parse(testing::read_file(dir / "out" / "criticality.json"));
  EXPECT_EQ(j["load"].string(), "impact");
  EXPECT_EQ(j["controls"].array().size(), 6u);
  EXPECT_EQ(j["controls"].array()[0]["events"].number(), 2.0);
  // The numbers are the library's on the same run files (default options, --bootstrap 20,
  // seed 1), and the transition kind is the one this grid shows.
  const auto results = sweep::read_sweep_results(dir / "out");
  std::vector<EventObservables> events;
  for (const auto& e : results.events) events.push_back(event_observables(e.control, e.seed, e.masses, e.total_mass));
  const CriticalPoint p = find_critical_point(control_averages(events), CriticalOptions{});
  const CriticalBootstrap b = bootstrap_critical_point(events, p, CriticalOptions{}, 20, 1);
  const auto same = [](double json, double lib) { EXPECT_NEAR(json, lib, 1e-12 * std::abs(lib)); };
  same(j["critical"]["value"].number(), p.critical);
  same(j["critical"]["bracket_low"].number(), p.bracket_low);
  same(j["critical"]["bracket_high"].number(), p.bracket_high);
  same(j["exponents"]["alpha"]["value"].number(), p.alpha);
  same(j["exponents"]["gamma"]["value"].number(), p.gamma);
  if (std::isfinite(b.alpha.sd)) same(j["exponents"]["alpha"]["error"].number(), b.alpha.sd);
  EXPECT_EQ(j["transition"]["kind"].string(), std::string(transition_name(p.transition)));
  EXPECT_EQ(j["transition"]["kind"].string(), "unresolved");
  // The unresolved jump is placed only to its grid step, and each realization's own drop is
  // reported beside the kind (here no two control values lie within 10%: no seed has one).
  same(j["critical"]["grid_resolution"].number(), (p.bracket_high - p.bracket_low) / std::sqrt(12.0));
  same(j["critical"]["error"].number(), critical_error(p, b));
  EXPECT_EQ(j["transition"]["realization_drop"]["seeds"].number(), 0.0);
  EXPECT_EQ(j["run_files"].number(), 12.0);
  EXPECT_EQ(j["missing_tasks"].number(), 0.0);
  EXPECT_EQ(j["exponents"]["alpha"]["paper"].number(), 0.66);
  EXPECT_TRUE(j["transition"].has("kind"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "criticality-controls.csv"));
  // Every number of the table comes from the run files: the first control value is intact.
  EXPECT_EQ(j["controls"].array()[0]["largest_fraction"]["mean"].number(), 1.0);
}

// -o writes the analysis elsewhere (a read-only results folder); criticality.json stores the
// resolved options and the run files used.
TEST(CriticalityCli, WritesIntoTheOutputFolderWithOptionsAndFiles) {
  TempDir dir;
  write_file(dir / "s.toml", testing::tiny_sweep_toml());
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "out") + " --jobs 2").exit_code, 0);
  const Result r =
      shellfrag("criticality " + q(dir / "out") + " -o " + q(dir / "analysis") + " --bootstrap 10 --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "criticality.json"));
  const auto j = JsonParser::parse(testing::read_file(dir / "analysis" / "criticality.json"));
  EXPECT_EQ(j["options"]["bootstrap"].number(), 10.0);
  EXPECT_EQ(j["options"]["bracket"].string(), "automatic");
  EXPECT_EQ(j["options"]["max_step"].number(), 0.1);
  EXPECT_EQ(j["files"].array().size(), 8u);
  EXPECT_EQ(j["files"].array()[0].string(), "energy-200_seed-1.h5");
  EXPECT_EQ(
      testing::read_file(dir / "analysis" / "criticality-controls.csv").rfind("# derived from criticality.json", 0),
      0u);
}

TEST(CriticalityCli, AFolderWithoutRunFilesIsAnError) {
  TempDir dir;
  std::filesystem::create_directories(dir / "empty");
  const Result r = shellfrag("criticality " + q(dir / "empty"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "no run files")) << r.err;
  EXPECT_EQ(shellfrag("criticality " + q(dir / "empty") + " --bracket 5").exit_code, 2);
}

}  // namespace
}  // namespace shellfrag
