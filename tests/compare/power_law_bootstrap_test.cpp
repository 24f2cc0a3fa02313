#include "shellfrag/compare/power_law_bootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "compare/coverage_support.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

using testing::expect_coverage;

TEST(PowerLawBootstrap, IsTheSameForAnyThreadCountAndChangesWithTheSeed) {
  Rng rng(21);
  const auto x = draw_sample(600, [&] { return draw_power_law(rng, 1.35, 1.0); });
  const PowerLawOptions o;
  const BootstrapInterval one = bootstrap_tau(x, o, {40, 0.9, 7, 1});
  const BootstrapInterval three = bootstrap_tau(x, o, {40, 0.9, 7, 3});
  EXPECT_EQ(one.tau_low, three.tau_low);
  EXPECT_EQ(one.tau_high, three.tau_high);
  EXPECT_EQ(one.tau_sd, three.tau_sd);
  const BootstrapInterval other = bootstrap_tau(x, o, {40, 0.9, 8, 1});
  EXPECT_NE(one.tau_low, other.tau_low);
  EXPECT_LT(one.tau_low, one.tau_high);
  const PowerLawFit f = fit_power_law(x, o);
  const GoodnessOfFit g1 = goodness_of_fit(x, f, o, {30, 0.9, 7, 1});
  const GoodnessOfFit g2 = goodness_of_fit(x, f, o, {30, 0.9, 7, 2});
  EXPECT_EQ(g1.p_value, g2.p_value);
  EXPECT_EQ(g1.failed, 0u);
}

// The percentile interval, with xmin re-estimated in every replicate, covers the true tau at
// about its nominal rate; few seeds (CI time), so a 4-sigma binomial tolerance.
TEST(PowerLawBootstrap, PercentileIntervalCoversTheTrueTau) {
  for (const double tau : {1.35, 2.5}) {
    std::size_t hits = 0;
    const std::size_t trials = 80;
    for (std::size_t seed = 0; seed < trials; ++seed) {
      Rng rng = Rng::stream(300 + static_cast<std::uint64_t>(tau * 10), seed);
      const auto x = draw_sample(300, [&] { return draw_power_law(rng, tau, 1.0); });
      const BootstrapInterval b = bootstrap_tau(x, PowerLawOptions{}, {100, 0.9, seed, 1});
      hits += b.tau_low <= tau && tau <= b.tau_high;
    }
    expect_coverage(hits, trials, 0.9, 4.0, "bootstrap tau = " + std::to_string(tau));
  }
}

// Under the null (a true power law) the p-value is roughly uniform: p < 0.1 in about 10% of
// samples. For log-normal data it is small.
TEST(PowerLawBootstrap, GoodnessOfFitHasTheRightSizeAndRejectsALogNormal) {
  std::size_t small = 0;
  double p_sum = 0.0;
  const std::size_t trials = 40;
  for (std::size_t seed = 0; seed < trials; ++seed) {
    Rng rng = Rng::stream(77, seed);
    const auto x = draw_sample(200, [&] { return draw_power_law(rng, 1.5, 1.0); });
    const PowerLawOptions o;
    const GoodnessOfFit g = goodness_of_fit(x, fit_power_law(x, o), o, {50, 0.9, seed, 1});
    small += g.p_value < 0.1;
    p_sum += g.p_value;
  }
  EXPECT_LE(small, 4u + 8u) << "p < 0.1 in " << small << " of " << trials;  // 0.1 * 40 + 4 sigma
  // Not conservative either (a p stuck near 1 passes the line above): the mean of a uniform p
  // is 1/2 with spread sqrt(1/12 / 40) = 0.046; 4 sigma.
  EXPECT_NEAR(p_sum / static_cast<double>(trials), 0.5, 4.0 * std::sqrt(1.0 / 12.0 / static_cast<double>(trials)));
  // With xmin scanned, a log-normal tail can pass for a power law (CSN 4.1); with xmin fixed at
  // the bottom of a log-normal body the test has all its power.
  Rng rng(78);
  const auto ln = draw_sample(2000, [&] { return draw_lognormal(rng, 0.0, 0.7, 0.2); });
  PowerLawOptions o;
  o.xmin = 0.2;
  const PowerLawFit f = fit_power_law(ln, o);
  const GoodnessOfFit g = goodness_of_fit(ln, f, o, {50, 0.9, 1, 2});
  EXPECT_LT(g.p_value, 0.1) << "tau " << f.tau << " xmin " << f.xmin;
}

TEST(PowerLawBootstrap, DiscreteFitsDrawDiscreteReplicates) {
  Rng rng(31);
  const auto x = draw_sample(500, [&] { return draw_discrete_power_law(rng, 1.45, 2.0); });
  PowerLawOptions o;
  o.kind = MassKind::discrete;
  const PowerLawFit f = fit_power_law(x, o);
  // Discrete replicates must fit with a discrete fit (integers), so none fails.
  const GoodnessOfFit g = goodness_of_fit(x, f, o, {30, 0.9, 3, 2});
  EXPECT_EQ(g.failed, 0u);
  EXPECT_GT(g.p_value, 0.0);
  const BootstrapInterval b = bootstrap_tau(x, o, {30, 0.9, 3, 2});
  EXPECT_EQ(b.failed, 0u);
  EXPECT_LT(b.tau_low, f.tau);
  EXPECT_GT(b.tau_high, f.tau);
}

TEST(PowerLawBootstrap, RejectsBadOptions) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_THROW(bootstrap_tau(x, {}, {0, 0.9, 1, 1}), InputError);
  EXPECT_THROW(bootstrap_tau(x, {}, {10, 1.0, 1, 1}), InputError);
}

}  // namespace
}  // namespace shellfrag
