#include "shellfrag/core/whole_number.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shellfrag {
namespace {

TEST(WholeNumber, ReadsTheWholeText) {
  EXPECT_EQ(parse_whole_number("5"), 5.0);
  EXPECT_EQ(parse_whole_number("-2.5e3"), -2500.0);
  EXPECT_EQ(parse_whole_number(" 0.1"), 0.1);  // leading blanks, as std::stod
}

TEST(WholeNumber, RefusesTrailingTextAndNonNumbers) {
  EXPECT_FALSE(parse_whole_number(""));
  EXPECT_FALSE(parse_whole_number("5x"));
  EXPECT_FALSE(parse_whole_number("5 "));
  EXPECT_FALSE(parse_whole_number("abc"));
  EXPECT_FALSE(parse_whole_number("1e999"));  // out of range: std::stod throws
}

TEST(WholeNumber, ReturnsNotFiniteValuesForTheCallerToJudge) {
  EXPECT_TRUE(std::isinf(*parse_whole_number("inf")));
  EXPECT_TRUE(std::isnan(*parse_whole_number("nan")));
}

}  // namespace
}  // namespace shellfrag
