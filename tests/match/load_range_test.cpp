#include "shellfrag/match/load_range.hpp"

#include <gtest/gtest.h>

#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag::match {
namespace {

TEST(LoadRange, ReadsLoAndHi) {
  EXPECT_EQ(parse_load_range("10:1e3"), std::make_pair(10.0, 1000.0));
  EXPECT_EQ(parse_load_range("0.5:0.6"), std::make_pair(0.5, 0.6));
}

TEST(LoadRange, RefusesAnythingButZeroBelowLoBelowHi) {
  for (const std::string bad : {"10", ":10", "10:", "0:10", "-1:10", "10:10", "20:10", "1:inf", "nan:1", "1:2x"}) {
    EXPECT_EQ(testing::error_message_of<UsageError>([&] { parse_load_range(bad); }),
              "--range '" + bad + "': expected LO:HI with 0 < LO < HI");
  }
}

}  // namespace
}  // namespace shellfrag::match
