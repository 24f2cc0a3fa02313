#include "shellfrag/compare/power_law_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "compare/coverage_support.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

PowerLawOptions exhaustive(MassKind kind) {
  PowerLawOptions o;
  o.kind = kind;
  o.min_tail = 1;
  o.exhaustive_work = std::numeric_limits<double>::infinity();
  return o;
}

// Clauset et al.'s plfit on continuous_data.txt: alpha = 2.53282, xmin = 1.43628,
// L = -9276.42 (printed to these digits, so half a unit of the last digit is the tolerance).
TEST(PowerLawFit, ReproducesClausetsContinuousExample) {
  const auto x = read_numbers(reference_file("continuous_data.txt"));
  ASSERT_EQ(x.size(), 10000u);
  const PowerLawFit f = fit_power_law(x, exhaustive(MassKind::continuous));
  EXPECT_NEAR(f.tau, 2.53282, 5e-6);
  EXPECT_NEAR(f.xmin, 1.43628, 5e-6);
  EXPECT_NEAR(f.log_likelihood, -9276.42, 5e-3);
  EXPECT_TRUE(f.scan.exhaustive);
  EXPECT_EQ(f.scan.ks_evaluations, f.scan.candidates);
  // The default hierarchical scan finds the same minimum with a few hundred KS evaluations.
  const PowerLawFit h = fit_power_law(x, PowerLawOptions{});
  EXPECT_FALSE(h.scan.exhaustive);
  EXPECT_LT(h.scan.ks_evaluations, 400u);  // of 9995: grid levels plus the polish window
  EXPECT_EQ(h.xmin, f.xmin);
  EXPECT_EQ(h.tau, f.tau);
}

// plfit on discrete_data.txt: alpha = 2.58 from its grid of step 0.01, xmin = 2,
// L = -9155.63 at the grid point. The exact MLE lies within the grid's half step, 0.005, and
// its log-likelihood is above the grid point's by less than the curvature allows for a
// 0.005 step (n/2 * 0.005^2 * d2 ln zeta ~ 0.03).
TEST(PowerLawFit, ReproducesClausetsDiscreteExample) {
  const auto x = read_numbers(reference_file("discrete_data.txt"));
  ASSERT_EQ(x.size(), 10000u);
  const PowerLawFit f = fit_power_law(x, exhaustive(MassKind::discrete));
  EXPECT_EQ(f.xmin, 2.0);
  EXPECT_NEAR(f.tau, 2.58, 0.005);
  EXPECT_GE(f.log_likelihood, -9155.63 - 0.005);
  EXPECT_LE(f.log_likelihood, -9155.63 + 0.05);
  // The likelihood is maximal at tau: the derivative vanishes.
  const SortedMasses s = sort_masses(x, MassKind::discrete);
  const std::size_t i = s.index_at_or_above(2.0);
  const double nt = static_cast<double>(s.at_or_above[i]);
  const auto L = [&](double a) { return -a * s.suffix_log_sum[i] - nt * log_hurwitz_zeta(a, 2.0); };
  EXPECT_LT(std::fabs(L(f.tau + 1e-4) - L(f.tau - 1e-4)), 1e-5);
  EXPECT_LT(L(f.tau + 1e-3), L(f.tau));
  EXPECT_LT(L(f.tau - 1e-3), L(f.tau));
}

TEST(PowerLawFit, ContinuousMleMatchesTheClosedFormOnATinySample) {
  const std::vector<double> x{1.0, 2.0, 4.0, 8.0};
  PowerLawOptions o;
  o.xmin = 1.0;
  o.min_tail = 2;
  const PowerLawFit f = fit_power_law(x, o);
  const double sum = std::log(2.0) + std::log(4.0) + std::log(8.0);  // 6 ln 2
  EXPECT_DOUBLE_EQ(f.tau, 1.0 + 4.0 / sum);
  EXPECT_DOUBLE_EQ(f.tau_err, (f.tau - 1.0) / 2.0);
  EXPECT_NEAR(f.log_likelihood, 4.0 * std::log(f.tau - 1.0) - f.tau * sum, 1e-12);
  // KS by brute force: both sides of each jump of the empirical CDF.
  double d = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double F = 1.0 - std::pow(x[k], 1.0 - f.tau);
    d = std::max({d, std::fabs(F - k / 4.0), std::fabs(F - (k + 1) / 4.0)});
  }
  EXPECT_NEAR(f.ks, d, 1e-14);
}

// Brute force over every integer up to the largest mass; tau = 1.35 reaches masses ~ 10^5,
// where the zeta values come from the Euler-Maclaurin expansion (gsl_support.hpp).
TEST(PowerLawFit, DiscreteKsIsTheSupremumOverEveryInteger) {
  for (const auto& [tau, n] : {std::pair{2.2, 400}, std::pair{1.35, 60}}) {
    Rng rng(3);
    auto x = draw_sample(static_cast<std::size_t>(n), [&] { return draw_discrete_power_law(rng, tau, 3.0); });
    PowerLawOptions o;
    o.kind = MassKind::discrete;
    o.xmin = 3.0;
    const PowerLawFit f = fit_power_law(x, o);
    std::sort(x.begin(), x.end());
    const double z = std::exp(log_hurwitz_zeta(f.tau, 3.0));
    double model = 0.0;
    double d = 0.0;
    std::size_t below = 0;
    for (double m = 3.0; m <= x.back(); m += 1.0) {
      model += std::pow(m, -f.tau) / z;
      while (below < x.size() && x[below] <= m) ++below;
      d = std::max(d, std::fabs(model - static_cast<double>(below) / static_cast<double>(x.size())));
    }
    EXPECT_GT(x.back(), 200.0);  // beyond q = 50 and with gaps > 64
    EXPECT_NEAR(f.ks, d, 1e-9) << tau;
  }
}

TEST(PowerLawFit, ExhaustiveScanEqualsARefitAtEveryCandidate) {
  Rng rng(11);
  // Power law above 5 on top of a uniform body below: xmin should come out near 5.
  std::vector<double> x;
  for (int k = 0; k < 300; ++k) x.push_back(1.0 + 4.0 * rng.uniform());
  for (int k = 0; k < 700; ++k) x.push_back(draw_power_law(rng, 2.0, 5.0));
  const PowerLawFit f = fit_power_law(x, exhaustive(MassKind::continuous));
  const SortedMasses s = sort_masses(x, MassKind::continuous);
  double best = 1e300;
  double best_xmin = 0;
  for (std::size_t i = 0; i + 1 < s.distinct(); ++i) {
    PowerLawOptions o;
    o.xmin = s.value[i];
    o.min_tail = 1;
    const PowerLawFit g = fit_power_law(x, o);
    if (g.ks < best) best = g.ks, best_xmin = g.xmin;
  }
  EXPECT_EQ(f.xmin, best_xmin);
  EXPECT_DOUBLE_EQ(f.ks, best);
  const TailFit t = fit_tail(s, s.index_at_or_above(f.xmin), MassKind::continuous);
  EXPECT_EQ(t.tau, f.tau);
  EXPECT_EQ(t.ks, f.ks);
  EXPECT_NEAR(f.xmin, 5.0, 0.5);
  // The hierarchical scan never beats the exhaustive minimum and here finds it.
  PowerLawOptions h;
  h.exhaustive_work = 0;
  h.min_tail = 1;
  const PowerLawFit g = fit_power_law(x, h);
  EXPECT_FALSE(g.scan.exhaustive);
  EXPECT_GE(g.ks, f.ks);
  EXPECT_EQ(g.xmin, f.xmin);
}

// The analytic interval tau +- 1.96 err covers the true tau at 95% for every tau, the
// fragment range 1.2-1.55 included (nothing assumes tau > 2).
TEST(PowerLawFit, AnalyticIntervalCoversAtItsStatedRateContinuous) {
  for (const double tau : {1.2, 1.35, 2.0, 3.5}) {
    std::size_t hits = 0;
    const std::size_t trials = 300;
    for (std::size_t seed = 0; seed < trials; ++seed) {
      Rng rng = Rng::stream(1000 + static_cast<std::uint64_t>(tau * 100), seed);
      const auto x = draw_sample(500, [&] { return draw_power_law(rng, tau, 2.0); });
      PowerLawOptions o;
      o.xmin = 2.0;
      const PowerLawFit f = fit_power_law(x, o);
      hits += std::fabs(f.tau - tau) <= 1.959964 * f.tau_err;
    }
    expect_coverage(hits, trials, 0.95, 4.0, "continuous tau = " + std::to_string(tau));
  }
}

TEST(PowerLawFit, AnalyticIntervalCoversAtItsStatedRateDiscrete) {
  for (const auto& [tau, xmin] :
       {std::pair{1.35, 1.0}, std::pair{2.5, 1.0}, std::pair{1.55, 5.0}, std::pair{3.5, 5.0}}) {
    std::size_t hits = 0;
    const std::size_t trials = 200;
    double mean = 0.0;
    double mean_err = 0.0;
    for (std::size_t seed = 0; seed < trials; ++seed) {
      Rng rng = Rng::stream(2000 + static_cast<std::uint64_t>(tau * 100 + xmin), seed);
      const auto x = draw_sample(400, [&] { return draw_discrete_power_law(rng, tau, xmin); });
      PowerLawOptions o;
      o.kind = MassKind::discrete;
      o.xmin = xmin;
      const PowerLawFit f = fit_power_law(x, o);
      hits += std::fabs(f.tau - tau) <= 1.959964 * f.tau_err;
      mean += f.tau / trials;
      mean_err += f.tau_err / trials;
    }
    expect_coverage(hits, trials, 0.95, 4.0,
                    "discrete tau = " + std::to_string(tau) + ", xmin = " + std::to_string(xmin));
    // The exact discrete MLE is unbiased to within 4 standard errors of the mean plus its
    // O((tau-1)/n) bias (the continuous formula on xmin = 1 integers would be off by ~0.5).
    EXPECT_NEAR(mean, tau, 4.0 * mean_err / std::sqrt(double(trials)) + (tau - 1.0) / 400.0) << tau;
  }
}

TEST(PowerLawFit, ExponentsAtOrBelowOneComeOutAboveOneWithABadFit) {
  // A pure power law on [xmin, inf) needs tau > 1; data with tau = 0.7 on a bounded range get
  // tau > 1 and a large KS distance (the bounded model is the one to use).
  Rng rng(5);
  const auto x = draw_sample(2000, [&] { return draw_bounded_power_law(rng, 0.7, 1.0, 1000.0); });
  PowerLawOptions o;
  o.xmin = 1.0;
  const PowerLawFit f = fit_power_law(x, o);
  EXPECT_GT(f.tau, 1.0);
  EXPECT_GT(f.ks, 0.1);
}

TEST(PowerLawFit, BadInputGetsAClearMessage) {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  const PowerLawOptions o;
  EXPECT_EQ(message([&] { fit_power_law(std::vector<double>{}, o, "e.txt"); }),
            "e.txt: empty sample (no masses to fit)");
  EXPECT_NE(message([&] {
              fit_power_law(std::vector<double>{1, -2, 3}, o, "n.txt");
            }).find("n.txt: mass[1] = -2"),
            std::string::npos);
  EXPECT_NE(message([&] { fit_power_law(std::vector<double>{1, NAN, 3}, o); }).find("finite"), std::string::npos);
  EXPECT_NE(message([&] { fit_power_law(std::vector<double>(50, 3.0), o, "eq"); }).find("eq: all 50 masses equal 3"),
            std::string::npos);
  EXPECT_NE(message([&] {
              fit_power_law(std::vector<double>{1, 2, 3, 4, 5}, o);
            }).find("too few masses"),
            std::string::npos);
  PowerLawOptions fixed;
  fixed.xmin = 100;
  EXPECT_NE(message([&] { fit_power_law(std::vector<double>(30, 3.0), fixed); }).find("all 30"), std::string::npos);
  std::vector<double> x;
  for (int k = 1; k <= 40; ++k) x.push_back(k);
  EXPECT_NE(message([&] { fit_power_law(x, fixed); }).find("too few masses at or above xmin = 100"), std::string::npos);
  PowerLawOptions d;
  d.kind = MassKind::discrete;
  x.push_back(2.5);
  EXPECT_NE(message([&] { fit_power_law(x, d); }).find("2.5 is not an integer"), std::string::npos);
}

}  // namespace
}  // namespace shellfrag
