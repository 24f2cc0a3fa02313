// The data collapse recovers delta and tau from fragment masses drawn from the scaling form
// F(m) = M^-delta phi(m / M), phi(u) ~ u^-tau exp(-u / u0).
#include "shellfrag/compare/data_collapse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/compare/critical_point_bootstrap.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

constexpr double kTau = 1.35, kDelta = 1.6, kXmin = 1e-5;

// Z = integral over [xmin, inf) of m^-tau exp(-m / m0) dm = m0^(1-tau) Gamma(1 - tau, xmin / m0),
// from the series of the incomplete gamma function (z = xmin / m0 <= 0.005 here: 3 terms).
double normalisation(double m0) {
  const double s = 1.0 - kTau, z = kXmin / m0;
  const double upper = std::tgamma(s) - std::pow(z, s) / s + std::pow(z, s + 1) / (s + 1);
  return std::pow(m0, s) * upper;
}

// Per control value k: cut-off m0_k, and n_k fragments per event so that the number per unit
// mass F = n p(m) = (n / Z) m^-tau exp(-m / m0) scales as m0^-delta at fixed m / m0.
std::vector<std::vector<CollapseEvent>> synthetic(int curves, int events, std::uint64_t seed,
                                                  std::vector<double>& controls) {
  std::vector<std::vector<CollapseEvent>> out(curves);
  controls.clear();
  for (int k = 0; k < curves; ++k) {
    const double m0 = 0.002 * std::pow(2.0, k);
    const double n = 2.0 * normalisation(m0) * std::pow(m0, kTau - kDelta);
    controls.push_back(1000.0 + 100.0 * k);
    for (int r = 0; r < events; ++r) {
      Rng rng = Rng::stream(seed, static_cast<std::uint64_t>(k * 1000 + r));
      CollapseEvent e;
      e.seed = static_cast<std::uint64_t>(r);
      e.masses = draw_sample(static_cast<std::size_t>(std::lround(n)),
                             [&] { return draw_cutoff_power_law(rng, kTau, m0, kXmin); });
      e.average_mass = event_observables(0, 0, e.masses, 1.0).average_mass;
      out[k].push_back(std::move(e));
    }
  }
  return out;
}

TEST(DataCollapse, RecoversDeltaAndTauWithinTheirBootstrapErrors) {
  std::vector<double> controls;
  const auto curves = synthetic(5, 6, 7, controls);
  CollapseOptions o;
  o.min_mass = 10 * kXmin;
  const DataCollapse d = collapse_distributions(controls, curves, o);
  const CollapseBootstrap b = bootstrap_collapse(controls, curves, o, 60, 3);
  ASSERT_GT(b.replicates, 50u);
  EXPECT_GT(d.overlaps, 20u);
  EXPECT_GT(b.delta_sd, 0.0);
  EXPECT_LT(std::abs(d.delta - kDelta), 4 * b.delta_sd) << d.delta << " +- " << b.delta_sd;
  EXPECT_LT(std::abs(d.tau - kTau), 4 * b.tau_sd) << d.tau << " +- " << b.tau_sd;
  EXPECT_LT(d.quality, 0.1);  // decades
  ASSERT_EQ(d.curves.size(), 5u);
  EXPECT_GT(d.curves[4].average_mass, 10 * d.curves[0].average_mass);
}

TEST(DataCollapse, AWrongScalingGivesAnotherDelta) {
  // Fragment counts independent of M: F M^delta collapses for delta = tau instead.
  std::vector<double> controls;
  auto curves = synthetic(5, 4, 11, controls);
  for (auto& curve : curves) {
    for (auto& e : curve) e.masses.resize(std::min<std::size_t>(e.masses.size(), curves[4][0].masses.size()));
  }
  CollapseOptions o;
  o.min_mass = 10 * kXmin;
  const DataCollapse d = collapse_distributions(controls, curves, o);
  EXPECT_LT(d.delta, kDelta - 0.1);
}

// A curve outside the scaling regime (M a few times the resolution: a bin or two, all at large
// m/M, here with 50 times too many fragments) is left out instead of pulling delta.
TEST(DataCollapse, LeavesOutCurvesBelowTheScalingRegime) {
  std::vector<double> controls;
  auto curves = synthetic(5, 6, 7, controls);
  CollapseOptions o;
  o.min_mass = 10 * kXmin;
  const DataCollapse clean = collapse_distributions(controls, curves, o);
  std::vector<CollapseEvent> bad(3);
  for (auto& e : bad) {
    for (int i = 0; i < 500; ++i) e.masses.push_back(o.min_mass * (1.2 + 0.003 * i));
    e.average_mass = 2.5 * o.min_mass;
  }
  curves.push_back(bad);
  controls.push_back(2000);
  const DataCollapse d = collapse_distributions(controls, curves, o);
  ASSERT_EQ(d.curves.size(), 6u);
  EXPECT_FALSE(d.curves[5].used);
  EXPECT_EQ(d.curves_used, 5u);
  EXPECT_NEAR(d.delta, clean.delta, 1e-12);
  EXPECT_NEAR(d.tau, clean.tau, 1e-12);
}

// Curve A has an empty bin between two others: curve B's points that fall in that gap are not
// compared with a line drawn across it. B's u = 0.158 and 1.58 lie in A's gap; A's u = 0.0316
// lies between two adjacent bins of B: one pair.
TEST(DataCollapse, DoesNotInterpolateAcrossAnEmptyBin) {
  std::vector<double> controls{1, 2};
  std::vector<std::vector<CollapseEvent>> curves(2);
  CollapseEvent a, b;
  a.average_mass = 1e-2, b.average_mass = 2e-2;
  for (int i = 0; i < 10; ++i) {
    a.masses.push_back(2e-4), a.masses.push_back(2e-2);
    b.masses.push_back(2e-4), b.masses.push_back(2e-3), b.masses.push_back(2e-2);
  }
  curves[0].push_back(a), curves[1].push_back(b);
  CollapseOptions o;
  o.bins_per_decade = 1;
  o.min_mass = 1e-4;
  const DataCollapse d = collapse_distributions(controls, curves, o);
  ASSERT_EQ(d.curves[0].u.size(), 2u);
  EXPECT_EQ(d.overlaps, 1u);
  EXPECT_TRUE(std::isfinite(d.delta));
}

// tau is not reported when its fit range is too short: NaN with the reason.
TEST(DataCollapse, NoTauFromTooShortARange) {
  std::vector<double> controls;
  const auto curves = synthetic(5, 6, 7, controls);
  CollapseOptions o;
  o.min_mass = 10 * kXmin;
  o.min_tau_decades = 4;  // the curves span about 1-2.5 decades below u = 1
  const DataCollapse d = collapse_distributions(controls, curves, o);
  EXPECT_TRUE(std::isfinite(d.delta));
  EXPECT_TRUE(std::isnan(d.tau));
  EXPECT_GT(d.tau_decades, 1.0);
  EXPECT_LT(d.tau_decades, 4.0);
  EXPECT_NE(d.tau_reason.find("decades of m/M below 1"), std::string::npos) << d.tau_reason;
  o.min_tau_decades = 1;
  EXPECT_TRUE(std::isfinite(collapse_distributions(controls, curves, o).tau));
}

TEST(DataCollapse, OneEventPerCurveGivesNoBootstrapError) {
  std::vector<double> controls;
  const auto curves = synthetic(4, 1, 5, controls);
  const CollapseBootstrap b = bootstrap_collapse(controls, curves, {}, 20, 1);
  EXPECT_TRUE(std::isnan(b.delta_sd));
  EXPECT_TRUE(std::isnan(b.tau_sd));
  EXPECT_EQ(b.no_error_reason, kOneSeedReason);
}

TEST(DataCollapse, NeedsTwoCurves) {
  std::vector<double> controls{1.0};
  std::vector<std::vector<CollapseEvent>> curves(1);
  curves[0].push_back({{0.1, 0.2}, 0.15});
  EXPECT_THROW(collapse_distributions(controls, curves, {}), InputError);
}

}  // namespace
}  // namespace shellfrag
