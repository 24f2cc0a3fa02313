#include "shellfrag/core/display_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shellfrag {
namespace {

TEST(DisplayText, ShortMessagesStayAsTheyAre) {
  EXPECT_EQ(for_display("scene.toml: load.energy = -1: allowed (0, inf)"),
            "scene.toml: load.energy = -1: allowed (0, inf)");
  EXPECT_EQ(for_display(""), "");
}

TEST(DisplayText, LineBreaksBecomeSpaces) { EXPECT_EQ(for_display("first\nsecond line"), "first second line"); }

TEST(DisplayText, LongRunsAreCutToTheirStartAndLength) {
  const std::string run(201, '7');
  EXPECT_EQ(for_display("x = " + run + " is out of range"),
            "x = " + std::string(60, '7') + "...(201 characters) is out of range");
  const std::string kept(200, '7');  // 200 is not yet long
  EXPECT_EQ(for_display(kept), kept);
}

}  // namespace
}  // namespace shellfrag
