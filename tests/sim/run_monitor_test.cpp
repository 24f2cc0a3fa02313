// The checks every run makes (simulation.hpp): non-finite state after each step, energy
// balance at each observation; a failed run stops, names step and quantity, and keeps only the
// last good state.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/simulation.hpp"
#include "sim/elastic_impact_scene.hpp"
#include "support/error_message.hpp"

namespace shellfrag::sim {
namespace {

Scene small(std::string integrator) { return testing::elastic_impact_scene(std::move(integrator), 300, 5, 0.002); }

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Everything in a failed result ends at the last good observation and is finite.
void expect_last_good_state(const SimulationResult& r) {
  ASSERT_FALSE(r.completed());
  EXPECT_GT(r.failed_step, 0);
  ASSERT_FALSE(r.observables.step.empty());
  EXPECT_EQ(r.observables.step.back(), r.steps);
  EXPECT_LT(r.steps, r.failed_step);
  EXPECT_DOUBLE_EQ(r.end_time, static_cast<double>(r.steps) * r.dt);
  EXPECT_EQ(r.stop_reason, std::string(status_name(r.status)));
  EXPECT_TRUE(all_finite(r.final_position));
  for (const auto* series : {&r.observables.kinetic, &r.observables.elastic, &r.observables.residual,
                             &r.observables.volume, &r.observables.pressure_work}) {
    EXPECT_TRUE(all_finite(*series));
  }
  for (const auto& b : r.breaks) EXPECT_LE(b.step, r.steps);
  const double sum = std::accumulate(r.fragments.mass.begin(), r.fragments.mass.end(), 0.0);
  EXPECT_NEAR(sum, r.total_mass, 1e-12 * r.total_mass);
}

// Verlet far beyond its limit (omega dt = 6): with springs that never break the state
// overflows within a few hundred steps. With the energy monitor off, the non-finite check
// stops it and names the node. (With breaking_strain = 1e6 the exploding mesh tears apart
// at that strain and its pieces fly off with finite, absurd energies: then only the energy
// monitor sees it, the next test.)
TEST(RunMonitor, NonFiniteStateStopsTheRunNamingStepAndNode) {
  for (const char* integrator : {"verlet", "gear"}) {
    Scene s = small(integrator);
    SimulationResult probe = simulate([&] {
      Scene p = s;
      p.max_time = 1e-9;
      return p;
    }());
    s.dt = 6.0 / probe.stability.power_omega;
    s.max_time = 5000 * s.dt;
    s.breaking_strain = 1e300;
    s.allow_unstable_dt = true;
    s.energy_tolerance = std::numeric_limits<double>::infinity();
    s.observe_every = 1000000;  // only the last step would be observed: the step check must act
    const SimulationResult r = simulate(s, {}, OnFailure::return_result);
    EXPECT_EQ(r.status, RunStatus::non_finite) << integrator;
    EXPECT_EQ(r.failure.rfind("step " + std::to_string(r.failed_step) + " (t = ", 0), 0u) << r.failure;
    EXPECT_NE(r.failure.find(" is not finite"), std::string::npos) << r.failure;
    EXPECT_NE(r.failure.find("node "), std::string::npos) << r.failure;
    EXPECT_LT(r.failed_step, 2000) << integrator;
    expect_last_good_state(r);
    EXPECT_EQ(r.steps, 0);  // observed only at step 0
    // The default: an error with the same message, no result.
    const std::string message = testing::error_message_of<NumericalError>([&] { (void)simulate(s); });
    EXPECT_NE(message.find(r.failure), std::string::npos) << message;
    EXPECT_NE(message.find("lower time.dt"), std::string::npos) << message;
  }
}

// Slightly beyond Verlet's limit the shell's highest mode grows by a few percent per step:
// the energy balance monitor stops the run before any value overflows.
TEST(RunMonitor, EnergyBalanceViolationStopsTheRunBeforeOverflow) {
  Scene s = small("verlet");
  const SimulationResult ok = simulate(s);
  EXPECT_TRUE(ok.completed());
  EXPECT_EQ(ok.failed_step, -1);
  EXPECT_TRUE(ok.failure.empty());
  s.dt = 2.1 / ok.stability.power_omega;
  s.allow_unstable_dt = true;
  s.max_time = 20000 * s.dt;
  const SimulationResult r = simulate(s, {}, OnFailure::return_result);
  ASSERT_EQ(r.status, RunStatus::energy_balance) << r.failure;
  EXPECT_NE(r.failure.find("energy balance residual "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("exceeds the tolerance "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("monitor.energy_tolerance = 0.05"), std::string::npos) << r.failure;
  EXPECT_EQ(r.failed_step % s.observe_every, 0);  // found at an observation
  expect_last_good_state(r);
  EXPECT_EQ(r.failed_step - r.steps, s.observe_every);
}

// A tolerance tighter than the scheme's own error fires on an ordinary breaking run, and the
// run keeps its breaks up to the last good observation only.
TEST(RunMonitor, TightToleranceStopsAnOrdinaryRunAndKeepsItsBreaksUpToTheLastGoodStep) {
  Scene s = small("gear");
  s.breaking_strain = 0.03;
  s.velocity = 80.0;
  s.damping = 0.1;
  s.max_time = 0.003;
  const SimulationResult full = simulate(s);
  ASSERT_GT(full.breaks.size(), 100u);
  double worst = 0.0;  // the worst residual ratio the default tolerance must allow
  for (std::size_t k = 0; k < full.observables.residual.size(); ++k) {
    const auto& o = full.observables;
    const double scale = std::max(o.kinetic.front() + std::abs(o.pressure_work[k]),
                                  o.kinetic[k] + o.elastic[k] + o.dissipated[k] + o.broken[k]);
    worst = std::max(worst, std::abs(o.residual[k]) / scale);
  }
  EXPECT_LT(worst, 0.1 * s.energy_tolerance);
  EXPECT_GT(worst, 1e-7);
  s.energy_tolerance = 0.5 * worst;
  const SimulationResult r = simulate(s, {}, OnFailure::return_result);
  ASSERT_EQ(r.status, RunStatus::energy_balance);
  expect_last_good_state(r);
  // Up to the last good step the failed run is the full run, bit for bit.
  ASSERT_LE(r.breaks.size(), full.breaks.size());
  for (std::size_t k = 0; k < r.breaks.size(); ++k) EXPECT_EQ(r.breaks[k].spring, full.breaks[k].spring);
  if (r.breaks.size() < full.breaks.size()) {
    EXPECT_GT(full.breaks[r.breaks.size()].step, r.steps);
  }
  for (std::size_t k = 0; k < r.intact.size(); ++k) {
    const bool broken_before = std::any_of(r.breaks.begin(), r.breaks.end(),
                                           [&](const SpringBreak& b) { return b.spring == static_cast<int>(k); });
    EXPECT_EQ(r.intact[k] == 0, broken_before) << k;
  }
  EXPECT_EQ(r.observables.kinetic, std::vector<double>(full.observables.kinetic.begin(),
                                                       full.observables.kinetic.begin() +
                                                           static_cast<std::ptrdiff_t>(r.observables.kinetic.size())));
}

// Pressure from rest: the work is summed per step by the trapezoidal rule from powers at an
// O(dt^2) estimate of v(t + dt) (both schemes), so the balance holds from the first step on (a
// one-sided sum would be off by W / steps: 50% after two steps).
TEST(RunMonitor, EnergyBalanceHoldsFromTheFirstStepUnderPressure) {
  for (const auto& entry : integrator_table) {
    Scene s = small(std::string(entry.name));
    s.loading = Loading::pressure;
    s.pressure = 300.0;
    s.observe_every = 1;
    s.max_time = 2e-4;
    const SimulationResult r = simulate(s);
    const auto& o = r.observables;
    for (std::size_t k = 2; k < o.residual.size(); ++k) {
      EXPECT_LT(std::abs(o.residual[k]), 1e-3 * o.pressure_work[k]) << entry.name << " step " << o.step[k];
    }
  }
}

TEST(RunMonitor, ToleranceIsASceneKey) {
  Config c = Config::from_string("[load]\npressure = 1.0\n[monitor]\nenergy_tolerance = 0.01\n", "s.toml");
  EXPECT_DOUBLE_EQ(read_scene(c).energy_tolerance, 0.01);
  EXPECT_NE(c.resolved().find("energy_tolerance = 0.01"), std::string::npos);
  Config d = Config::from_string("[load]\npressure = 1.0\n", "s.toml");
  EXPECT_DOUBLE_EQ(read_scene(d).energy_tolerance, 0.05);
  Config bad = Config::from_string("[load]\npressure = 1.0\n[monitor]\nenergy_tolerance = 0.0\n", "s.toml");
  const std::string message = testing::error_message_of<InputError>([&] { (void)read_scene(bad); });
  EXPECT_NE(message.find("monitor.energy_tolerance"), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag::sim
