#include "shellfrag/sweep/criticality_options_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag::sweep {
namespace {

std::string usage_error_of(CriticalityOptions o) {
  return testing::error_message_of<UsageError>([&] { resolve_criticality_options(o); });
}

TEST(CriticalityOptionsCheck, TheDefaultsPassAndLeaveTheBracketAutomatic) {
  CriticalityOptions o;
  resolve_criticality_options(o);
  EXPECT_TRUE(std::isnan(o.critical.bracket_low));
  EXPECT_TRUE(std::isnan(o.critical.bracket_high));
}

TEST(CriticalityOptionsCheck, ReadsTheBracket) {
  CriticalityOptions o;
  o.bracket_text = "400:6e2";
  resolve_criticality_options(o);
  EXPECT_EQ(o.critical.bracket_low, 400);
  EXPECT_EQ(o.critical.bracket_high, 600);
}

TEST(CriticalityOptionsCheck, NamesTheOptionOutOfRange) {
  CriticalityOptions o;
  o.bracket_text = "400";
  EXPECT_EQ(usage_error_of(o), "--bracket 400: expected LO:HI, two numbers (e.g. 400:600)");
  o.bracket_text = "400:x";
  EXPECT_EQ(usage_error_of(o), "--bracket 400:x: expected LO:HI, two numbers (e.g. 400:600)");
  o.bracket_text = "600:400";
  EXPECT_EQ(usage_error_of(o), "--bracket 600:400: LO must be below HI");
  o = {};
  o.bootstrap = 100001;
  EXPECT_EQ(usage_error_of(o), "--bootstrap 100001: at most 100000");
  o = {};
  o.critical.window = 0;
  EXPECT_EQ(usage_error_of(o), "--window 0: must be > 0");
  o = {};
  o.bins_per_decade = 101;
  EXPECT_EQ(usage_error_of(o), "--bins-per-decade 101: allowed (0, 100]");
  o = {};
  o.min_nodes = -1;
  EXPECT_EQ(usage_error_of(o), "--min-nodes -1: must be >= 0");
  o = {};
  o.tau_max_u = NAN;
  EXPECT_EQ(usage_error_of(o), "--tau-max-u nan: must be > 0");
}

}  // namespace
}  // namespace shellfrag::sweep
