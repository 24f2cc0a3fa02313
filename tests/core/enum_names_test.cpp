#include "shellfrag/core/enum_names.hpp"

#include <gtest/gtest.h>

#include <span>
#include <string>
#include <vector>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

enum class Colour { red, green, blue };
constexpr EnumNames<Colour, 3> colour_names{{{"red", Colour::red}, {"green", Colour::green}, {"blue", Colour::blue}}};

TEST(EnumNames, NameAndValueAreEachOthersInverse) {
  for (const auto& [name, value] : colour_names) {
    EXPECT_EQ(name_in(colour_names, value), name);
    EXPECT_EQ(value_in(colour_names, name), value);
  }
  static_assert(name_in(colour_names, Colour::green) == "green");  // usable at compile time
  EXPECT_FALSE(value_in(colour_names, "Red").has_value());         // names are exact
  EXPECT_FALSE(value_in(colour_names, "").has_value());
  EXPECT_EQ(name_in(colour_names, static_cast<Colour>(7)), "?");
}

TEST(EnumNames, ListsTheNamesInTheTablesOrder) {
  EXPECT_EQ(names_of(colour_names), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(joined_names(colour_names), "red, green, blue");
  EXPECT_EQ(joined_names(colour_names, " | "), "red | green | blue");
}

TEST(EnumNames, APartOfATableIsATableToo) {
  const auto warm = std::span(colour_names).first<2>();
  EXPECT_EQ(joined_names(warm), "red, green");
  EXPECT_FALSE(value_in(warm, "blue").has_value());
  EXPECT_EQ(name_in(warm, Colour::blue), "?");
}

TEST(EnumNames, ConfigChoosesByTheTableAndNamesTheChoicesWhenWrong) {
  Config config = Config::from_string("paint = 'blue'\n", "<string>");
  EXPECT_EQ(config.choose("paint", colour_names, Colour::red), Colour::blue);
  EXPECT_EQ(config.choose("frame", colour_names, Colour::green), Colour::green);  // absent: the fallback
  EXPECT_NE(config.resolved().find("frame = 'green'"), std::string::npos) << config.resolved();

  Config wrong = Config::from_string("paint = 'purple'\n", "scene.toml");
  const std::string message =
      testing::error_message_of<InputError>([&] { (void)wrong.choose("paint", colour_names, Colour::red); });
  EXPECT_NE(message.find("'purple' is not one of: red, green, blue"), std::string::npos) << message;
  EXPECT_NE(message.find("scene.toml"), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag
