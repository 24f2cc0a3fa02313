#include "shellfrag/core/json_fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <tuple>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

struct Row {
  std::string name;
  int level = 0;
  std::int64_t steps = 0;
  double dt = 0.0;
  bool converged = false;
};

constexpr auto row_fields =
    std::tuple{json_field("name", &Row::name), json_field("level", &Row::level), json_field("steps", &Row::steps),
               json_field("dt", &Row::dt), json_field("converged", &Row::converged)};

std::string written(const Row& row) {
  std::ostringstream text;
  JsonWriter json(text);
  json.begin_object();
  write_json_fields(json, row, row_fields);
  json.end_object();
  return text.str();
}

TEST(JsonFields, WritesEachMemberUnderItsKeyInTheTablesOrder) {
  const Row row{"gear", 3, 12345678901, 3e-7, true};
  EXPECT_EQ(written(row),
            "{\n  \"name\": \"gear\",\n  \"level\": 3,\n  \"steps\": 12345678901,\n  \"dt\": 3e-07,\n"
            "  \"converged\": true\n}\n");
}

TEST(JsonFields, ReadsBackWhatItWroteAndNonFiniteAsNaN) {
  const Row row{"verlet", -2, 7, NAN, false};
  Row back;
  read_json_fields(parse_json(written(row), "<test>"), back, row_fields);
  EXPECT_EQ(back.name, "verlet");
  EXPECT_EQ(back.level, -2);
  EXPECT_EQ(back.steps, 7);
  EXPECT_TRUE(std::isnan(back.dt));  // written as null
  EXPECT_FALSE(back.converged);
}

TEST(JsonFields, AMissingOrMistypedKeyIsAnInputErrorNamingIt) {
  Row back;
  const std::string missing = testing::error_message_of<InputError>([&] {
    read_json_fields(parse_json(R"({"name":"gear","level":1,"steps":2,"dt":0.5})", "<test>"), back, row_fields);
  });
  EXPECT_NE(missing.find("converged"), std::string::npos) << missing;
  const std::string mistyped = testing::error_message_of<InputError>([&] {
    read_json_fields(parse_json(R"({"name":3,"level":1,"steps":2,"dt":0.5,"converged":true})", "<test>"), back,
                     row_fields);
  });
  EXPECT_NE(mistyped.find("string"), std::string::npos) << mistyped;
}

}  // namespace
}  // namespace shellfrag
