// Stiff and extreme scenes (issue 7), each on a small mesh: the run either completes with its
// energy balance inside the monitor's tolerance or fails loudly; never a silent NaN. The
// study rows of the same scenes: data/scenes/extreme/*.toml (shellfrag numerics).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::sim {
namespace {

Scene small_impact(double energy) {
  Scene s;
  s.nodes = 400;
  s.seed = 11;
  s.loading = Loading::impact;
  s.energy = energy;
  s.max_time = 0.004;
  s.quiet_time = 0.002;
  s.observe_every = 20;
  return s;
}

double worst_ratio(const Observables& o) {
  double worst = 0.0;
  for (std::size_t k = 0; k < o.residual.size(); ++k) {
    const double scale = std::max(o.kinetic.front() + std::abs(o.pressure_work[k]),
                                  o.kinetic[k] + o.elastic[k] + o.dissipated[k] + o.broken[k]);
    worst = std::max(worst, std::abs(o.residual[k]) / scale);
  }
  return worst;
}

void expect_sound(const SimulationResult& r, const std::string& what) {
  EXPECT_TRUE(r.completed()) << what << ": " << r.failure;
  EXPECT_TRUE(std::isfinite(worst_ratio(r.observables))) << what;
  const double sum = std::accumulate(r.fragments.mass.begin(), r.fragments.mass.end(), 0.0);
  EXPECT_NEAR(sum, r.total_mass, 1e-12 * r.total_mass) << what;
  for (const double x : r.final_position) ASSERT_TRUE(std::isfinite(x)) << what;
}

// Y x 1000: k/m x 1000, so omega_max x sqrt(1000) and the "auto" step / sqrt(1000); with the
// load scaled alike (E_c ~ Y) and the dashpot by sqrt(1000) (the same damping ratio, which the
// accepted step depends on) the run is the same shell in a faster clock.
TEST(ExtremeScenes, StiffMaterialScalesTheStepAndStaysBalanced) {
  Scene soft = small_impact(2500.0);  // above E_c ~ 570 J (independent of N): the shell breaks
  soft.max_time = 4e-4;
  Scene stiff = soft;
  stiff.youngs_modulus *= 1000.0;
  stiff.energy *= 1000.0;
  stiff.damping *= std::sqrt(1000.0);
  stiff.max_time /= std::sqrt(1000.0);
  stiff.quiet_time /= std::sqrt(1000.0);
  const SimulationResult a = simulate(soft), b = simulate(stiff);
  EXPECT_NEAR(b.stability.power_omega / a.stability.power_omega, std::sqrt(1000.0), 1e-4 * std::sqrt(1000.0));
  EXPECT_NEAR(a.dt / b.dt, std::sqrt(1000.0), 1e-4 * std::sqrt(1000.0));
  expect_sound(b, "stiff");
  EXPECT_LT(worst_ratio(b.observables), 0.01);
  EXPECT_GT(a.breaks.size(), a.mesh.springs.size() / 10);
  EXPECT_NEAR(static_cast<double>(b.breaks.size()), static_cast<double>(a.breaks.size()),
              0.05 * static_cast<double>(a.breaks.size()) + 5.0);
}

// Independent uniform points have near-coincident pairs: tiny springs with huge k/m set
// omega_max. The hard-core process has none, so a step it allows blows up the Poisson mesh.
TEST(ExtremeScenes, PoissonMeshHasAHigherOmegaMaxThanTheHardCoreMesh) {
  Scene poisson = small_impact(100.0);
  poisson.nodes = 2000;
  poisson.damping = 0.0;
  poisson.breaking_strain = 1e300;
  poisson.integrator = "verlet";
  Scene hard = poisson;
  hard.points = PointProcess::hard_core;
  hard.min_distance = 0.7;
  const ShellMesh poisson_mesh = make_mesh(poisson), hard_mesh = make_mesh(hard);
  const ShellModel mp(poisson_mesh, model_parameters(poisson, poisson_mesh));
  const ShellModel mh(hard_mesh, model_parameters(hard, hard_mesh));
  const StabilityEstimate ep = estimate_stability(mp), eh = estimate_stability(mh);
  EXPECT_GT(ep.power_omega, 1.5 * eh.power_omega) << ep.power_omega << " vs " << eh.power_omega;
  // The hard-core mesh's own largest Verlet step, on both meshes, for 4000 steps.
  const double dt = kSafety * 2.0 / eh.power_omega;
  for (Scene* s : {&poisson, &hard}) {
    s->dt = dt;
    s->allow_unstable_dt = true;
    s->max_time = 4000 * dt;
  }
  const SimulationResult rh = simulate(hard, {}, OnFailure::return_result);
  const SimulationResult rp = simulate(poisson, {}, OnFailure::return_result);
  EXPECT_TRUE(rh.completed()) << rh.failure;
  EXPECT_FALSE(rp.completed());
}

// 100 x the critical load (E_c ~ 570 J for the paper's shell, independent of N; P_c ~ 1500
// Pa): most springs break within the first steps, and both schemes keep the balance under the
// default monitor (Verlet's pressure work used to be first order: 7% at "auto" here).
TEST(ExtremeScenes, HundredTimesTheCriticalLoadBreaksAlmostEverythingEarly) {
  for (const auto& entry : integrator_table) {
    Scene impact = small_impact(100.0 * 570.0);
    impact.integrator = std::string(entry.name);
    Scene pressure = impact;
    pressure.loading = Loading::pressure;
    pressure.pressure = 100.0 * 1500.0;
    for (const Scene* s : {&impact, &pressure}) {
      const SimulationResult r = simulate(*s);
      const std::string what = std::string(entry.name) + (s == &impact ? " impact" : " pressure");
      expect_sound(r, what);
      EXPECT_LT(worst_ratio(r.observables), 0.02) << what;
      ASSERT_GT(r.breaks.size(), r.mesh.springs.size() / 2) << what;
      // Half of all springs are gone within the first 10% of the run.
      EXPECT_LT(r.breaks[r.mesh.springs.size() / 2].step, r.steps / 10 + 50) << what;
    }
  }
}

// Without damping Gear's highest mode grows by ~(omega dt)^6 / 30 per step: at the largest
// step it accepts (omega dt = 0.9) the monitor stops an unbroken run within a few thousand
// steps, while Verlet at the same step keeps its energy to a bounded error.
TEST(ExtremeScenes, UndampedGearAtItsLargestAcceptedStepIsStoppedVerletIsNot) {
  Scene s = small_impact(50.0);
  s.damping = 0.0;
  s.breaking_strain = 1e300;
  s.integrator = "gear";
  s.observe_every = 50;
  const SimulationResult probe = [&] {
    Scene p = s;
    p.max_time = 1e-9;
    return simulate(p);
  }();
  s.dt = probe.stable_dt;     // = kSafety * 1.0 / omega_max, accepted
  s.max_time = 20000 * s.dt;  // the fastest modes grow by ~3e-3 per step here
  s.quiet_time = 1.0;
  const SimulationResult gear = simulate(s, {}, OnFailure::return_result);
  EXPECT_FALSE(gear.completed());
  EXPECT_GT(gear.failed_step, 50);
  s.integrator = "verlet";
  const SimulationResult verlet = simulate(s);
  expect_sound(verlet, "verlet");
  EXPECT_LT(worst_ratio(verlet.observables), 0.01);
  // With the paper's damping Gear runs at half that step ("auto") without trouble.
  s.integrator = "gear";
  s.dt = 0.0;
  s.damping = 0.1;
  expect_sound(simulate(s), "gear damped, auto");
}

// eps_c -> 0: every spring breaks at once, each node a fragment in free flight (no force, no
// damping: kinetic energy stays E0 - broken energy); eps_c huge: nothing breaks.
TEST(ExtremeScenes, BreakingStrainNearZeroBreaksEverythingAndHugeBreaksNothing) {
  Scene s = small_impact(500.0);
  s.breaking_strain = 1e-9;
  const SimulationResult all = simulate(s);
  expect_sound(all, "eps_c 1e-9");
  EXPECT_EQ(all.breaks.size(), all.mesh.springs.size());
  EXPECT_EQ(all.fragments.mass.size(), all.mesh.positions.size());
  EXPECT_LE(all.breaks.back().step, 3);
  EXPECT_EQ(all.stop_reason, "final");  // nothing left to break: final after quiet_time
  const auto& o = all.observables;
  EXPECT_NEAR(o.kinetic.back(), o.kinetic.front(), 1e-3 * o.kinetic.front());
  s.breaking_strain = 1e6;
  const SimulationResult none = simulate(s);
  expect_sound(none, "eps_c 1e6");
  EXPECT_TRUE(none.breaks.empty());
  EXPECT_EQ(none.fragments.mass.size(), 1u);
  // quiet_time passes with no break (counted from t = 0) and the breathing strains do not grow.
  EXPECT_EQ(none.stop_reason, "final");
}

// A heavily damped shell (gamma = 5 kg/s on N = 300: damping ratio of the worst pair ~0.5)
// runs 2000 steps cleanly at the step simulate() accepts, which folds the dashpot into the
// limit (integrator.hpp damped_omega_dt_limit); at the undamped limit kSafety (omega dt)_max
// / omega_max it blows up (measured: Verlet at omega dt 0.84, Gear at 0.26).
TEST(ExtremeScenes, HeavilyDampedShellRunsCleanlyAtTheAcceptedStep) {
  for (const auto& entry : integrator_table) {
    Scene s = small_impact(0.0);
    s.nodes = 300;
    s.energy = 0.0;
    s.velocity = 1.0;
    s.damping = 5.0;
    s.breaking_strain = 1e300;
    s.quiet_time = 1.0;
    s.integrator = std::string(entry.name);
    Scene probe = s;
    probe.max_time = 1e-9;
    const SimulationResult p = simulate(probe);
    EXPECT_LT(p.stable_dt, 0.5 * kSafety * entry.stable_omega_dt / p.stability.power_omega) << entry.name;
    s.dt = p.stable_dt;
    s.max_time = 2000 * s.dt;
    const SimulationResult r = simulate(s, {}, OnFailure::return_result);
    EXPECT_TRUE(r.completed()) << entry.name << ": " << r.failure;
    EXPECT_LT(worst_ratio(r.observables), 0.01) << entry.name;
    s.dt = kSafety * entry.stable_omega_dt / p.stability.power_omega;  // the undamped limit
    s.allow_unstable_dt = true;
    s.max_time = 2000 * s.dt;
    EXPECT_FALSE(simulate(s, {}, OnFailure::return_result).completed()) << entry.name;
  }
}

}  // namespace
}  // namespace shellfrag::sim
