#include "shellfrag/sweep/task_line.hpp"

#include <gtest/gtest.h>

namespace shellfrag::sweep {
namespace {

TEST(TaskLine, DoneAndFailedTasks) {
  SweepTask task;
  task.name = "P0-500_seed-1.h5";
  TaskRecord done;
  done.status = TaskStatus::done;
  done.fragments = 352;
  done.largest_fraction = 0.123456;
  done.wall_seconds = 14.04;
  EXPECT_EQ(finished_task_line(task, done, 3, 8),
            "[3/8] P0-500_seed-1.h5: 352 fragments, Mmax/Mtot = 0.1235, wall 14 s");
  TaskRecord failed;
  failed.status = TaskStatus::failed;
  failed.error = "out of memory";
  failed.runner = 2;
  EXPECT_EQ(finished_task_line(task, failed, 8, 8), "[8/8] P0-500_seed-1.h5: FAILED: out of memory (rank 2)");
}

TEST(TaskLine, TimeLeftFromTheMeanRateSoFar) {
  EXPECT_EQ(eta_text(10, 1, 3), "; ETA 20 s");
  EXPECT_EQ(eta_text(100, 1, 3), "; ETA 3 min 20 s");
  EXPECT_EQ(eta_text(10, 0, 3), "");  // no rate yet
  EXPECT_EQ(eta_text(10, 3, 3), "");  // nothing left
}

}  // namespace
}  // namespace shellfrag::sweep
