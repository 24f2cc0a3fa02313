// The bounded and the cut-off power law: recovery and interval coverage across seeds, tau < 1,
// near 1 and the fragment range included.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "compare/coverage_support.hpp"
#include "shellfrag/compare/bounded_power_law.hpp"
#include "shellfrag/compare/cutoff_power_law.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

using testing::expect_coverage;

TEST(BoundedPowerLaw, LogIntegralIsExactAcrossTauOne) {
  for (const double tau : {-1.0, 0.5, 1.0 - 1e-9, 1.0, 1.0 + 1e-9, 1.35, 3.0}) {
    const double a = 2.0;
    const double b = 500.0;
    const double exact =
        tau == 1.0 ? std::log(std::log(b / a)) : std::log((std::pow(b, 1 - tau) - std::pow(a, 1 - tau)) / (1 - tau));
    // Near tau = 1 the naive formula itself loses digits; the limit ln ln(b/a) is the check.
    const double reference = std::fabs(tau - 1.0) < 1e-6 ? std::log(std::log(b / a)) : exact;
    EXPECT_NEAR(log_power_integral(tau, a, b), reference, 1e-8) << tau;
  }
}

TEST(BoundedPowerLaw, IntervalCoversAcrossTau) {
  for (const double tau : {0.7, 1.0, 1.35, 2.5}) {
    std::size_t hits = 0;
    const std::size_t trials = 200;
    for (std::size_t seed = 0; seed < trials; ++seed) {
      Rng rng = Rng::stream(400 + static_cast<std::uint64_t>(tau * 100), seed);
      const auto x = draw_sample(400, [&] { return draw_bounded_power_law(rng, tau, 1.0, 1000.0); });
      const BoundedPowerLawFit f = fit_bounded_power_law(x, {MassKind::continuous, 1.0, 1000.0});
      hits += std::fabs(f.tau - tau) <= 1.959964 * f.tau_err;
    }
    expect_coverage(hits, trials, 0.95, 4.0, "bounded tau = " + std::to_string(tau));
  }
}

TEST(BoundedPowerLaw, DefaultsXmaxToTheLargestMassAndCountsTheRange) {
  const std::vector<double> x{1, 2, 3, 5, 8, 13, 21};
  const BoundedPowerLawFit f = fit_bounded_power_law(x, {MassKind::continuous, 2.0});
  EXPECT_EQ(f.xmax, 21.0);
  EXPECT_EQ(f.n_tail, 6u);
  EXPECT_EQ(f.n, 7u);
  EXPECT_THROW(fit_bounded_power_law(x, {MassKind::continuous, 30.0}), InputError);
  EXPECT_THROW(fit_bounded_power_law(x, {MassKind::continuous, 21.0}), InputError);
}

TEST(BoundedPowerLaw, DiscreteDataUseTheMidpointRule) {
  Rng rng(9);
  // Integers k with P(k) ~ k^-1.35 on [10, 5000] by inversion of the exact discrete CDF.
  std::vector<double> cdf{0.0};
  for (int k = 10; k <= 5000; ++k) cdf.push_back(cdf.back() + std::pow(k, -1.35));
  const auto x = draw_sample(20000, [&] {
    const double u = rng.uniform() * cdf.back();
    return 10.0 + static_cast<double>(std::lower_bound(cdf.begin() + 1, cdf.end(), u) - cdf.begin() - 1);
  });
  const BoundedPowerLawFit f = fit_bounded_power_law(x, {MassKind::discrete, 10.0, 5000.0});
  EXPECT_NEAR(f.tau, 1.35, 4 * f.tau_err + 0.002);  // + the stated midpoint-rule bias at xmin = 10
}

struct CutoffCase {
  double tau;
  double m0;
};

TEST(CutoffPowerLaw, IntervalsCoverTauAndM0AcrossTau) {
  for (const CutoffCase c :
       {CutoffCase{0.6, 50.0}, CutoffCase{1.0, 50.0}, CutoffCase{1.35, 100.0}, CutoffCase{2.0, 200.0}}) {
    std::size_t hits_tau = 0;
    std::size_t hits_m0 = 0;
    const std::size_t trials = 100;
    for (std::size_t seed = 0; seed < trials; ++seed) {
      Rng rng = Rng::stream(500 + static_cast<std::uint64_t>(c.tau * 100), seed);
      const auto x = draw_sample(1000, [&] { return draw_cutoff_power_law(rng, c.tau, c.m0, 1.0); });
      const CutoffPowerLawFit f = fit_cutoff_power_law(x, {MassKind::continuous, 1.0});
      hits_tau += std::fabs(f.tau - c.tau) <= 1.959964 * f.tau_err;
      // The interval for lambda = 1/m0, the natural parameter (m0's Wald interval is skewed):
      // sd(lambda) = sd(m0) / m0^2.
      const double lambda = std::isfinite(f.m0) ? 1.0 / f.m0 : 0.0;
      hits_m0 += std::fabs(lambda - 1.0 / c.m0) <= 1.959964 * f.m0_err * lambda * lambda;
    }
    expect_coverage(hits_tau, trials, 0.95, 4.0, "cut-off tau = " + std::to_string(c.tau));
    expect_coverage(hits_m0, trials, 0.95, 4.0, "cut-off 1/m0 for tau = " + std::to_string(c.tau));
  }
}

TEST(CutoffPowerLaw, APurePowerLawGivesNoCutoff) {
  Rng rng(12);
  const auto x = draw_sample(3000, [&] { return draw_power_law(rng, 1.8, 1.0); });
  const CutoffPowerLawFit f = fit_cutoff_power_law(x, {MassKind::continuous, 1.0});
  // Either no cut-off at all or one far beyond the data.
  double max = 0;
  for (const double m : x) max = std::max(max, m);
  EXPECT_TRUE(!std::isfinite(f.m0) || f.m0 > max) << f.m0;
  EXPECT_NEAR(f.tau, 1.8, 4 * f.tau_err);
}

TEST(CutoffPowerLaw, LogIntegralMatchesThePowerLawLimitAndQuadrature) {
  // lambda -> 0 for tau > 1: ln(a^(1-tau) / (tau - 1)), at the fragment exponents (GSL's own
  // gsl_sf_gamma_inc fails this at tau = 1.35 and 1.45, not at 1.5).
  for (const double tau : {1.2, 1.35, 1.45, 1.5, 1.55, 2.5}) {
    const double lambda = 1e-12;
    // Z(lambda) = Z(0) + Gamma(1 - tau) lambda^(tau - 1) + O(lambda): compare with that.
    const double z0 = std::exp(log_cutoff_integral(tau, 0.0, 2.0));
    const double expected = std::log(z0 + std::tgamma(1.0 - tau) * std::pow(lambda, tau - 1.0));
    EXPECT_NEAR(log_cutoff_integral(tau, lambda, 2.0), expected, 1e-8) << tau;
  }
  // Midpoint quadrature of x^-0.5 e^{-x/10} from 1 (tau < 1).
  double sum = 0.0;
  const double h = 1e-3;
  for (double x = 1.0 + h / 2; x < 400.0; x += h) sum += std::pow(x, -0.5) * std::exp(-x / 10.0) * h;
  EXPECT_NEAR(log_cutoff_integral(0.5, 0.1, 1.0), std::log(sum), 1e-6);
  // ... and of x^-1.35 e^{-x/1000} from 1, substituting x = e^y.
  sum = 0.0;
  const double hy = 1e-4;
  for (double y = hy / 2; y < std::log(1e5); y += hy) sum += std::exp(-0.35 * y - std::exp(y) / 1000.0) * hy;
  EXPECT_NEAR(log_cutoff_integral(1.35, 1e-3, 1.0), std::log(sum), 1e-6);
}

}  // namespace
}  // namespace shellfrag
