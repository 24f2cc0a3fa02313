#include "shellfrag/compare/log_binning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shellfrag/compare/log_binned_line.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

TEST(LogBinning, ContinuousBinsHaveEqualLogWidthAndNormalisedDensity) {
  Rng rng(1);
  const auto x = draw_sample(5000, [&] { return draw_power_law(rng, 1.5, 1.0); });
  LogBinOptions o;
  o.bins_per_decade = 4;
  const auto bins = log_binned_density(x, o);
  std::size_t total = 0;
  for (const auto& b : bins) {
    EXPECT_NEAR(std::log10(b.upper / b.lower), 0.25, 1e-12);
    EXPECT_NEAR(b.centre, std::sqrt(b.lower * b.upper), 1e-12 * b.centre);
    EXPECT_GT(b.count, 0u);  // empty bins are left out
    EXPECT_NEAR(b.density * 5000.0 * (b.upper - b.lower), static_cast<double>(b.count), 1e-9 * b.count);
    EXPECT_NEAR(b.error, b.density / std::sqrt(static_cast<double>(b.count)), 1e-12 * b.density);
    total += b.count;
  }
  EXPECT_EQ(total, x.size());
  // F follows the density: at the centre of a well-filled bin, F ~ 0.5 m^-1.5.
  EXPECT_NEAR(bins[2].density / (0.5 * std::pow(bins[2].centre, -1.5)), 1.0, 0.1);
}

TEST(LogBinning, IntegerEdgesAreHalfIntegersAndNoBinIsNarrowerThanItsIntegers) {
  const std::vector<double> x{1, 1, 2, 3, 4, 5, 7, 10, 13, 20, 50, 100};
  LogBinOptions o;
  o.bins_per_decade = 10;
  o.integer_edges = true;
  const auto edges = log_bin_edges(1, 100, o);
  EXPECT_EQ(edges.front(), 0.5);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    EXPECT_EQ(edges[k] - std::floor(edges[k]), 0.5) << edges[k];
    if (k > 0) {
      EXPECT_GE(edges[k] - edges[k - 1], 1.0);  // holds >= 1 integer
    }
  }
  const auto bins = log_binned_density(x, o);
  std::size_t total = 0;
  for (const auto& b : bins) {
    // width = number of possible integers in the bin
    const double integers = std::floor(b.upper) - std::floor(b.lower);
    EXPECT_EQ(b.upper - b.lower, integers);
    total += b.count;
  }
  EXPECT_EQ(total, x.size());
  // The first bins hold exactly the integer 1 and 2: F = count / n.
  EXPECT_DOUBLE_EQ(bins[0].density, 2.0 / 12.0);
  EXPECT_EQ(bins[0].lower, 0.5);
  EXPECT_EQ(bins[0].upper, 1.5);
  // A stated integer lower bound bins that integer too (the edge goes to 9.5, not 10.5).
  o.lower = 10;
  const auto from10 = log_binned_density(x, o);
  EXPECT_EQ(from10.front().lower, 9.5);
  std::size_t binned = 0;
  for (const auto& b : from10) binned += b.count;
  EXPECT_EQ(binned, 5u);  // 10, 13, 20, 50, 100
}

TEST(LogBinning, UnbinnedCcdf) {
  const auto c = complementary_cdf(std::vector<double>{3, 1, 2, 2});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].mass, 1);
  EXPECT_EQ(c[0].fraction, 1.0);
  EXPECT_EQ(c[1].mass, 2);
  EXPECT_EQ(c[1].fraction, 0.75);
  EXPECT_EQ(c[2].fraction, 0.25);
}

TEST(LogBinning, BadInput) {
  EXPECT_THROW(log_binned_density(std::vector<double>{}, {}), InputError);
  EXPECT_THROW(log_binned_density(std::vector<double>{1, 0}, {}), InputError);
  LogBinOptions o;
  o.bins_per_decade = 0;
  EXPECT_THROW(log_binned_density(std::vector<double>{1, 2}, o), InputError);
}

TEST(LogBinnedLine, RecoversTheSlopeOfAnExactPowerLaw) {
  std::vector<LogBin> bins;
  for (int k = 0; k < 10; ++k) {
    LogBin b;
    b.centre = std::pow(10.0, 0.2 * k);
    b.density = 3.0 * std::pow(b.centre, -1.35);
    b.count = 5;
    bins.push_back(b);
  }
  const auto f = fit_log_binned_line(bins);
  EXPECT_NEAR(f.tau, 1.35, 1e-12);
  EXPECT_NEAR(f.tau_err, 0.0, 1e-10);
  EXPECT_NEAR(f.intercept, std::log10(3.0), 1e-12);
  EXPECT_EQ(f.bins, 10u);
  // A stated range uses only the bins inside it.
  const auto g = fit_log_binned_line(bins, 2.0, 20.0);
  EXPECT_EQ(g.bins, 5u);
  EXPECT_THROW(fit_log_binned_line(bins, 1e3, 1e4), InputError);
}

TEST(LogBinnedLine, OnSampledDataItIsCloseButNotTheMle) {
  Rng rng(2);
  const auto x = draw_sample(100000, [&] { return draw_power_law(rng, 2.0, 1.0); });
  const auto bins = log_binned_density(x, {});
  const auto f = fit_log_binned_line(bins);
  EXPECT_NEAR(f.tau, 2.0, 0.15);
  EXPECT_GT(f.tau_err, 0.0);
  // A range of centres: the edges and the count are those of the bins whose centres lie in it.
  const auto g = fit_log_binned_line(bins, 3.0, 300.0);
  std::size_t first = 0;
  while (bins[first].centre < 3.0) ++first;
  std::size_t last = first;
  std::size_t count = 0;
  for (std::size_t k = first; k < bins.size() && bins[k].centre <= 300.0; ++k) last = k, count += bins[k].count;
  EXPECT_EQ(g.lower_edge, bins[first].lower);
  EXPECT_EQ(g.upper_edge, bins[last].upper);
  EXPECT_EQ(g.count, count);
  EXPECT_LT(g.lower_edge, 3.0);
}

}  // namespace
}  // namespace shellfrag
