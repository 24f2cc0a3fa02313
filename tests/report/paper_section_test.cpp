// The "Reproducing the paper" table from hand-made criticality records (the fields the table
// reads).
#include "shellfrag/report/paper_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/sweep/criticality_json.hpp"
#include "support/error_message.hpp"

namespace shellfrag::report {
namespace {

sweep::CriticalityRecord study(sim::Loading loading, TransitionKind kind, double alpha, double alpha_error) {
  sweep::CriticalityRecord r;
  r.loading = loading;
  r.nodes = 6000;
  auto& a = r.analysis;
  a.fit.transition = kind;
  a.fit.critical = 1752;
  a.critical_error = 1.7;
  a.fit.alpha = alpha;
  a.bootstrap.alpha.sd = alpha_error;
  a.fit.beta = 0.31;  // its error unknown (NaN)
  a.fit.gamma = 0.96;
  a.bootstrap.gamma.sd = 0.02;
  a.collapse.delta = 2.13;
  a.collapse_bootstrap.delta_sd = 0.03;  // tau of the collapse not measured (NaN)
  BoundedPowerLawFit mle;
  mle.tau = 1.73;
  mle.tau_err = 0.04;
  a.mle.fit = mle;
  return r;
}

TEST(PaperSection, RowsPutOursBesideThePapersWithTheDifferenceInSigmas) {
  const auto impact = study(sim::Loading::impact, TransitionKind::continuous, 0.70, 0.03);
  const auto pressure = study(sim::Loading::pressure, TransitionKind::continuous, 0.43, 0.06);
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
  const auto impact = study(sim::Loading::impact, TransitionKind::continuous, 0.7, 0.03);
  const std::string message =
      testing::error_message_of<InputError>([&] { (void)paper_section(impact, "i.json", impact, "second.json"); });
  EXPECT_NE(message.find("second.json: not the criticality.json of a pressure sweep"), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag::report
