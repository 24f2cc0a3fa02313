#include "shellfrag/sim/numerics_scenes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::sim {
namespace {

constexpr const char* impact = "[load]\nkind = \"impact\"\nenergy = 100.0\n";

TEST(NumericsScenes, ReadsEveryFileWithTheOverridesAndNamesItByItsStem) {
  testing::TempDir dir;
  testing::write_file(dir / "a.toml", impact);
  testing::write_file(dir / "b.toml", impact);
  const auto scenes = read_numerics_scenes({(dir / "a.toml").string(), (dir / "b.toml").string()}, {"seed=7"});
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].file, (dir / "a.toml").string());
  EXPECT_EQ(scenes[0].name, "a");
  EXPECT_EQ(scenes[1].name, "b");
  EXPECT_EQ(scenes[1].scene.seed, 7u);
  EXPECT_NE(scenes[1].resolved.find("seed = 7"), std::string::npos) << scenes[1].resolved;
}

TEST(NumericsScenes, TwoFilesOfOneNameWouldClash) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "x");
  testing::write_file(dir / "a.toml", impact);
  testing::write_file(dir / "x" / "a.toml", impact);
  const std::string message = testing::error_message_of<UsageError>([&] {
    read_numerics_scenes({(dir / "a.toml").string(), (dir / "x" / "a.toml").string()}, {});
  });
  EXPECT_EQ(message, "two scenes named 'a' (their tables would clash)");
}

TEST(NumericsScenes, ABadSceneIsAnInputError) {
  testing::TempDir dir;
  testing::write_file(dir / "a.toml", impact);
  EXPECT_THROW(read_numerics_scenes({(dir / "a.toml").string()}, {"no_such_key=1"}), InputError);
  EXPECT_THROW(read_numerics_scenes({(dir / "missing.toml").string()}, {}), InputError);
}

}  // namespace
}  // namespace shellfrag::sim
