// The double-quoted literals of TOML and gnuplot: quote and backslash escaped, nothing else.
#include "shellfrag/core/backslash_quoted.hpp"

#include <gtest/gtest.h>

namespace shellfrag {
namespace {

TEST(BackslashQuoted, EscapesTheQuoteAndTheBackslashOnly) {
  EXPECT_EQ(backslash_quoted("sans,11"), "\"sans,11\"");
  EXPECT_EQ(backslash_quoted("a\"b\\c, it's\n"), "\"a\\\"b\\\\c, it's\n\"");  // a newline stays as it is
}

}  // namespace
}  // namespace shellfrag
