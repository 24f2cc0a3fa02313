// report_document / write_report: sections assembled in order, every section's numbers in the
// JSON under its id, markup escaped, nothing left behind on failure; base64.
#include "shellfrag/report/report_document.hpp"

#include <gtest/gtest.h>

#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/report/base64.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::report {
namespace {

std::vector<ReportSection> two_sections() {
  ReportSection a{"fits", "Fits <&> tau", "<p>tau = 1.35</p>", [](JsonWriter& w) {
                    w.begin_object();
                    w.key("tau").value(1.35);
                    w.end_object();
                  }};
  ReportSection b{"extra-2", "Extra", "<p>none</p>", nullptr};
  return {a, b};
}

TEST(ReportDocument, SectionsInOrderWithTheirNumbers) {
  const ReportDocument d =
      report_document({"T <1>", "sub & title", "shellfrag x", "shellfrag report -o r"}, two_sections());
  EXPECT_NE(d.html.find("<title>T &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(d.html.find("<h2>Fits &lt;&amp;&gt; tau</h2>"), std::string::npos);
  EXPECT_LT(d.html.find("id=\"fits\""), d.html.find("id=\"extra-2\""));
  EXPECT_NE(d.html.find("href=\"#extra-2\""), std::string::npos);
  // Self-contained: no script, no external style sheet, nothing fetched.
  EXPECT_EQ(d.html.find("<script"), std::string::npos);
  EXPECT_EQ(d.html.find("<link"), std::string::npos);
  EXPECT_EQ(d.html.find("http"), std::string::npos);
  const JsonValue j = parse_json(d.json, "report.json");
  EXPECT_EQ(j["title"].string(), "T <1>");
  EXPECT_EQ(j["command"].string(), "shellfrag report -o r");
  ASSERT_EQ(j["sections"].array().size(), 2U);
  EXPECT_EQ(j["sections"].array()[1].string(), "extra-2");
  EXPECT_EQ(j["numbers"]["fits"]["tau"].number(), 1.35);
  EXPECT_TRUE(j["numbers"]["extra-2"].is_null());
}

TEST(ReportDocument, BadSectionIdsAreRefused) {
  auto s = two_sections();
  s[1].id = "fits";
  EXPECT_THROW((void)report_document({}, s), std::invalid_argument);
  s[1].id = "Bad Id";
  EXPECT_THROW((void)report_document({}, s), std::invalid_argument);
}

TEST(WriteReport, BothFilesOrNeither) {
  testing::TempDir dir;
  const ReportDocument d = report_document({"T", "", "v", "c"}, two_sections());
  write_report(dir / "out" / "deeper", d);
  EXPECT_EQ(testing::read_file(dir / "out" / "deeper" / "report.html"), d.html);
  EXPECT_EQ(testing::read_file(dir / "out" / "deeper" / "report.json"), d.json);
  // A file where the folder should be: an error, and nothing written anywhere.
  testing::write_file(dir / "plain", "x");
  EXPECT_THROW(write_report(dir / "plain", d), InputError);
  EXPECT_EQ(testing::read_file(dir / "plain"), "x");
  EXPECT_EQ(dir.entry_count(), 2U);
}

TEST(Base64, Rfc4648Vectors) {
  const auto b = [](const std::string& s) {
    return base64(std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
  };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foob"), "Zm9vYg==");
  EXPECT_EQ(b("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
  const unsigned char high[] = {0xff, 0xfe, 0x00};
  EXPECT_EQ(base64(high), "//4A");
}

}  // namespace
}  // namespace shellfrag::report
