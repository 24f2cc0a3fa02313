#include "shellfrag/core/json_value.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

std::string error_of(const std::string& text) {
  return testing::error_message_of<InputError>([&] { (void)parse_json(text, "in.json"); });
}

TEST(JsonValue, ParsesEveryKind) {
  const JsonValue doc =
      parse_json(R"({"a": [1, -2.5e-3, 0], "s": "x\"\\\/\n\u00e9\ud83d\ude00", "t": true, "f": false, "n": null,
                     "o": {}})",
                 "in.json");
  ASSERT_EQ(doc["a"].array().size(), 3u);
  EXPECT_EQ(doc["a"].array()[1].number(), -2.5e-3);
  EXPECT_EQ(doc["s"].string(), "x\"\\/\n\xC3\xA9\xF0\x9F\x98\x80");  // é and U+1F600 as UTF-8
  EXPECT_TRUE(doc["t"].boolean());
  EXPECT_FALSE(doc["f"].boolean());
  EXPECT_TRUE(doc["n"].is_null());
  EXPECT_TRUE(std::isnan(doc["n"].number_or_nan()));
  EXPECT_EQ(doc["a"].array()[0].number_or_nan(), 1.0);
  EXPECT_TRUE(doc["o"].object().empty());
  EXPECT_TRUE(doc.has("o"));
  EXPECT_FALSE(doc.has("missing"));
  EXPECT_FALSE(doc["a"].has("x"));  // not an object: no members
}

TEST(JsonValue, NumbersReadBackExactly) {
  const JsonValue doc = parse_json("[0.1, 1e300, 5e-324, 1e-400, 123456789012345678]", "in.json");
  EXPECT_EQ(doc.array()[0].number(), 0.1);
  EXPECT_EQ(doc.array()[1].number(), 1e300);
  EXPECT_EQ(doc.array()[2].number(), 5e-324);
  EXPECT_EQ(doc.array()[3].number(), 0.0);  // underflow reads as zero
  EXPECT_EQ(doc.array()[4].number(), 123456789012345678.0);
}

TEST(JsonValue, InvalidTextNamesSourceAndOffset) {
  EXPECT_EQ(error_of("[1, 2,]"), "in.json: invalid JSON at byte 6: expected a value");
  EXPECT_EQ(error_of("{\"a\": 1} x"), "in.json: invalid JSON at byte 9: trailing characters");
  EXPECT_NE(error_of("[NaN]").find("expected a value"), std::string::npos);
  EXPECT_NE(error_of("{a: 1}").find("expected a key in quotes"), std::string::npos);
  EXPECT_NE(error_of("[1e999]").find("number out of range"), std::string::npos);
  EXPECT_NE(error_of("[01]").find("expected ',' or ']'"), std::string::npos);
  EXPECT_NE(error_of("[1.]").find("digit after '.'"), std::string::npos);
  EXPECT_NE(error_of("\"\\x\"").find("bad escape"), std::string::npos);
  EXPECT_NE(error_of("\"\\ud800\"").find("unpaired surrogate"), std::string::npos);
  EXPECT_NE(error_of("\"a\nb\"").find("control character"), std::string::npos);
  EXPECT_NE(error_of("").find("unexpected end"), std::string::npos);
  EXPECT_NE(error_of(std::string(600, '[')).find("nested too deeply"), std::string::npos);
}

TEST(JsonValue, WrongKindAndMissingKeyAreInputErrors) {
  const JsonValue doc = parse_json(R"({"tau": "1.3"})", "in.json");
  EXPECT_EQ(testing::error_message_of<InputError>([&] { (void)doc["tau"].number(); }),
            "JSON: expected a number, found string");
  EXPECT_EQ(testing::error_message_of<InputError>([&] { (void)doc["xmin"]; }), "JSON: no key \"xmin\"");
  EXPECT_THROW((void)doc.array(), InputError);
}

}  // namespace
}  // namespace shellfrag
