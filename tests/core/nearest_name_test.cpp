#include "shellfrag/core/nearest_name.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace shellfrag {
namespace {

TEST(EditDistance, ClassicExamples) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(NearestName, SuggestsTheClosePlausibleTypo) {
  const std::vector<std::string> keys{"mesh.nodes", "mesh.radius", "material.young_modulus"};
  EXPECT_EQ(nearest_name("mesh.nodez", keys), "mesh.nodes");
  EXPECT_EQ(nearest_name("mesh.raduis", keys), "mesh.radius");
  EXPECT_EQ(did_you_mean("mesh.nodez", keys), " (did you mean 'mesh.nodes'?)");
}

TEST(NearestName, SuggestsNothingWhenNothingIsClose) {
  const std::vector<std::string> keys{"--output", "--group"};
  EXPECT_FALSE(nearest_name("--temperature", keys).has_value());
  EXPECT_EQ(did_you_mean("--temperature", keys), "");
  EXPECT_FALSE(nearest_name("x", std::vector<std::string>{}).has_value());
}

}  // namespace
}  // namespace shellfrag
