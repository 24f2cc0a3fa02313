#include "shellfrag/core/config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using testing::error_message_of;

constexpr const char* scene = R"(
[mesh]
nodes = 2000
radius = 1.0
[material]
young_modulus = 1e9
)";

TEST(Config, ReadsValuesAndFallsBackToDefaults) {
  Config config = Config::from_string(scene, "scene.toml");
  EXPECT_EQ(config.integer("mesh.nodes", 100, 4, 10'000'000), 2000);
  EXPECT_DOUBLE_EQ(config.number("mesh.radius", 5.0, NumberRange::positive()), 1.0);
  EXPECT_DOUBLE_EQ(config.number("material.young_modulus", 0.0, NumberRange::positive()), 1e9);
  EXPECT_DOUBLE_EQ(config.number("material.density", 1300.0, NumberRange::positive()), 1300.0);
  EXPECT_TRUE(config.boolean("output.snapshots", false) == false);
  EXPECT_NO_THROW(config.finish());
}

TEST(Config, IntegerIsAcceptedWhereANumberIsExpected) {
  Config config = Config::from_string("radius = 2", "s.toml");
  EXPECT_DOUBLE_EQ(config.number("radius", 1.0), 2.0);
}

TEST(Config, UnknownKeyIsRejectedWithTheNearestKnownKey) {
  Config config = Config::from_string("[mesh]\nnodez = 2000\n", "scene.toml");
  config.integer("mesh.nodes", 100, 4, 1'000'000);
  const std::string message = error_message_of<InputError>([&] { config.finish(); });
  EXPECT_NE(message.find("scene.toml"), std::string::npos) << message;
  EXPECT_NE(message.find("'mesh.nodez'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'mesh.nodes'"), std::string::npos) << message;
}

TEST(Config, OutOfRangeValueNamesKeyValueAndRange) {
  Config config = Config::from_string("[material]\nyoung_modulus = -5\n", "scene.toml");
  const std::string message =
      error_message_of<InputError>([&] { config.number("material.young_modulus", 1e9, NumberRange::positive()); });
  EXPECT_NE(message.find("scene.toml: key 'material.young_modulus' = -5"), std::string::npos) << message;
  EXPECT_NE(message.find("(0, inf)"), std::string::npos) << message;
}

TEST(Config, WrongTypeIsRejected) {
  Config config = Config::from_string("nodes = \"many\"\nflag = 1\n", "s.toml");
  EXPECT_NE(error_message_of<InputError>([&] { config.integer("nodes", 1, 1, 10); }).find("must be an integer"),
            std::string::npos);
  EXPECT_NE(error_message_of<InputError>([&] { config.boolean("flag", false); }).find("true or false"),
            std::string::npos);
}

TEST(Config, ChoiceRejectsUnknownValueWithSuggestion) {
  const std::vector<std::string> integrators{"gear", "verlet"};
  Config config = Config::from_string("integrator = \"verlett\"\n", "s.toml");
  const std::string message = error_message_of<InputError>([&] { config.choice("integrator", "gear", integrators); });
  EXPECT_NE(message.find("not one of: gear, verlet"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'verlet'"), std::string::npos) << message;
}

TEST(Config, RequiredNumberMissingIsAnError) {
  Config config = Config::empty("s.toml");
  const std::string message = error_message_of<InputError>([&] { config.required_number("load.pressure"); });
  EXPECT_NE(message.find("'load.pressure' is required"), std::string::npos) << message;
}

TEST(Config, SetOverridesFileValuesAndIsValidatedLikeThem) {
  Config config = Config::from_string(scene, "scene.toml");
  config.set("mesh.nodes=500");
  config.set("material.kind = shell");  // bare word: a string
  config.set("new.table.value=0.25");
  EXPECT_EQ(config.integer("mesh.nodes", 1, 4, 10'000), 500);
  EXPECT_EQ(config.text("material.kind", ""), "shell");
  EXPECT_DOUBLE_EQ(config.number("new.table.value", 0.0), 0.25);
  config.number("mesh.radius", 1.0);
  config.number("material.young_modulus", 1.0);
  EXPECT_NO_THROW(config.finish());

  Config typo = Config::from_string(scene, "scene.toml");
  typo.set("mesh.nodess=10");
  typo.integer("mesh.nodes", 1, 4, 10'000);
  typo.number("mesh.radius", 1.0);
  typo.number("material.young_modulus", 1.0);
  const std::string message = error_message_of<InputError>([&] { typo.finish(); });
  EXPECT_NE(message.find("--set mesh.nodess=10"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'mesh.nodes'"), std::string::npos) << message;
}

TEST(Config, MalformedSetIsAUsageError) {
  Config config = Config::empty("s.toml");
  EXPECT_THROW(config.set("no-equals-sign"), UsageError);
  EXPECT_THROW(config.set("=5"), UsageError);
}

// Found by fuzz_config: a bare word with Latin-1 bytes was kept as a string, and the resolved
// configuration then stored other characters than the ones given.
TEST(Config, SetRefusesTextThatIsNotUtf8) {
  Config config = Config::empty("s.toml");
  const std::string message = error_message_of<UsageError>([&] { config.set("name=\"q\"\xA8\xA8"); });
  EXPECT_NE(message.find("--set name: not valid UTF-8"), std::string::npos) << message;
  config.set("name=Kr\xC3\xB6plin");
  EXPECT_EQ(config.text("name", ""), "Kr\xC3\xB6plin");
}

TEST(Config, SyntaxErrorNamesFileLineAndColumn) {
  testing::TempDir dir;
  testing::write_file(dir / "bad.toml", "[mesh]\nnodes = = 3\n");
  const std::string message = error_message_of<InputError>([&] { Config::from_file(dir / "bad.toml"); });
  EXPECT_NE(message.find("bad.toml:2:"), std::string::npos) << message;
  EXPECT_NE(error_message_of<InputError>([&] { Config::from_file(dir / "missing.toml"); }).find("missing.toml"),
            std::string::npos);
}

TEST(Config, ResolvedHoldsEveryValueUsedDefaultsIncluded) {
  Config config = Config::from_string("[mesh]\nnodes = 2000\n", "s.toml");
  config.integer("mesh.nodes", 100, 4, 1'000'000);
  config.number("material.density", 1300.0);
  Config copy = Config::from_string(config.resolved(), "resolved");
  EXPECT_EQ(copy.integer("mesh.nodes", 0, 0, 1'000'000), 2000);
  EXPECT_DOUBLE_EQ(copy.number("material.density", 0.0), 1300.0);
  EXPECT_NO_THROW(copy.finish());
}

TEST(NumberRange, DescribesOpenAndClosedEnds) {
  EXPECT_EQ(NumberRange::positive().describe(), "(0, inf)");
  EXPECT_EQ(NumberRange::closed(0, 1).describe(), "[0, 1]");
  EXPECT_FALSE(NumberRange::positive().contains(0.0));
  EXPECT_TRUE(NumberRange::non_negative().contains(0.0));
  EXPECT_FALSE(NumberRange::any().contains(0.0 / 0.0));
}

}  // namespace
}  // namespace shellfrag
