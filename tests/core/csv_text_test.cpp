// CSV fields: quoted only when needed, quotes doubled; numbers exact, missing ones empty.
#include "shellfrag/core/csv_text.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace shellfrag {
namespace {

TEST(CsvText, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(csv_field("impact-small"), "impact-small");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("carriage\rreturn"), "\"carriage\rreturn\"");
  EXPECT_EQ(csv_field(""), "");
}

TEST(CsvText, NumbersAreExactAndMissingOnesEmpty) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(21000.0), "21000");
  EXPECT_EQ(csv_number(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_EQ(csv_number(-std::numeric_limits<double>::infinity()), "");
}

}  // namespace
}  // namespace shellfrag
