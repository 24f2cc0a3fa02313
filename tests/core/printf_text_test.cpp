// printf_text: the same text as printf, whatever its length.
#include "shellfrag/core/printf_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shellfrag {
namespace {

TEST(PrintfText, FormatsAsPrintfDoes) {
  EXPECT_EQ(printf_text("  %-8s %5d %10s|", "gear", 3, "1e-07"), "  gear         3      1e-07|");
  EXPECT_EQ(printf_text("%.3g %lld", 0.0001234, 42LL), "0.000123 42");
  EXPECT_EQ(printf_text("%s", ""), "");
}

TEST(PrintfText, HasNoLengthLimit) {
  const std::string long_word(5000, 'x');
  EXPECT_EQ(printf_text("[%s]", long_word.c_str()), "[" + long_word + "]");
}

}  // namespace
}  // namespace shellfrag
