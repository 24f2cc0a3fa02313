#include "shellfrag/sweep/sweep_summary_text.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace shellfrag::sweep {
namespace {

SweepSpec two_loads_three_seeds() {
  SweepSpec spec;
  spec.grid.parameter = ControlParameter::pressure;
  spec.grid.min = 1000;
  spec.grid.max = 2000;
  spec.grid.points = 2;
  spec.seed_count = 3;
  return spec;
}

TEST(SweepSummaryText, ALocalRunSaysWhatRanHowAndWhere) {
  SweepSummary s;
  s.tasks = s.selected = 6;
  s.ran = 4;
  s.failed = 1;
  s.skipped = 2;
  s.wall_seconds = 12.345;
  s.jobs = 2;
  s.cores = 4;
  s.most_threads = 2;
  s.records.resize(6);
  s.records[0].status = TaskStatus::failed;
  s.records[1].status = TaskStatus::failed;  // failed before, not retried
  std::ostringstream out;
  write_sweep_summary_text(out, s, two_loads_three_seeds(), {"s.toml", "runs", "1/1", {}, false});
  EXPECT_EQ(
      out.str(),
      "sweep s.toml: 6 tasks (2 pressure values x 3 seeds); ran 4 (1 failed), skipped 2 already finished; wall 12.3 s\n"
      "ran 2 task(s) at once on 4 core(s), up to 2 thread(s) per task (run.threads = auto)\n"
      "wrote runs/sweep.json\n"
      "note: 2 task(s) failed (see <name>.failed); --retry-failed runs them again\n");
  EXPECT_EQ(failed_tasks(s), 2u);
}

TEST(SweepSummaryText, AShardOverMpiWithTemporaryFiles) {
  SweepSummary s;
  s.tasks = 6;
  s.selected = 3;
  s.ran = 3;
  s.removed_temporaries = 1;
  s.stale_temporaries = 2;
  std::ostringstream out;
  write_sweep_summary_text(out, s, two_loads_three_seeds(), {"s.toml", "runs", "2/2", {2, 2}, true});
  EXPECT_EQ(out.str(),
            "sweep s.toml: 6 tasks (2 pressure values x 3 seeds), shard 2/2: 3; ran 3 (0 failed), skipped 0 already "
            "finished; wall 0 s\n"
            "removed 1 temporary file(s) .tmp-* in runs left by killed writers of this machine\n"
            "note: 2 temporary file(s) .tmp-* in runs of other machines or live processes; delete them when no sweep "
            "is running there\n"
            "wrote runs/sweep.json\n");
}

}  // namespace
}  // namespace shellfrag::sweep
