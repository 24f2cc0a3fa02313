// The work-precision study on tiny shells: measured orders of the schemes where the theory is
// clear (undamped intact shell), the blow-up steps against the oscillator limits, the fracture
// observables with their seed spread.
#include "shellfrag/sim/work_precision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/simulation.hpp"
#include "support/error_message.hpp"

namespace shellfrag::sim {
namespace {

Scene tiny() {
  Scene s;
  s.nodes = 300;
  s.seed = 3;
  s.loading = Loading::impact;
  s.velocity = 5.0;  // max strain v0 / (omega R) ~ 0.004: nothing breaks
  s.damping = 0.0;
  s.max_time = 3e-4;  // t_a = max_time (< two breathing periods): a short intact phase
  s.quiet_time = 1.0;
  return s;
}

double order_of(const WorkPrecisionStudy& s, const std::string& integrator, const std::string& observable) {
  for (const auto& o : s.orders) {
    if (o.integrator == integrator && o.observable == observable) return o.order;
  }
  return std::nan("");
}

double error_of(const WorkPrecisionStudy& s, const std::string& integrator, const std::string& observable, int level) {
  for (const auto& p : s.ladder) {
    if (p.integrator == integrator && p.observable == observable && p.level == level) return p.error;
  }
  return std::nan("");
}

const StabilityRow& row_of(const WorkPrecisionStudy& s, const std::string& integrator) {
  for (const auto& r : s.stability) {
    if (r.integrator == integrator) return r;
  }
  throw std::logic_error("no row " + integrator);
}

// Undamped and unbroken: Verlet second order in positions and energy; Verlet blows up at
// omega_max dt = 2, Gear near 1.056 (integrator.hpp).
TEST(WorkPrecision, MeasuredOrdersAndBlowUpStepsMatchTheSchemesOnAnUndampedShell) {
  WorkPrecisionOptions o;
  o.levels = 4;
  o.fracture = false;
  o.bisections = 6;
  o.stability_steps = 1000;
  const WorkPrecisionStudy s = run_work_precision(tiny(), "tiny", o);
  EXPECT_EQ(s.nodes, 300);
  EXPECT_FALSE(std::isfinite(s.first_break_time));
  // t_a: a multiple of dt_0, min(two breathing periods, max_time) here.
  EXPECT_NEAR(std::remainder(s.position_time, s.dt0), 0.0, 1e-12 * s.position_time);
  EXPECT_LE(s.position_time, 3e-4);
  EXPECT_DOUBLE_EQ(s.dt0, kSafety * 2.0 / s.omega_power);
  EXPECT_EQ(s.ladder.size(), integrator_table.size() * 4 * 3);  // 3 intact-phase observables
  double smallest = 1.0;  // the reference must be far more accurate than every level
  for (const auto& p : s.ladder) {
    if (p.observable == "position") smallest = std::min(smallest, p.error);
  }
  EXPECT_LT(s.reference_position_error, 0.05 * smallest);
  EXPECT_NEAR(order_of(s, "verlet", "position"), 2.0, 0.2);
  EXPECT_NEAR(order_of(s, "verlet", "energy"), 2.0, 0.2);
  for (const auto& o : s.orders) {  // the asymptotic range: Verlet's level 0 (omega dt 1.8) is left out
    if (o.integrator == "verlet" && o.observable == "position") {
      EXPECT_EQ(o.points, 3);
      ASSERT_EQ(o.local_slopes.size(), 2u);
      for (const double slope : o.local_slopes) EXPECT_NEAR(slope, 2.0, 0.2);
      EXPECT_FALSE(o.curved);
    }
    EXPECT_EQ(o.at_floor, o.points < 3) << o.integrator << " " << o.observable;
    if (o.at_floor) {
      EXPECT_TRUE(std::isnan(o.order));
    }
  }
  // Gear from start values b0, c0 by central differences (gear_integrator.cpp): measured 5.0
  // here (levels 1-3, omega dt 0.9 .. 0.225); with b = c = 0 it was 2.0 (an O(dt^2) start error
  // that nothing damps; on x'' = -x from x = 0, v = 1: order 2 with b0 = 0, ~5 with b0 = -1).
  // Only levels 2-3 are in Gear's asymptotic range (omega dt <= 0.528) and above the floor:
  // fewer than 3, so no fitted order; the slope from level 1 (omega dt 0.9) to 2 instead.
  EXPECT_TRUE(std::isnan(order_of(s, "gear", "position")));
  EXPECT_GE(std::log2(error_of(s, "gear", "position", 1) / error_of(s, "gear", "position", 2)), 3.5);
  for (const auto& o : s.orders) EXPECT_NE(o.observable, "breathing");  // a model floor, no order
  for (const auto& g : s.ladder) {  // still more accurate than Verlet at every stable level
    if (g.integrator != "gear" || g.observable != "position" || g.level == 0) continue;
    for (const auto& v : s.ladder) {
      if (v.integrator == "verlet" && v.observable == "position" && v.level == g.level) {
        EXPECT_LT(g.error, v.error) << g.level;
      }
    }
  }
  for (const auto& p : s.ladder) {
    EXPECT_GT(p.wall_seconds, 0.0);
    if (p.status == "completed") {
      EXPECT_EQ(p.steps, static_cast<std::int64_t>(std::llround(s.position_time / p.dt)));
    }
  }
  EXPECT_NEAR(row_of(s, "verlet").blowup_omega_dt, 2.0, 0.1);
  EXPECT_NEAR(row_of(s, "gear").blowup_omega_dt, 1.056, 0.12);
  EXPECT_LT(row_of(s, "verlet").stable_dt, row_of(s, "verlet").blowup_dt);
  EXPECT_GE(s.omega_gershgorin, s.omega_power);
  EXPECT_EQ(row_of(s, "verlet").auto_status, "completed");
  EXPECT_FALSE(row_of(s, "gear").blowup_reason.empty());
}

// With the spring dashpot both schemes stay second order (or better) in positions and in the
// energy residual: Verlet's evaluation sees the full-step velocity estimate (was v(t + dt/2):
// positions order 1.2 and residual order 0.7-1 here) and the work is summed by the trapezoid.
// Slopes over levels 1-3 (omega dt 0.9 .. 0.225), from the ladder's errors.
TEST(WorkPrecision, DampedShellKeepsSecondOrderInPositionsAndResidual) {
  Scene scene = tiny();
  scene.damping = 1.0;  // the dashpot's term well above rounding
  WorkPrecisionOptions o;
  o.levels = 4;
  o.fracture = false;
  o.stability = false;
  const WorkPrecisionStudy s = run_work_precision(scene, "damped", o);
  auto error_at = [&](const std::string& integrator, const std::string& observable, int level) {
    for (const auto& p : s.ladder) {
      if (p.integrator == integrator && p.observable == observable && p.level == level) return p.error;
    }
    return std::nan("");
  };
  for (const std::string observable : {"position", "energy"}) {
    for (const std::string integrator : {"verlet", "gear"}) {
      const double e1 = error_at(integrator, observable, 1), e2 = error_at(integrator, observable, 2),
                   e3 = error_at(integrator, observable, 3);
      const double slope12 = std::log2(e1 / e2), slope23 = std::log2(e2 / e3);
      const std::string what =
          integrator + " " + observable + " " + std::to_string(slope12) + " " + std::to_string(slope23);
      EXPECT_GT(slope12, 1.8) << what;
      EXPECT_GT(slope23, 1.8) << what;
      if (integrator == "verlet") {
        EXPECT_LT(slope23, 2.2) << what;
      }
    }
  }
}

// After fracture the observables come with their spread over seeds (other meshes).
TEST(WorkPrecision, FractureObservablesComeWithTheSeedSpread) {
  Scene scene = tiny();
  scene.velocity = 80.0;
  scene.damping = 0.1;
  scene.max_time = 0.003;
  scene.quiet_time = 0.001;
  WorkPrecisionOptions o;
  o.levels = 2;
  o.seeds = 2;
  o.bisections = 2;
  o.stability_steps = 200;
  const WorkPrecisionStudy s = run_work_precision(scene, "tiny-fracture", o);
  ASSERT_TRUE(std::isfinite(s.first_break_time));
  EXPECT_LT(s.position_time, s.first_break_time);
  std::map<std::string, int> count;
  for (const auto& p : s.ladder) {
    ++count[p.observable];
    if (p.observable == "fragments" || p.observable == "broken_curve") {
      EXPECT_GT(p.noise_floor, 0.0) << p.observable;
      if (p.status == "completed") {
        EXPECT_TRUE(std::isfinite(p.error)) << p.integrator << p.level;
      }
    }
  }
  EXPECT_EQ(count["fragments"], 2 * 2);
  for (const auto& p : s.ladder) {  // the finest level completes with both schemes
    if (p.level == 1) {
      EXPECT_EQ(p.status, "completed") << p.integrator << " " << p.observable;
    }
  }
  // Levels within 2 halvings of the fracture reference (here level 1 of 0-1) are not fitted;
  // one level left: no order, "at floor".
  for (const auto& o : s.orders) {
    if (o.observable == "fragments" || o.observable == "broken_curve") {
      EXPECT_TRUE(o.at_floor) << o.integrator << " " << o.observable;
      EXPECT_LE(o.points, 1);
    }
  }
  EXPECT_EQ(count["energy_fracture"], 2 * 2);
  bool spread = false;
  for (const auto& r : s.reference_spread) {
    if (r.observable == "fragments") spread = r.sd > 0.0 && r.mean > 10.0;
  }
  EXPECT_TRUE(spread);
  o.ladder = false;
  const WorkPrecisionStudy only = run_work_precision(scene, "tiny-fracture", o);
  EXPECT_TRUE(only.ladder.empty());
  EXPECT_EQ(only.stability.size(), integrator_table.size());
}

TEST(WorkPrecision, LogLogSlopeAndBadOptions) {
  EXPECT_NEAR(log_log_slope({1.0, 2.0, 4.0}, {3.0, 3.0 * std::pow(2.0, 2.5), 3.0 * std::pow(4.0, 2.5)}), 2.5, 1e-12);
  EXPECT_TRUE(std::isnan(log_log_slope({1.0, 2.0}, {1.0, 0.0})));  // one usable pair
  WorkPrecisionOptions o;
  o.levels = 0;
  EXPECT_THROW((void)run_work_precision(tiny(), "x", o), InputError);
  o.levels = 3;
  o.threads = 0;
  EXPECT_THROW((void)run_work_precision(tiny(), "x", o), InputError);
  o.threads = 1;
  o.reference_integrator = "euler";
  EXPECT_THROW((void)run_work_precision(tiny(), "x", o), InputError);
}

// The intact-phase reference is the breathing mode's solution, which a shell falling onto a
// plate does not follow: such a scene is refused by name before any run.
TEST(WorkPrecision, PlateImpactIsRefusedForWantOfAReference) {
  Scene scene = tiny();
  scene.loading = Loading::impact;
  scene.impact = ImpactMotion::plate;
  const std::string message = testing::error_message_of<InputError>(
      [&] { (void)run_work_precision(scene, "drop.toml", WorkPrecisionOptions{}); });
  EXPECT_NE(message.find("drop.toml: load.impact = \"plate\""), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag::sim
