#include "shellfrag/sweep/job_count.hpp"

#include <gtest/gtest.h>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::sweep {
namespace {

TEST(JobCount, AutoIsZeroAndCountsAreTaken) {
  EXPECT_EQ(parse_jobs("auto"), 0);
  EXPECT_EQ(parse_jobs("1"), 1);
  EXPECT_EQ(parse_jobs("1024"), 1024);
}

TEST(JobCount, RefusesOutOfRangeAndNonIntegers) {
  for (const char* bad : {"0", "1025", "-1", "2.5", "", "four", "3x"}) {
    EXPECT_THROW(parse_jobs(bad), UsageError) << bad;
  }
  try {
    parse_jobs("0");
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--jobs 0: must be auto or an integer in [1, 1024]");
  }
}

}  // namespace
}  // namespace shellfrag::sweep
