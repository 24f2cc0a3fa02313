// The "Reproducing the paper" table from hand-made criticality.json documents (the fields
// `shellfrag criticality` writes that the table reads).
#include "shellfrag/report/paper_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"

namespace shellfrag::report {
namespace {

std::string study(const std::string& load, const std::string& kind, double alpha, double alpha_error) {
  const std::string e = R"({"value": )" + std::to_string(alpha) + R"(, "error": )" + std::to_string(alpha_error) + "}";
  return R"({"load": ")" + load + R"(", "nodes": 6000, "unit": "J", "transition": {"kind": ")" + kind +
         R"("}, "critical": {"value": 1752, "error": 1.7}, "exponents": {"alpha": )" + e +
         R"(, "beta": {"value": 0.31, "error": null}, "gamma": {"value": 0.96, "error": 0.02}},
         "collapse": {"delta": 2.13, "delta_error": 0.03, "tau": null, "tau_error": null},
         "tau_mle": {"tau": 1.73, "tau_err": 0.04}})";
}

TEST(PaperSection, RowsPutOursBesideThePapersWithTheDifferenceInSigmas) {
  const JsonValue impact = parse_json(study("impact", "continuous", 0.70, 0.03), "i.json");
  const JsonValue pressure = parse_json(study("pressure", "continuous", 0.43, 0.06), "p.json");
  const auto rows = paper_rows(impact, pressure);
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_EQ(rows[0].quantity, "alpha (impact)");
  EXPECT_DOUBLE_EQ(rows[0].paper, 0.66);
  EXPECT_NEAR(rows[0].sigmas(), (0.70 - 0.66) / std::hypot(0.03, 0.02), 1e-12);
  EXPECT_NEAR(rows[1].sigmas(), (0.31 - 0.5) / 0.02, 1e-12);  // no error of ours: the paper's alone
  EXPECT_TRUE(std::isnan(rows[7].ours));                      // tau from the collapse not measured
  EXPECT_TRUE(std::isnan(rows[7].sigmas()));
  const ReportSection s = paper_section(impact, "i.json", pressure, "p.json");
  EXPECT_EQ(s.id, "paper");
  EXPECT_NE(s.html.find("<td>transition (impact)</td><td>continuous</td><td>continuous</td><td>agrees"),
            std::string::npos)
      << s.html;
  EXPECT_NE(s.html.find("<td>transition (pressure)</td><td>abrupt</td><td>continuous</td><td>differs"),
            std::string::npos);
  EXPECT_NE(s.html.find("<td>tau (impact, collapse)</td><td>1.35 &plusmn; 0.03</td><td>-</td><td>-</td>"),
            std::string::npos);
}

TEST(PaperSection, ALoadMixUpNamesTheFile) {
  const JsonValue impact = parse_json(study("impact", "continuous", 0.7, 0.03), "i.json");
  try {
    (void)paper_section(impact, "i.json", impact, "second.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("second.json: not the criticality.json of a pressure sweep"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace shellfrag::report
