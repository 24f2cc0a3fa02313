// The criticality analysis of a sweep's results and its record: an abrupt synthetic pressure
// sweep (whole shells below P_c, a largest piece falling as a power law above it) is found
// abrupt between the right control values, and criticality.json and its CSV tables hold what
// the analysis found.
#include "shellfrag/sweep/criticality_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "shellfrag/core/json_value.hpp"
#include "shellfrag/sweep/criticality_json.hpp"

namespace shellfrag::sweep {
namespace {

constexpr double kCritical = 1000.0;  // Pa

// Shells of 1 kg and 1000 nodes of 1 g: whole below P_c; above, a largest piece of
// 2 (P0 - P_c)^-0.66 (capped at 0.9) and the rest in pieces whose size falls with P0.
SweepResults synthetic_pressure_sweep() {
  SweepResults r;
  r.loading = sim::Loading::pressure;
  r.nodes = 1000;
  const std::vector<double> grid{600, 700, 800, 900, 980, 1020, 1050, 1100, 1200, 1400, 1700, 2200, 3000};
  for (const double p : grid) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SweepEvent e;
      e.control = p;
      e.seed = seed;
      e.total_mass = 1.0;
      e.resolution_limit = 1e-3;
      e.file = "pressure-" + std::to_string(static_cast<int>(p)) + "_seed-" + std::to_string(seed) + ".h5";
      if (p < kCritical) {
        e.masses = {1.0};
      } else {
        const double largest = std::min(0.9, 2.0 * std::pow(p - kCritical, -0.66) * (1.0 + 0.01 * seed));
        e.masses.push_back(largest);
        double left = 1.0 - largest;
        // Pieces of 1 to 40 nodes, more of the small ones the higher the load.
        for (int k = 0; left > 1e-3; ++k) {
          const double piece = std::min(left, 1e-3 * (1 + (k * 7 + static_cast<int>(seed)) % 40) * 1000.0 / p);
          e.masses.push_back(piece);
          left -= piece;
        }
      }
      r.events.push_back(std::move(e));
    }
  }
  return r;
}

TEST(CriticalityAnalysis, AnAbruptSweepIsFoundAbruptAtItsJump) {
  const SweepResults results = synthetic_pressure_sweep();
  CriticalityOptions options;
  options.bootstrap = 20;
  const CriticalityAnalysis a = analyse_criticality(results, options);
  EXPECT_EQ(a.averages.size(), 13u);
  EXPECT_EQ(a.fit.transition, TransitionKind::abrupt);
  EXPECT_GT(a.fit.critical, 980.0);
  EXPECT_LE(a.fit.critical, 1020.0);
  // Each seed drops furthest from 980 to 1050 Pa, the widest pair within 10% of the load.
  EXPECT_NEAR(a.jumps.drop.mean, 1.0 - a.averages[6].largest_fraction.mean, 0.01);
  EXPECT_EQ(a.collapse_options.min_mass, 3.0 / 1000.0);  // --min-nodes 3 of N = 1000
  EXPECT_TRUE(a.mle.fit.has_value() || !a.mle.error.empty());
}

TEST(CriticalityAnalysis, TheRecordHoldsWhatTheAnalysisFound) {
  const SweepResults results = synthetic_pressure_sweep();
  CriticalityOptions options;
  options.bootstrap = 20;
  options.bracket_text = "";
  const CriticalityAnalysis a = analyse_criticality(results, options);
  const std::string text = criticality_json(results, a, options, {"sweep-folder", "shellfrag criticality x"});
  ASSERT_EQ(text.back(), '\n');
  const JsonValue doc = parse_json(text, "criticality.json");
  EXPECT_EQ(doc["folder"].string(), "sweep-folder");
  EXPECT_EQ(doc["command"].string(), "shellfrag criticality x");
  EXPECT_EQ(doc["options"]["bracket"].string(), "automatic");
  EXPECT_EQ(doc["options"]["window"].string(), "inf");
  EXPECT_EQ(doc["load"].string(), "pressure");
  EXPECT_EQ(doc["unit"].string(), "Pa");
  EXPECT_EQ(doc["run_files"].number(), 39.0);
  EXPECT_EQ(doc["files"].array().size(), 39u);
  EXPECT_EQ(doc["controls"].array().size(), a.averages.size());
  EXPECT_EQ(doc["controls"].array()[5]["largest_fraction"]["mean"].number(), a.averages[5].largest_fraction.mean);
  EXPECT_EQ(doc["critical"]["value"].number(), a.fit.critical);
  EXPECT_EQ(doc["critical"]["error"].number_or_nan(), a.critical_error);
  EXPECT_EQ(doc["transition"]["kind"].string(), "abrupt");
  EXPECT_EQ(doc["exponents"]["alpha"]["paper"].number(), 0.66);
  EXPECT_TRUE(doc["exponents"]["beta"]["paper"].is_null());  // the paper gives no beta under pressure
  EXPECT_EQ(doc["collapse"]["paper_tau"].number(), 1.55);
  EXPECT_EQ(doc["collapse"]["curves"].array().size(), a.collapse.curves.size());

  // The tables: a provenance comment, a header and one row per control value or bin.
  const auto lines = [](const std::string& s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
  };
  const std::string controls = criticality_controls_csv(a, "cmd");
  EXPECT_EQ(controls.rfind("# derived from criticality.json; ", 0), 0u);
  EXPECT_EQ(lines(controls), 2 + a.averages.size());
  std::size_t bins = 0;
  for (const auto& c : a.collapse.curves) bins += c.u.size();
  EXPECT_EQ(lines(criticality_collapse_csv(a, "cmd")), 2 + bins);
}

TEST(CriticalityAnalysis, PaperExponentsByLoading) {
  EXPECT_EQ(paper_exponent("tau", sim::Loading::impact), 1.35);
  EXPECT_EQ(paper_exponent("tau", sim::Loading::pressure), 1.55);
  EXPECT_EQ(paper_exponent("gamma", sim::Loading::impact), 0.79);
  EXPECT_TRUE(std::isnan(paper_exponent("beta", sim::Loading::pressure)));
  EXPECT_TRUE(std::isnan(paper_exponent("zeta", sim::Loading::impact)));
}

}  // namespace
}  // namespace shellfrag::sweep
