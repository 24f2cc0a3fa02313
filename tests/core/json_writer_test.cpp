#include "shellfrag/core/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "support/json_parse.hpp"

namespace shellfrag {
namespace {

using testing::JsonParser;

// objects() writes what the array, object and key calls by hand write.
TEST(JsonWriter, ObjectsIsOneObjectPerItem) {
  struct Point {
    double x;
    int n;
  };
  const std::vector<Point> points{{0.5, 1}, {2.0, 3}};
  std::ostringstream by_hand, with_objects;
  JsonWriter a(by_hand), b(with_objects);
  a.begin_object().key("points").begin_array();
  for (const Point& p : points) a.begin_object().key("x").value(p.x).key("n").value(p.n).end_object();
  a.end_array().key("none").begin_array().end_array().end_object();
  b.begin_object().key("points").objects(points, [&](const Point& p) { b.key("x").value(p.x).key("n").value(p.n); });
  b.key("none").objects(std::vector<Point>{}, [](const Point&) {});
  b.end_object();
  EXPECT_TRUE(b.complete());
  EXPECT_EQ(with_objects.str(), by_hand.str());
}

TEST(JsonWriter, WritesNestedValuesThatParseBack) {
  std::ostringstream out;
  JsonWriter j(out);
  j.begin_object();
  j.key("tau").value(1.35);
  j.key("n").value(std::size_t{12});
  j.key("xmax").value(std::numeric_limits<double>::quiet_NaN());
  j.key("inf").value(std::numeric_limits<double>::infinity());
  j.key("ok").value(true);
  j.key("list").begin_array().value(0.1).value(-2.5e-300).value(1e300).end_array();
  j.key("empty").begin_array().end_array();
  const std::vector<double> numbers{3.0, std::numeric_limits<double>::quiet_NaN(), 0.25};
  j.key("values").values(numbers);
  j.key("no_values").values({});
  j.key("none").begin_object().end_object();
  j.key("text").value("a\"b\\c\nd\te\x01");
  j.end_object();
  EXPECT_TRUE(j.complete());
  const auto doc = JsonParser::parse(out.str());
  EXPECT_EQ(doc["tau"].number(), 1.35);
  EXPECT_EQ(doc["n"].number(), 12.0);
  EXPECT_TRUE(doc["xmax"].is_null());
  EXPECT_TRUE(doc["inf"].is_null());
  EXPECT_TRUE(doc["ok"].boolean());
  ASSERT_EQ(doc["list"].array().size(), 3u);
  // Shortest round-trip decimals read back to the same doubles.
  EXPECT_EQ(doc["list"].array()[0].number(), 0.1);
  EXPECT_EQ(doc["list"].array()[1].number(), -2.5e-300);
  EXPECT_EQ(doc["list"].array()[2].number(), 1e300);
  EXPECT_TRUE(doc["empty"].array().empty());
  ASSERT_EQ(doc["values"].array().size(), 3u);
  EXPECT_EQ(doc["values"].array()[0].number(), 3.0);
  EXPECT_TRUE(doc["values"].array()[1].is_null());
  EXPECT_EQ(doc["values"].array()[2].number(), 0.25);
  EXPECT_TRUE(doc["no_values"].array().empty());
  EXPECT_TRUE(doc["none"].object().empty());
  EXPECT_EQ(doc["text"].string(), "a\"b\\c\nd\te\x01");
}

TEST(JsonWriter, QuotesControlCharactersAsUnicodeEscapes) {
  EXPECT_EQ(json_quoted("x\x1fy"), "\"x\\u001fy\"");
  EXPECT_EQ(json_quoted("\xc3\xa9"), "\"\xc3\xa9\"");  // UTF-8 passes through
}

TEST(JsonWriter, MisuseIsALogicError) {
  std::ostringstream out;
  JsonWriter j(out);
  EXPECT_THROW(j.key("x"), std::logic_error);
  j.begin_object();
  EXPECT_THROW(j.value(1.0), std::logic_error);  // a key is due
  EXPECT_THROW(j.end_array(), std::logic_error);
  j.key("a");
  EXPECT_THROW(j.end_object(), std::logic_error);  // key without value
  j.value(1.0);
  j.end_object();
  EXPECT_THROW(j.begin_object(), std::logic_error);  // a second root
}

TEST(JsonParse, RejectsInvalidJson) {
  for (const char* bad : {"{", "[1,]", "{\"a\":NaN}", "{a:1}", "[1] x", "\"\\q\"", "01", "[Infinity]"}) {
    EXPECT_THROW(JsonParser::parse(bad), std::runtime_error) << bad;
  }
}

}  // namespace
}  // namespace shellfrag
