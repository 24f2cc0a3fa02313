#include "shellfrag/compare/ls_range.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

std::string usage_error_of(const std::string& text) {
  return testing::error_message_of<UsageError>([&] { parse_ls_range(text); });
}

TEST(LsRange, EitherEndMayBeEmpty) {
  EXPECT_EQ(parse_ls_range("2:50"), std::make_pair(2.0, 50.0));
  const auto from = parse_ls_range("2:");
  EXPECT_EQ(from.first, 2.0);
  EXPECT_TRUE(std::isnan(from.second));
  const auto to = parse_ls_range(":50");
  EXPECT_TRUE(std::isnan(to.first));
  EXPECT_EQ(to.second, 50.0);
}

TEST(LsRange, NamesTheProblem) {
  EXPECT_EQ(usage_error_of("2"), "--ls-range '2': expected LO:HI");
  EXPECT_EQ(usage_error_of("-1:5"), "--ls-range '-1:5': expected LO:HI with numbers >= 0 (either may be empty)");
  EXPECT_EQ(usage_error_of("1:inf"), "--ls-range '1:inf': expected LO:HI with numbers >= 0 (either may be empty)");
  EXPECT_EQ(usage_error_of("5:2"), "--ls-range '5:2': LO must be below HI");
  EXPECT_EQ(usage_error_of("5:5"), "--ls-range '5:5': LO must be below HI");
}

}  // namespace
}  // namespace shellfrag
