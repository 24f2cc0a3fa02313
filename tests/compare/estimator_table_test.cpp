#include "shellfrag/compare/estimator_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "shellfrag/compare/power_law_fit.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

TEST(EstimatorOptions, TheFirstProblemNamesTheOptionAsTheCallerSpellsIt) {
  EXPECT_EQ(estimator_option_problem(EstimatorOptions{}), "");
  EstimatorOptions o;
  o.xmin = 2.0;
  o.xmax = 1.5;
  EXPECT_EQ(estimator_option_problem(o), "xmax 1.5: must be above xmin 2");
  const EstimatorOptionNames flags{"--xmin",     "--xmax",      "--min-tail", "--confidence", "--bins-per-decade",
                                   "--ls-range", "significance"};
  EXPECT_EQ(estimator_option_problem(o, flags), "--xmax 1.5: must be above --xmin 2");
  o = {};
  o.confidence = 1.0;
  EXPECT_EQ(estimator_option_problem(o, flags), "--confidence 1 must lie in (0, 1)");
  o = {};
  o.bins_per_decade = std::nan("");
  EXPECT_EQ(estimator_option_problem(o), "bins_per_decade nan must be > 0");
  o = {};
  o.min_tail = 1;
  EXPECT_EQ(estimator_option_problem(o), "min_tail 1: must be at least 2");
  o = {};
  o.ls_lower = 3.0;
  o.ls_upper = 3.0;
  EXPECT_EQ(estimator_option_problem(o), "least-squares range [3, 3]: the lower end must be below the upper");
  o = {};
  o.significance = -0.1;
  EXPECT_EQ(estimator_option_problem(o), "significance -0.1 must lie in [0, 1]");
}

TEST(EstimatorTable, RefusesAnOptionOutOfRangeWithTheSameMessage) {
  EstimatorOptions o;
  o.xmin = -1.0;
  const std::vector<double> m{1.0, 2.0, 3.0};
  const std::string message = testing::error_message_of<InputError>([&] { fit_every_estimator(m, 6.0, o); });
  EXPECT_EQ(message, estimator_option_problem(o));
}

TEST(EstimatorTable, TheMleRowIsTheMaximumLikelihoodFitAndEveryMethodHasARow) {
  Rng rng(7);
  const auto x = draw_sample(2000, [&] { return draw_power_law(rng, 1.8, 1.0); });
  EstimatorOptions o;
  o.bootstrap = 0;
  o.gof = 0;
  const EstimatorTable t = fit_every_estimator(x, 1e9, o);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].method, "mle");
  EXPECT_EQ(t.rows[1].method, "mle_bounded");
  EXPECT_EQ(t.rows[2].method, "mle_cutoff");
  EXPECT_EQ(t.rows[3].method, "ls_logbin");
  const PowerLawFit alone = fit_power_law(x, {MassKind::continuous});
  EXPECT_EQ(t.rows[0].tau, alone.tau);  // the same fit, not a re-implementation
  EXPECT_EQ(t.rows[0].xmin, alone.xmin);
  EXPECT_NEAR(t.rows[0].tau, 1.8, 0.1);
  EXPECT_TRUE(std::isnan(t.rows[0].tau_low));  // no bootstrap asked for
  EXPECT_EQ(t.kind, MassKind::continuous);
}

}  // namespace
}  // namespace shellfrag
