// The final-state stop rule on hand-made strain histories (stop_rule.hpp).
#include "shellfrag/sim/stop_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::sim {
namespace {

struct History {
  std::vector<double> time, strain;
};

// Observations every 0.1 ms from 0 to `until` of strain(t).
template <class F>
History sample(double until, F strain) {
  History h;
  for (int k = 0; k * 1e-4 <= until + 1e-12; ++k) {
    h.time.push_back(k * 1e-4);
    h.strain.push_back(strain(h.time.back()));
  }
  return h;
}

constexpr double kQuiet = 0.002, kMax = 0.02, kEpsC = 0.03;

bool settled(const History& h, double now) {
  return strains_settled(strain_trend(h.time, h.strain, now, kQuiet), now, kQuiet, kMax, kEpsC);
}

TEST(StopRule, TrendTakesTheLargestStrainOfEachHalfWindow) {
  const History h = sample(0.01, [](double t) { return t; });  // strain = t
  const StrainTrend trend = strain_trend(h.time, h.strain, 0.01, kQuiet);
  ASSERT_TRUE(trend.observed);
  EXPECT_NEAR(trend.first_half, 0.0089, 1e-12);  // last sample before now - quiet / 2 = 0.009
  EXPECT_NEAR(trend.second_half, 0.01, 1e-12);
}

TEST(StopRule, DecayingAndSteadyStrainsAreFinal) {
  // A damped breathing oscillation about a static strain of 0.01.
  const History damped = sample(0.01, [](double t) { return 0.01 + 0.01 * std::exp(-500 * t) * std::cos(1240 * t); });
  EXPECT_TRUE(settled(damped, 0.01));
  const History steady = sample(0.01, [](double) { return 0.02; });
  EXPECT_TRUE(settled(steady, 0.01));
}

TEST(StopRule, ACreepThatReachesTheBreakingStrainBeforeMaxTimeIsNotFinal) {
  // Rises 0.001 per half window (1 ms) from 0.02: reaches eps_c = 0.03 ten half windows on,
  // well before max_time.
  const History creep = sample(0.005, [](double t) { return 0.02 + (t - 0.005); });
  EXPECT_FALSE(settled(creep, 0.005));
  // Rising so slowly that eps_c lies beyond max_time at that pace: final.
  const History slow = sample(0.005, [](double t) { return 0.02 + 1e-3 * (t - 0.005); });
  EXPECT_TRUE(settled(slow, 0.005));
}

TEST(StopRule, AWindowWithoutObservationsInBothHalvesIsNotFinal) {
  const History h{{0.0, 0.0095}, {0.01, 0.01}};
  const StrainTrend trend = strain_trend(h.time, h.strain, 0.01, kQuiet);
  EXPECT_FALSE(trend.observed);
  EXPECT_FALSE(strains_settled(trend, 0.01, kQuiet, kMax, kEpsC));
}

// A creeping shell: overdamped node damping (zeta = 2) under P0 = 2600 Pa (the small pressure
// scene, N = 2000). Nothing breaks in the first quiet_time = 4 ms while the strains still rise
// towards eps_c: the old rule stops there with an intact shell; the final-state rule goes on and
// the first spring breaks at 4.1 ms (1697 springs by 50 ms).
TEST(StopRule, ACreepingShellIsNotStoppedBeforeItBreaks) {
  Scene s;
  s.nodes = 2000;
  s.seed = 2005;
  s.loading = Loading::pressure;
  s.pressure = 2600.0;
  s.damping_kind = DampingKind::node;
  s.damping_measure = DampingMeasure::ratio;
  s.damping = 2.0;
  s.max_time = 0.006;
  s.quiet_time = 0.004;
  s.observe_every = 50;
  s.stop_rule = StopRule::quiet;
  const SimulationResult old_rule = simulate(s);
  EXPECT_EQ(old_rule.stop_reason, "quiet");
  EXPECT_TRUE(old_rule.breaks.empty());
  EXPECT_GT(old_rule.observables.max_strain.back(), 0.029);  // close to eps_c = 0.03 and rising
  s.stop_rule = StopRule::final_state;
  const SimulationResult final_rule = simulate(s);
  EXPECT_EQ(final_rule.stop_reason, "max_time");
  ASSERT_FALSE(final_rule.breaks.empty());
  EXPECT_GT(final_rule.breaks.front().time, s.quiet_time);
}

}  // namespace
}  // namespace shellfrag::sim
