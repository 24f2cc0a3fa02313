#include "shellfrag/core/memory_budget.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

// Sets SHELLFRAG_MEMORY_LIMIT for one test and restores it after.
class MemoryLimit {
 public:
  explicit MemoryLimit(const char* value) {
    if (const char* old = std::getenv("SHELLFRAG_MEMORY_LIMIT")) old_ = old, had_ = true;
    ::setenv("SHELLFRAG_MEMORY_LIMIT", value, 1);
  }
  ~MemoryLimit() {
    if (had_) {
      ::setenv("SHELLFRAG_MEMORY_LIMIT", old_.c_str(), 1);
    } else {
      ::unsetenv("SHELLFRAG_MEMORY_LIMIT");
    }
  }

 private:
  std::string old_;
  bool had_ = false;
};

TEST(MemoryBudget, TheUserLimitCapsTheBudgetInPowersOf1024) {
  {
    const MemoryLimit limit("3K");
    EXPECT_EQ(memory_budget_bytes(), 3u * 1024);
  }
  {
    const MemoryLimit limit("2g");
    EXPECT_EQ(memory_budget_bytes(), 2ull << 30);
  }
  {
    const MemoryLimit limit("1.5M");
    EXPECT_EQ(memory_budget_bytes(), 3ull << 19);
  }
  // Without the variable the machine's own MemAvailable bounds it (a Linux machine has one).
  const auto machine = memory_budget_bytes();
  ASSERT_TRUE(machine.has_value());
  EXPECT_GT(*machine, 0u);
}

TEST(MemoryBudget, AMalformedLimitIsAnInputErrorNamingTheVariable) {
  for (const char* bad : {"lots", "-1G", "0", "4GB", "1e30"}) {
    const MemoryLimit limit(bad);
    const std::string message = testing::error_message_of<InputError>([&] { (void)memory_budget_bytes(); });
    EXPECT_NE(message.find("SHELLFRAG_MEMORY_LIMIT = '" + std::string(bad) + "'"), std::string::npos) << message;
  }
}

TEST(MemoryBudget, RequireMemoryRefusesWithBothNumbers) {
  const MemoryLimit limit("1M");
  EXPECT_NO_THROW(require_memory(1024.0 * 1024.0, "fits exactly"));
  const std::string message =
      testing::error_message_of<InputError>([&] { require_memory(2.7e9, "bomb.png: 30000 x 30000 px"); });
  EXPECT_EQ(message,
            "bomb.png: 30000 x 30000 px needs about 2.7 GB of memory; 1.0 MB are available (the machine's free "
            "memory, its cgroup limit or SHELLFRAG_MEMORY_LIMIT)");
}

TEST(MemoryBudget, MemoryTextUsesDecimalUnits) {
  EXPECT_EQ(memory_text(512), "512 bytes");
  EXPECT_EQ(memory_text(1500), "1.5 kB");
  EXPECT_EQ(memory_text(2.7e9), "2.7 GB");
  EXPECT_EQ(memory_text(220e9), "220 GB");
}

}  // namespace
}  // namespace shellfrag
