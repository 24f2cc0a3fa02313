#include "shellfrag/core/number_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cerrno>
#include <charconv>
#include <limits>
#include <random>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

TEST(ShortestDecimal, ShortFormsAndSpecialValues) {
  EXPECT_EQ(shortest_decimal(0.1), "0.1");
  EXPECT_EQ(shortest_decimal(-5.0), "-5");
  EXPECT_EQ(shortest_decimal(1e-9), "1e-09");
  EXPECT_EQ(shortest_decimal(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(shortest_decimal(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(ShortestDecimal, ReadsBackToTheSameDouble) {
  std::mt19937_64 engine(5);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::bit_cast<double>(engine() & 0x7FEF'FFFF'FFFF'FFFFull);  // finite, >= 0
    const std::string text = shortest_decimal(x);
    double back = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, x) << text;
  }
}

TEST(ErrnoReason, NamesTheSystemErrorOrNothing) {
  errno = ENOSPC;
  EXPECT_EQ(errno_reason(), ": No space left on device");
  errno = 0;
  EXPECT_EQ(errno_reason(), "");
}

TEST(NumberText, SignificantRoundsForPeople) {
  EXPECT_EQ(significant(0.8154779487674482), "0.8155");
  EXPECT_EQ(significant(1566600.0), "1.567e+06");
  EXPECT_EQ(significant(0.0058296963, 2), "0.0058");
  EXPECT_EQ(significant(2500.0), "2500");
}

}  // namespace
}  // namespace shellfrag
