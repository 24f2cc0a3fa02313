// Criticality analysis: per-control averages, the straightness critical point and exponents
// (recovered from synthetic data generated with known values), their bootstrap errors, and the
// abrupt / continuous classification.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/compare/critical_point.hpp"
#include "shellfrag/compare/critical_point_bootstrap.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/compare/realization_jumps.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

constexpr double kC = 1000.0, kAlpha = 0.66, kBeta = 0.5, kGamma = 0.8;

// Synthetic sweep: R events per control value, each observable times exp(sigma N(0,1)).
// Above c: Mmax/Mtot = 2 (x - c)^-alpha (impact: 0.5, so that no jump of 0.5 occurs), M = 0.5 (x - c)^-gamma. Below c:
// pressure, the shell stays whole (Mmax/Mtot = 1, M undefined); impact, Mmax/Mtot = 0.05 (c - x)^beta and M = 0.5 (c -
// x)^-gamma; M2nd/Mtot peaks at c.
enum class Load { pressure, impact };

std::vector<EventObservables> synthetic(const std::vector<double>& grid, Load load, int events, double sigma,
                                        std::uint64_t seed) {
  Rng rng(seed);
  std::vector<EventObservables> out;
  for (double x : grid) {
    for (int r = 0; r < events; ++r) {
      const auto noise = [&] { return sigma > 0 ? std::exp(sigma * rng.normal()) : 1.0; };
      EventObservables e;
      e.control = x;
      e.seed = static_cast<std::uint64_t>(r);
      e.second_fraction = 0.3 * std::exp(-std::abs(x - kC) / 30.0) * noise();
      if (x > kC) {
        e.largest_fraction = (load == Load::pressure ? 2.0 : 0.5) * std::pow(x - kC, -kAlpha) * noise();
        e.average_mass = 0.5 * std::pow(x - kC, -kGamma) * noise();
        e.fragments = 100;
      } else if (load == Load::pressure) {
        e.largest_fraction = 1.0;
        e.second_fraction = 0.0;
        e.average_mass = NAN;
        e.fragments = 1;
      } else {
        e.largest_fraction = 0.05 * std::pow(kC - x, kBeta) * noise();
        e.average_mass = 0.5 * std::pow(kC - x, -kGamma) * noise();
        e.fragments = 10;
      }
      out.push_back(e);
    }
  }
  return out;
}

const std::vector<double> kPressureGrid{600, 700, 800, 900, 980, 1020, 1050, 1100, 1200, 1400, 1700, 2200, 3000};
const std::vector<double> kImpactGrid{600, 700, 800, 900, 950, 980, 1005, 1030, 1060, 1100, 1200, 1400, 1700, 2200};

TEST(ControlAverages, GroupsByControlWithStandardErrors) {
  std::vector<EventObservables> e(3);
  e[0].control = 2, e[0].largest_fraction = 0.5, e[0].average_mass = 0.1;
  e[1].control = 1, e[1].largest_fraction = 1.0, e[1].average_mass = NAN;
  e[2].control = 2, e[2].largest_fraction = 0.7, e[2].average_mass = NAN;
  const auto a = control_averages(e);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].control, 1.0);
  EXPECT_EQ(a[1].events, 2u);
  EXPECT_DOUBLE_EQ(a[1].largest_fraction.mean, 0.6);
  EXPECT_NEAR(a[1].largest_fraction.error, 0.1, 1e-12);  // sd 0.1414 / sqrt(2)
  EXPECT_EQ(a[1].average_mass.count, 1u);                // the unbroken event is left out
  EXPECT_EQ(a[0].average_mass.count, 0u);
}

TEST(ControlAverages, EventObservablesUseTheMomentsWithoutTheLargest) {
  const std::vector<double> masses{5, 3, 1, 1};
  const EventObservables e = event_observables(7, 2, masses, 10.0);
  EXPECT_DOUBLE_EQ(e.largest_fraction, 0.5);
  EXPECT_DOUBLE_EQ(e.second_fraction, 0.3);
  EXPECT_DOUBLE_EQ(e.average_mass, (9.0 + 1 + 1) / (3 + 1 + 1) / 10.0);
  EXPECT_EQ(e.fragments, 4.0);
}

TEST(CriticalPoint, LogLineIsExactOnAPowerLaw) {
  const std::vector<double> x{2, 3, 5, 9};
  std::vector<double> y;
  for (double v : x) y.push_back(3.0 * std::pow(v - 1.0, -0.7));
  const LineFit f = fit_log_line(x, y, 1.0, true);
  EXPECT_NEAR(f.slope, -0.7, 1e-12);
  EXPECT_NEAR(f.intercept, std::log10(3.0), 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(f.points, 4u);
}

TEST(CriticalPoint, RecoversPressureCriticalPointAndExponentsWithoutNoise) {
  const auto a = control_averages(synthetic(kPressureGrid, Load::pressure, 1, 0.0, 1));
  CriticalOptions o;
  const CriticalPoint p = find_critical_point(a, o);
  EXPECT_EQ(p.bracket_low, 980.0);
  EXPECT_EQ(p.bracket_high, 1020.0);
  EXPECT_NEAR(p.critical, kC, 1e-4);
  EXPECT_NEAR(p.alpha, kAlpha, 1e-5);
  EXPECT_NEAR(p.gamma, kGamma, 1e-5);
  EXPECT_TRUE(std::isnan(p.beta));
  EXPECT_FALSE(p.at_bracket_edge);
  EXPECT_EQ(p.transition, TransitionKind::abrupt);  // drop 0.72 within 4% of c
  EXPECT_EQ(p.largest_above.points, 8u);
}

TEST(CriticalPoint, RecoversImpactCriticalPointAndBothBranchesWithoutNoise) {
  const auto a = control_averages(synthetic(kImpactGrid, Load::impact, 1, 0.0, 1));
  CriticalOptions o;
  const CriticalPoint p = find_critical_point(a, o);
  EXPECT_EQ(p.transition, TransitionKind::continuous);
  EXPECT_TRUE(p.both_branches);
  EXPECT_EQ(p.peak_second, 1005.0);
  EXPECT_EQ(p.bracket_low, 980.0);  // neighbours of the M2nd peak
  EXPECT_EQ(p.bracket_high, 1030.0);
  EXPECT_NEAR(p.critical, kC, 1e-4);
  EXPECT_NEAR(p.alpha, kAlpha, 1e-5);
  EXPECT_NEAR(p.beta, kBeta, 1e-5);
  EXPECT_NEAR(p.gamma, kGamma, 1e-5);
  EXPECT_NEAR(p.gamma_below, kGamma, 1e-5);
}

// The estimates of c and alpha over independent sweeps, with their bootstrap errors.
struct EstimatesOverSweeps {
  std::vector<double> c_hat, alpha_hat, c_sd, alpha_sd;

  void add(const CriticalPoint& p, const CriticalBootstrap& b) {
    c_hat.push_back(p.critical), alpha_hat.push_back(p.alpha);
    c_sd.push_back(b.critical.sd), alpha_sd.push_back(b.alpha.sd);
  }

  static double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  }

  // The mean bootstrap error lies between `low` and `high` times the spread of the estimates.
  void expect_errors_match_spread(double low, double high) const {
    const double true_alpha_sd = spread(alpha_hat).sd, true_c_sd = spread(c_hat).sd;
    EXPECT_GT(mean(alpha_sd), low * true_alpha_sd);
    EXPECT_LT(mean(alpha_sd), high * true_alpha_sd);
    EXPECT_GT(mean(c_sd), low * true_c_sd);
    EXPECT_LT(mean(c_sd), high * true_c_sd);
  }
};

// With noise: the estimate is within 4 bootstrap standard deviations of the truth, and the
// bootstrap standard deviation matches the spread of the estimates over independent data sets
// (within a factor 2: 24 data sets estimate a standard deviation to about 15%).
TEST(CriticalPoint, BootstrapErrorsMatchTheSpreadOverIndependentSweeps) {
  CriticalOptions o;
  EstimatesOverSweeps sweeps;
  for (std::uint64_t s = 0; s < 24; ++s) {
    const auto events = synthetic(kPressureGrid, Load::pressure, 8, 0.15, 100 + s);
    const CriticalPoint p = find_critical_point(control_averages(events), o);
    const CriticalBootstrap b = bootstrap_critical_point(events, p, o, 100, s);
    EXPECT_EQ(b.failed, 0u);
    EXPECT_LT(std::abs(p.critical - kC), 4 * b.critical.sd + 1e-9) << s;
    EXPECT_LT(std::abs(p.alpha - kAlpha), 4 * b.alpha.sd) << s;
    EXPECT_LT(std::abs(p.gamma - kGamma), 4 * b.gamma.sd) << s;
    sweeps.add(p, b);
  }
  sweeps.expect_errors_match_spread(0.5, 2.0);
  EXPECT_LT(std::abs(EstimatesOverSweeps::mean(sweeps.alpha_hat) - kAlpha),
            3 * spread(sweeps.alpha_hat).sd / std::sqrt(24.0) + 0.01);
}

// Seed s is the same mesh at every control value, so one realization's events are correlated
// across the grid. Here each seed carries a factor exp(0.4 z_s) on <Mmax/Mtot> and M, shared by
// all control values, plus a small independent noise: the factor cancels in the slopes and in
// c (the seed average of f_s (x - c)^-alpha is still a pure power law), so the spread of alpha
// and c over independent sweeps is small. Resampling whole seeds keeps the factor shared and
// matches that spread; drawing events independently per control value (the old scheme) turns
// it into noise and gives errors several times too large.
TEST(CriticalPoint, BootstrapResamplesWholeSeedsAcrossControlValues) {
  CriticalOptions o;
  EstimatesOverSweeps sweeps;
  for (std::uint64_t s = 0; s < 16; ++s) {
    auto events = synthetic(kPressureGrid, Load::pressure, 8, 0.03, 300 + s);
    Rng rng(900 + s);
    std::vector<double> factor(8);
    for (double& f : factor) f = std::exp(0.4 * rng.normal());
    for (auto& e : events) {
      if (e.control <= kC) continue;
      e.largest_fraction *= factor[e.seed];
      e.average_mass *= factor[e.seed];
    }
    const CriticalPoint p = find_critical_point(control_averages(events), o);
    const CriticalBootstrap b = bootstrap_critical_point(events, p, o, 100, s);
    EXPECT_EQ(b.failed, 0u);
    sweeps.add(p, b);
  }
  sweeps.expect_errors_match_spread(0.4, 2.5);
}

// A grid with seeds missing at some control values still bootstraps (those values fall back to
// drawing their own events) and gives finite errors.
TEST(CriticalPoint, BootstrapFallsBackWhereSeedsAreMissing) {
  CriticalOptions o;
  auto events = synthetic(kPressureGrid, Load::pressure, 6, 0.1, 77);
  std::erase_if(events, [](const EventObservables& e) { return e.control == 1400 && e.seed == 2; });
  const CriticalPoint p = find_critical_point(control_averages(events), o);
  const CriticalBootstrap b = bootstrap_critical_point(events, p, o, 50, 1);
  EXPECT_EQ(b.failed, 0u);
  EXPECT_GT(b.alpha.sd, 0.0);
  EXPECT_GT(b.critical.sd, 0.0);
  EXPECT_TRUE(b.no_error_reason.empty());
}

// One seed per control value: every replicate is the data itself, so there is no error to give
// (NaN, with the reason), not an error of 0.
TEST(CriticalPoint, OneSeedPerControlValueGivesNoBootstrapError) {
  CriticalOptions o;
  const auto events = synthetic(kPressureGrid, Load::pressure, 1, 0.1, 5);
  const CriticalPoint p = find_critical_point(control_averages(events), o);
  const CriticalBootstrap b = bootstrap_critical_point(events, p, o, 20, 1);
  EXPECT_TRUE(std::isnan(b.alpha.sd));
  EXPECT_TRUE(std::isnan(b.critical.sd));
  EXPECT_TRUE(std::isnan(b.gamma.sd));
  EXPECT_EQ(b.no_error_reason, "no bootstrap error: 1 seed per control value");
}

TEST(CriticalPoint, ClassifiesAbruptContinuousAndUnresolved) {
  CriticalOptions o;
  // Without the two points at the jump, the drop spans 15% of c: not resolved.
  std::vector<double> coarse;
  for (double x : kPressureGrid)
    if (x != 980 && x != 1020) coarse.push_back(x);
  EXPECT_EQ(find_critical_point(control_averages(synthetic(coarse, Load::pressure, 1, 0, 1)), o).transition,
            TransitionKind::unresolved);
  // A jump rounded over two fine steps (half of the seeds broke at c): still abrupt.
  std::vector<EventObservables> rounded = synthetic(kPressureGrid, Load::pressure, 1, 0, 1);
  EventObservables half;
  half.control = kC;
  half.largest_fraction = 0.6;
  half.second_fraction = 0.1;
  half.average_mass = 0.01;
  rounded.push_back(half);
  const CriticalPoint r = find_critical_point(control_averages(rounded), o);
  EXPECT_LT(r.largest_drop, 0.5);
  EXPECT_GE(r.window_drop, 0.5);
  EXPECT_EQ(r.transition, TransitionKind::abrupt);
  // A smooth decrease of the largest fragment: continuous.
  std::vector<EventObservables> smooth;
  for (double x = 500; x <= 2500; x += 50) {
    EventObservables e;
    e.control = x;
    e.largest_fraction = 1.0 / (1.0 + std::exp((x - kC) / 150.0));
    e.second_fraction = 0.2 * std::exp(-std::abs(x - kC) / 100.0);
    e.average_mass = 0.01;
    smooth.push_back(e);
  }
  const CriticalPoint p = find_critical_point(control_averages(smooth), o);
  EXPECT_EQ(p.transition, TransitionKind::continuous);
  EXPECT_LT(p.largest_drop, 0.1);
}

// An abrupt jump is located only to its grid step: c carries (hi - lo) / sqrt(12) beside the
// bootstrap (which, with the bracket held, sees only the fit); a continuous one does not.
TEST(CriticalPoint, AJumpCarriesTheUncertaintyOfItsGridStep) {
  const auto events = synthetic(kPressureGrid, Load::pressure, 4, 0.05, 3);
  CriticalOptions o;
  const CriticalPoint p = find_critical_point(control_averages(events), o);
  ASSERT_EQ(p.transition, TransitionKind::abrupt);
  EXPECT_DOUBLE_EQ(p.grid_resolution, (1020.0 - 980.0) / std::sqrt(12.0));
  const CriticalBootstrap boot = bootstrap_critical_point(events, p, o, 50, 1);
  EXPECT_DOUBLE_EQ(critical_error(p, boot), std::hypot(boot.critical.sd, p.grid_resolution));
  EXPECT_GE(critical_error(p, boot), p.grid_resolution);
  const auto impact = synthetic(kImpactGrid, Load::impact, 4, 0.05, 3);
  const CriticalPoint q = find_critical_point(control_averages(impact), o);
  ASSERT_EQ(q.transition, TransitionKind::continuous);
  EXPECT_EQ(q.grid_resolution, 0.0);
  const CriticalBootstrap qb = bootstrap_critical_point(impact, q, o, 50, 1);
  EXPECT_DOUBLE_EQ(critical_error(q, qb), qb.critical.sd);
  CriticalBootstrap none;  // no bootstrap error (one seed): the step's alone, or NaN
  EXPECT_DOUBLE_EQ(critical_error(p, none), p.grid_resolution);
  EXPECT_TRUE(std::isnan(critical_error(q, none)));
}

// Each seed jumps from whole to shattered at its own load: the seed average falls gradually,
// but every realization drops by 1 within one step. Shells that come apart gradually drop
// little per step.
TEST(RealizationJumps, TellJumpingShellsFromAveragedOnes) {
  std::vector<EventObservables> jumping, gradual;
  for (int step = 0; step <= 40; ++step) {
    const double x = 800.0 + 10.0 * step;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      EventObservables e;
      e.control = x;
      e.seed = seed;
      e.largest_fraction = x < 900.0 + 40.0 * static_cast<double>(seed) ? 1.0 : 0.01;
      jumping.push_back(e);
      e.largest_fraction = 1.0 / (1.0 + std::exp((x - 1000.0 - 10.0 * static_cast<double>(seed)) / 100.0));
      gradual.push_back(e);
    }
  }
  const RealizationJumps j = realization_jumps(jumping, 0.1);
  EXPECT_EQ(j.seeds, 4u);
  EXPECT_EQ(j.drop.count, 4u);
  EXPECT_DOUBLE_EQ(j.drop.mean, 0.99);
  EXPECT_DOUBLE_EQ(j.largest, 0.99);
  EXPECT_EQ(j.drop.error, 0.0);
  // The seed average of the jumping shells: four steps of 0.2475, none as large as 0.5.
  CriticalOptions o;
  const CriticalPoint mean = find_critical_point(control_averages(jumping), o);
  EXPECT_LT(mean.largest_drop, 0.5);
  const RealizationJumps g = realization_jumps(gradual, 0.1);
  EXPECT_LT(g.drop.mean, 0.3);
  EXPECT_GT(g.drop.mean, 0.2);  // 100 of 1000 over a logistic of width 100: about 0.25
  // Only control values within max_step count: a grid 20% apart has no pair.
  std::vector<EventObservables> sparse;
  for (const double x : {500.0, 700.0, 900.0}) {
    EventObservables e;
    e.control = x;
    e.seed = 1;
    e.largest_fraction = x < 800 ? 1.0 : 0.0;
    sparse.push_back(e);
  }
  const RealizationJumps s = realization_jumps(sparse, 0.1);
  EXPECT_EQ(s.seeds, 1u);
  EXPECT_EQ(s.drop.count, 0u);
  EXPECT_TRUE(std::isnan(s.largest));
}

TEST(CriticalPoint, RefusesWhatItCannotFit) {
  CriticalOptions o;
  // The M2nd peak at the last grid value cannot place a bracket.
  std::vector<double> below{600, 700, 800, 900, 950};
  EXPECT_THROW(find_critical_point(control_averages(synthetic(below, Load::impact, 1, 0, 1)), o), InputError);
  o.bracket_low = 2000, o.bracket_high = 2500;  // only one value above
  EXPECT_THROW(find_critical_point(control_averages(synthetic(kPressureGrid, Load::pressure, 1, 0, 1)), o), InputError);
  o.bracket_low = 2500, o.bracket_high = 2000;
  EXPECT_THROW(find_critical_point(control_averages(synthetic(kPressureGrid, Load::pressure, 1, 0, 1)), o), InputError);
}

}  // namespace
}  // namespace shellfrag
