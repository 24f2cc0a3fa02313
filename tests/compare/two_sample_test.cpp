#include "shellfrag/compare/two_sample_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "compare/coverage_support.hpp"
#include "shellfrag/compare/normal_quantile.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

MassSample sample_of(std::vector<double> m, double total, double limit) {
  MassSample s;
  s.masses = std::move(m);
  s.total_mass = total;
  s.resolution_limit = limit;
  return s;
}

TEST(TwoSample, StatisticsOnTinyCases) {
  EXPECT_DOUBLE_EQ(ks_two_sample(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5}), 1.0);
  EXPECT_DOUBLE_EQ(ks_two_sample(std::vector<double>{1, 3}, std::vector<double>{2, 4}), 0.5);
  EXPECT_DOUBLE_EQ(ks_two_sample(std::vector<double>{1, 2}, std::vector<double>{1, 2}), 0.0);
  // Scholz-Stephens A2_akN by hand for {1} vs {2}: every term is 1, (N-1)/N^2 * 4 = 1.
  EXPECT_DOUBLE_EQ(ad_two_sample(std::vector<double>{1}, std::vector<double>{2}), 1.0);
  // Symmetric in the two samples.
  const std::vector<double> a{1, 4, 4, 9, 12};
  const std::vector<double> b{2, 4, 7};
  EXPECT_DOUBLE_EQ(ad_two_sample(a, b), ad_two_sample(b, a));
  EXPECT_DOUBLE_EQ(ks_two_sample(a, b), ks_two_sample(b, a));
  EXPECT_NEAR(kolmogorov_tail(1.3581), 0.05, 1e-3);  // the textbook 5% point
}

// Scholz and Stephens' (1987) paper-smoothness data (Lehmann), with ties. Their eq. 7 over all
// four sets gives the published A2_akN = 8.3926; the same formula, written out directly in a
// few lines of Python (and checked to give 8.3926 for the four sets), gives these pairs.
TEST(TwoSample, AndersonDarlingMatchesScholzStephensOnTheirData) {
  const std::vector<double> s1{38.7, 41.5, 43.8, 44.5, 45.5, 46.0, 47.7, 58.0};
  const std::vector<double> s2{39.2, 39.3, 39.7, 41.4, 41.8, 42.9, 43.3, 45.8};
  const std::vector<double> s3{34.0, 35.0, 39.0, 40.0, 43.0, 43.0, 44.0, 45.0};
  const std::vector<double> s4{34.0, 34.8, 34.8, 35.4, 37.2, 37.8, 41.2, 42.8};
  EXPECT_NEAR(ad_two_sample(s1, s2), 2.170571194868163, 1e-12);
  EXPECT_NEAR(ad_two_sample(s3, s4), 1.8064547195377678, 1e-12);  // ties within and across
  EXPECT_NEAR(ad_two_sample(s1, s4), 5.1754222641328615, 1e-12);
  EXPECT_EQ(kolmogorov_tail(0.1), 1.0);
}

TEST(TwoSample, NormalisesAndComparesOnlyTheRangeBothResolve) {
  Rng rng(1);
  // The same law, the second sample at 10x the mass scale with a coarser resolution.
  std::vector<double> a = draw_sample(3000, [&] { return draw_power_law(rng, 1.5, 1.0); });
  std::vector<double> b = draw_sample(3000, [&] { return 10.0 * draw_power_law(rng, 1.5, 1.0); });
  double ta = 0;
  double tb = 0;
  for (const double m : a) ta += m;
  for (const double m : b) tb += m;
  // Normalise by the mean (the totals differ only by the scale and by chance).
  TwoSampleOptions o;
  o.by = Normalisation::mean;
  o.permutations = 199;
  const MassSample sa = sample_of(a, ta, 1.0);
  const MassSample sb = sample_of(b, tb, 50.0);  // resolves only m >= 50
  const TwoSampleComparison c = compare_samples(sa, sb, o);
  EXPECT_DOUBLE_EQ(c.cut, std::max(1.0 / c.scale_a, 50.0 / c.scale_b));
  std::size_t na = 0;
  for (const double m : a) na += m / c.scale_a >= c.cut;
  EXPECT_EQ(c.n_a, na);
  EXPECT_GT(c.ks_p, 0.01);
  EXPECT_GT(c.ad_p, 0.01);
  EXPECT_LE(std::fabs(c.tau_difference), 4.0 * c.tau_difference_err);
  EXPECT_NEAR(c.tau_difference_high - c.tau_difference, 1.959964 * c.tau_difference_err, 1e-6);
  EXPECT_FALSE(c.bins_a.empty());
  EXPECT_GE(c.bins_a.front().lower, c.cut * (1 - 1e-12));
  EXPECT_EQ(c.bins_a.front().lower, c.bins_b.front().lower);  // common edges
  // A different exponent is detected.
  std::vector<double> d = draw_sample(3000, [&] { return draw_power_law(rng, 2.2, 1.0); });
  double td = 0;
  for (const double m : d) td += m;
  const TwoSampleComparison e = compare_samples(sa, sample_of(d, td, 1.0), o);
  EXPECT_LT(e.ks_p, 0.01);
  EXPECT_LT(e.ad_p, 0.01);
  EXPECT_LT(e.tau_difference_high, 0.0);
}

// The interval of tau_a - tau_b covers the true difference 0 at its stated rate.
TEST(TwoSample, TauDifferenceIntervalCovers) {
  std::size_t hits = 0;
  const std::size_t trials = 100;
  for (std::size_t seed = 0; seed < trials; ++seed) {
    Rng rng = Rng::stream(17, seed);
    const auto a = draw_sample(400, [&] { return draw_power_law(rng, 1.35, 1.0); });
    const auto b = draw_sample(300, [&] { return 7.0 * draw_power_law(rng, 1.35, 1.0); });
    TwoSampleOptions o;
    o.permutations = 1;
    o.fit.xmin = 7.0 / 1e6;  // the truth for both after dividing by the total 1e6
    const TwoSampleComparison c = compare_samples(sample_of(a, 1e6, 1.0), sample_of(b, 1e6, 7.0), o);
    hits += c.tau_difference_low <= 0.0 && 0.0 <= c.tau_difference_high;
  }
  testing::expect_coverage(hits, trials, 0.95, 4.0, "tau difference");
}

// Under the null the permutation p-values are uniform: p < 0.1 in about 10% of 40 pairs.
TEST(TwoSample, PermutationPValuesHaveTheRightSize) {
  std::size_t ks_small = 0;
  std::size_t ad_small = 0;
  for (std::size_t seed = 0; seed < 40; ++seed) {
    Rng rng = Rng::stream(5, seed);
    // Integer masses with many ties.
    auto a = draw_sample(150, [&] { return draw_discrete_power_law(rng, 1.8, 1.0); });
    auto b = draw_sample(100, [&] { return draw_discrete_power_law(rng, 1.8, 1.0); });
    TwoSampleOptions o;
    o.by = Normalisation::mean;
    o.permutations = 199;
    o.seed = seed;
    o.fit.min_tail = 5;
    MassSample sa = sample_of(a, 1e9, 0);
    MassSample sb = sample_of(b, 1e9, 0);
    // Same scale: normalise both by the same (total) mass.
    o.by = Normalisation::total_mass;
    const TwoSampleComparison c = compare_samples(sa, sb, o);
    ks_small += c.ks_p < 0.1;
    ad_small += c.ad_p < 0.1;
  }
  EXPECT_LE(ks_small, 4u + 8u);
  EXPECT_LE(ad_small, 4u + 8u);
}

TEST(TwoSample, BadInput) {
  const MassSample empty = sample_of({}, 1, 0);
  const MassSample one = sample_of({1, 2, 3}, 6, 0);
  EXPECT_THROW(compare_samples(empty, one, {}), InputError);
  EXPECT_THROW(compare_samples(one, sample_of({1, 2, 3}, 0, 0), {}), InputError);
  // Nothing of the first sample above the second's resolution limit.
  EXPECT_THROW(compare_samples(one, sample_of({100, 200, 300}, 6, 100), {}), InputError);
}

}  // namespace
}  // namespace shellfrag

namespace shellfrag {
namespace {

// The quantile of every two-sided interval against tabulated values (Abramowitz & Stegun 26.2).
TEST(TwoSidedNormalQuantile, MatchesTheTable) {
  EXPECT_NEAR(two_sided_normal_quantile(0.90), 1.6448536269514722, 1e-15);
  EXPECT_NEAR(two_sided_normal_quantile(0.95), 1.9599639845400540, 1e-15);
  EXPECT_NEAR(two_sided_normal_quantile(0.99), 2.5758293035489004, 1e-15);
  EXPECT_NEAR(two_sided_normal_quantile(0.6826894921370859), 1.0, 1e-14);  // one sigma
}

}  // namespace
}  // namespace shellfrag
