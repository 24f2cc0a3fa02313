// Whole runs on small shells: conservation laws for every integrator, the paper's energetics
// under pressure, the breathing frequency, determinism across thread counts, dt refusal.
#include "shellfrag/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <tuple>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/sim/integrator.hpp"
#include "sim/elastic_impact_scene.hpp"
#include "sim/two_node_mesh.hpp"
#include "support/error_message.hpp"

namespace shellfrag::sim {
namespace {

Scene small_scene(std::string integrator) {
  return testing::elastic_impact_scene(std::move(integrator), 500, 17, 0.01);
}

// C of E_el = C e^2 for a uniform expansion by 1 + e: every spring stretches by e L0, so
// E_el = sum k (e L0)^2 / 2 = e^2 (Y th / 2) sum w L0 (k = Y th w / L0). With the planar cell
// rule A_i = sum_j L_ij w_ij / 4, sum w L0 = 2 * 4 pi R^2, i.e. C = 4 pi R^2 Y th.
double mesh_c(const SimulationResult& r, const Scene& s) {
  double sum = 0.0;
  for (std::size_t k = 0; k < r.mesh.springs.size(); ++k) sum += r.mesh.dual_length[k] * r.mesh.rest_length[k];
  return 0.5 * s.youngs_modulus * s.thickness * sum;
}

class EveryIntegrator : public ::testing::TestWithParam<std::string_view> {};

// Undamped, unbroken impact: E_kin + E_el stays at E0 = M v0^2 / 2. Tolerance 2e-4 of E0 at
// dt = "auto" (half the stable limit) over ~8 breathing periods.
TEST_P(EveryIntegrator, ConservesEnergyWithoutDampingOrBreaking) {
  const Scene scene = small_scene(std::string(GetParam()));
  const SimulationResult r = simulate(scene);
  const double e0 = 0.5 * r.total_mass * scene.velocity * scene.velocity;
  double worst = 0.0;
  for (const double res : r.observables.residual) worst = std::max(worst, std::abs(res));
  EXPECT_LT(worst, 2e-4 * e0) << GetParam();
  EXPECT_GT(*std::max_element(r.observables.elastic.begin(), r.observables.elastic.end()), 0.5 * e0);
  EXPECT_EQ(r.breaks.size(), 0u);
  EXPECT_EQ(r.stop_reason, "max_time");
}

// Undamped impact with breaking: no external force, so momentum and angular momentum (zero:
// radial velocities) keep their initial values while springs break and fragments fly.
TEST_P(EveryIntegrator, ConservesMomentumAndAngularMomentumThroughBreakUp) {
  Scene scene = small_scene(std::string(GetParam()));
  scene.breaking_strain = 0.03;
  scene.velocity = 80.0;
  const ShellMesh mesh = make_mesh(scene);
  ShellModel model(mesh, model_parameters(scene, mesh));
  const std::size_t n = model.node_count();
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) model.velocity[3 * i + d] = scene.velocity * model.position[3 * i + d];
  }
  const auto p0 = model.momentum();
  const double scale = model.total_mass() * scene.velocity;
  auto integrator = find_integrator(scene.integrator)->make();
  integrator->start(model, 1e-6);
  for (int step = 1; step <= 3000; ++step) {
    model.set_clock(step, step * 1e-6);
    integrator->step(model, 1e-6);
  }
  EXPECT_GT(model.breaks().size(), model.spring_count() / 4);
  const auto p = model.momentum();
  const auto l = model.angular_momentum();
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(p[d], p0[d], 1e-11 * scale) << d;
    EXPECT_NEAR(l[d], 0.0, 1e-11 * scale * mesh.radius) << d;
  }
}

// Two equal nodes side by side fall at v0 onto the plate (force_terms.hpp, PlateContact):
// each is a mass on the contact spring k_w = k (plate_stiffness 1), so it sinks by
// v0 / omega, omega = sqrt(k_w / m), leaves after half a period pi / omega at +v0 (the contact is
// elastic), and E_kin + the plate's energy stays E0 meanwhile. The spring between them stays
// at rest length throughout.
TEST_P(EveryIntegrator, PlateReturnsAFallingNodeElastically) {
  const ShellMesh mesh = testing::two_node_mesh(2.0, 2.0);
  ModelParameters p;
  p.thickness = 1e-3;
  p.density = 1000.0;
  p.plate_stiffness = 1.0;
  ShellModel model(mesh, p);
  const double v0 = 2.0, m = model.mass[0], k_w = model.plate_stiffness[0];
  const double omega = std::sqrt(k_w / m);  // 353.6 rad/s
  model.velocity[2] = model.velocity[5] = -v0;
  const double e0 = model.kinetic_energy();
  const double dt = 1e-3 / omega;
  auto integrator = find_integrator(std::string(GetParam()))->make();
  integrator->start(model, dt);
  double depth = 0.0, worst = 0.0, left = -1.0;
  for (int step = 1; step <= 10000 && left < 0.0; ++step) {
    model.set_clock(step, step * dt);
    integrator->step(model, dt);
    depth = std::max(depth, -model.position[2]);
    worst = std::max(worst, std::abs(model.kinetic_energy() + model.plate_energy() - e0));
    if (model.position[2] >= 0.0 && model.velocity[2] > 0.0) left = step * dt;
  }
  EXPECT_NEAR(left, std::numbers::pi / omega, 2.0 * dt);
  EXPECT_NEAR(depth, v0 / omega, 1e-4 * v0 / omega);
  EXPECT_NEAR(model.velocity[2], v0, 1e-3 * v0);
  EXPECT_LT(worst, 1e-5 * e0);
  EXPECT_EQ(model.position[2], model.position[5]);
  EXPECT_EQ(model.elastic_energy(), 0.0);
}

// A whole shell dropped on the plate, undamped and unbreakable: the energy balance holds with
// the plate's energy in it (residual below 1e-3 of E0 at dt = "auto"), the contact takes some
// of the energy while it lasts, and nothing of the shell ever sinks through the plate by more
// than a few percent of a spring's length.
TEST_P(EveryIntegrator, PlateImpactBalancesEnergyWithThePlatesShare) {
  Scene scene = small_scene(std::string(GetParam()));
  scene.impact = ImpactMotion::plate;
  scene.max_time = 0.03;
  const SimulationResult r = simulate(scene);
  ASSERT_TRUE(r.completed()) << r.failure;
  const Observables& o = r.observables;
  ASSERT_EQ(o.plate.size(), o.time.size());
  const double e0 = 0.5 * r.total_mass * scene.velocity * scene.velocity;
  double worst = 0.0;
  for (const double res : o.residual) worst = std::max(worst, std::abs(res));
  EXPECT_LT(worst, 1e-3 * e0);
  EXPECT_GT(*std::max_element(o.plate.begin(), o.plate.end()), 0.0);
  EXPECT_GT(*std::max_element(o.elastic.begin(), o.elastic.end()), 0.01 * e0);
  // The deepest any node sank, over the whole run: k_w,min d_max^2 / 2 <= the plate's energy.
  const ShellModel model(r.mesh, model_parameters(scene, r.damping));
  const double softest = *std::min_element(model.plate_stiffness.begin(), model.plate_stiffness.end());
  const double deepest = std::sqrt(2.0 * *std::max_element(o.plate.begin(), o.plate.end()) / softest);
  const double mean_length =
      std::accumulate(r.mesh.rest_length.begin(), r.mesh.rest_length.end(), 0.0) / r.mesh.rest_length.size();
  EXPECT_LT(deepest, 0.05 * mean_length);
  // The radial impact has no plate: nothing stored for it.
  EXPECT_TRUE(simulate(small_scene(std::string(GetParam()))).observables.plate.empty());
}

// The same with the many-node terms: bending hinges as stiff as 1e5 times the paper's plate
// rigidity, or angular springs at the corners (lambda = 1). The stability estimate takes them in
// (a smaller automatic dt), the balance holds with their energy in it, and a uniform expansion
// stores little in them (the breathing impact keeps every angle; the mesh's disorder makes it
// a little non-affine).
TEST_P(EveryIntegrator, ConservesEnergyWithBendingHingesOrAngularSprings) {
  Scene scene = small_scene(std::string(GetParam()));
  const SimulationResult plain = simulate(scene);
  EXPECT_TRUE(plain.observables.bending.empty());
  EXPECT_TRUE(plain.observables.angular.empty());
  for (const bool bending : {true, false}) {
    Scene s = scene;
    (bending ? s.bending_rigidity : s.angular_stiffness) = 1.0;
    const SimulationResult r = simulate(s);
    EXPECT_GT(r.stability.power_omega, plain.stability.power_omega) << bending;
    EXPECT_LT(r.dt, plain.dt) << bending;
    const Observables& o = r.observables;
    const std::vector<double>& stored = bending ? o.bending : o.angular;
    ASSERT_EQ(stored.size(), o.time.size()) << bending;
    EXPECT_TRUE((bending ? o.angular : o.bending).empty()) << bending;
    const double e0 = 0.5 * r.total_mass * s.velocity * s.velocity;
    double worst = 0.0;
    for (const double res : o.residual) worst = std::max(worst, std::abs(res));
    EXPECT_LT(worst, 2e-4 * e0) << bending;
    const double most = *std::max_element(stored.begin(), stored.end());
    EXPECT_GT(most, 0.0) << bending;
    EXPECT_LT(most, 0.01 * e0) << bending;
  }
}

// Dropping broken springs from the spring loop, and triangles without corners from the
// angular pass, must not change a bit: they contribute exact zeros.
TEST(Simulation, CompactingBrokenTermsChangesNoBit) {
  Scene scene = small_scene("gear");
  scene.breaking_strain = 0.03;
  scene.damping = 0.1;
  const ShellMesh mesh = make_mesh(scene);
  for (const double lambda : {0.0, 0.1}) {
    auto run = [&](bool compact) {
      ModelParameters p = model_parameters(scene, mesh);
      p.angular_stiffness = lambda;
      p.compact_broken_terms = compact;
      ShellModel model(mesh, p);
      for (std::size_t k = 0; k < model.position.size(); ++k) model.velocity[k] = 80.0 * model.position[k];
      auto integrator = find_integrator("gear")->make();
      integrator->start(model, 1e-6);
      for (int step = 1; step <= 1500; ++step) {
        model.set_clock(step, step * 1e-6);
        integrator->step(model, 1e-6);
      }
      EXPECT_GT(model.breaks().size(), model.spring_count() / 4);
      if (lambda > 0.0) {  // most triangles have lost every corner: the pass was rebuilt
        const auto lost =
            static_cast<std::size_t>(std::count(model.corner_intact.begin(), model.corner_intact.end(), 0));
        EXPECT_GT(lost, model.corner_intact.size() / 2);
      }
      return std::make_tuple(model.position, model.velocity, model.kinetic_energy() + model.dissipation_power(),
                             model.angular_energy(), model.broken_energy());
    };
    EXPECT_EQ(run(true), run(false)) << "lambda " << lambda;
  }
}

// A shell whose every spring breaks at once loses every corner: the angular pass is then
// rebuilt with no triangle left, and the steps go on with the free nodes.
TEST(Simulation, AShellWithoutAnyCornerLeftKeepsStepping) {
  Scene scene = small_scene("verlet");
  scene.breaking_strain = 1e-9;
  scene.angular_stiffness = 0.1;
  const ShellMesh mesh = make_mesh(scene);
  ShellModel model(mesh, model_parameters(scene, mesh));
  for (std::size_t k = 0; k < model.position.size(); ++k) model.velocity[k] = 80.0 * model.position[k];
  auto integrator = find_integrator("verlet")->make();
  integrator->start(model, 1e-6);
  for (int step = 1; step <= 50; ++step) {
    model.set_clock(step, step * 1e-6);
    ASSERT_TRUE(integrator->step(model, 1e-6)) << step;
  }
  EXPECT_EQ(model.breaks().size(), model.spring_count());
  EXPECT_EQ(std::count(model.corner_intact.begin(), model.corner_intact.end(), 0),
            static_cast<std::ptrdiff_t>(model.corner_intact.size()));
  for (const double a : model.acceleration) EXPECT_EQ(a, 0.0);  // free nodes, no term left
}

INSTANTIATE_TEST_SUITE_P(Table, EveryIntegrator, ::testing::Values("verlet", "gear"),
                         [](const auto& info) { return std::string(info.param); });

TEST(EveryIntegratorTable, NamesAreUniqueAndTested) {
  ASSERT_EQ(integrator_table.size(), 2u);  // add a new one to the Values above
  EXPECT_NE(find_integrator("verlet"), nullptr);
  EXPECT_NE(find_integrator("gear"), nullptr);
  EXPECT_EQ(find_integrator("euler"), nullptr);
}

// Pressure without breaking, damped until it settles: the input work W = P0 (V - V0) = P0 V0 dv
// equals E_tot = E_kin + E_el + dissipated (within 1%), and E_el = C_eff e^2 with
// e = (1 + dv)^(1/3) - 1. The affine C (mesh_c) is an upper bound: the equilibrium minimises
// E_el at its volume and the uniform expansion is one field with that volume; the random
// network relaxes non-affinely and is softer (C_eff / C = 0.913 on this mesh, N = 500).
// Static balance: dE_el/de = P0 dV/de, i.e. 2 C_eff e = 3 P0 V0 (1 + e)^2.
TEST(Simulation, PressureWithoutBreakingMatchesThePapersEnergetics) {
  Scene scene = small_scene("gear");
  scene.loading = Loading::pressure;
  scene.pressure = 300.0;
  scene.damping = 2.0;
  scene.damping_kind = DampingKind::node;
  scene.max_time = 0.02;
  const SimulationResult r = simulate(scene);
  const auto& o = r.observables;
  const double dv = o.dv.back();
  const double v0 = o.volume.front();
  const double e = std::cbrt(1.0 + dv) - 1.0;
  const double total = o.kinetic.back() + o.elastic.back() + o.dissipated.back();
  EXPECT_NEAR(total / (scene.pressure * v0 * dv), 1.0, 0.01);
  EXPECT_NEAR(o.pressure_work.back() / (scene.pressure * v0 * dv), 1.0, 1e-3);
  EXPECT_LT(o.kinetic.back(), 1e-3 * o.elastic.back());  // settled
  const double c = mesh_c(r, scene);
  EXPECT_NEAR(r.affine_c, c, 1e-12 * c);
  const double c_eff = o.elastic.back() / (e * e);
  EXPECT_LE(c_eff, c);
  EXPECT_GT(c_eff, 0.85 * c);
  EXPECT_NEAR(c / (4.0 * std::numbers::pi * scene.youngs_modulus * scene.thickness), 1.0, 0.01);
  EXPECT_NEAR(2.0 * c_eff * e / (3.0 * scene.pressure * v0 * (1 + e) * (1 + e)), 1.0, 0.05);
}

// open_shell venting: the same run as open_crack, bit for bit, until the shell comes apart; from
// then on the gas pushes nowhere, so the pressure does no more work (after the step in which it
// stopped, whose trapezoid still holds the last push), while under open_crack it goes on pushing.
TEST(Simulation, TheGasLeavesAnOpenedShellEverywhereAndOnlyThen) {
  Scene scene = small_scene("gear");
  scene.loading = Loading::pressure;
  scene.pressure = 6000.0;
  scene.breaking_strain = 0.03;
  scene.damping = 0.3;
  scene.damping_measure = DampingMeasure::ratio;
  scene.damping_kind = DampingKind::node;
  scene.max_time = 0.01;
  scene.observe_every = 1;
  scene.venting = Venting::open_crack;
  const SimulationResult crack = simulate(scene);
  scene.venting = Venting::open_shell;
  const SimulationResult shell = simulate(scene);
  EXPECT_FALSE(crack.gas_escaped_time.has_value());
  ASSERT_TRUE(shell.gas_escaped_time.has_value());
  const double escaped = *shell.gas_escaped_time;
  ASSERT_TRUE(std::isfinite(escaped));
  ASSERT_GT(shell.fragments.mass.size(), 1u);
  const auto& c = crack.observables;
  const auto& o = shell.observables;
  std::size_t at = 0;  // the observation at the escape
  while (at < o.time.size() && o.time[at] < escaped) {
    ASSERT_EQ(o.kinetic[at], c.kinetic[at]) << o.time[at];
    ASSERT_EQ(o.pressure_work[at], c.pressure_work[at]) << o.time[at];
    ++at;
  }
  ASSERT_LT(at + 3, o.time.size());
  EXPECT_EQ(o.time[at], escaped);
  for (std::size_t k = at + 1; k < o.time.size(); ++k) EXPECT_EQ(o.pressure_work[k], o.pressure_work[at + 1]);
  EXPECT_GT(c.pressure_work.back(), c.pressure_work[at + 1] * 1.01);  // open_crack: still pushing
  EXPECT_GT(o.pressure_work[at + 1], o.pressure_work[at]);            // the last push's half step
}

// Breathing mode: E_el = C e^2 and E_kin = M_tot R^2 (de/dt)^2 / 2 give
// omega^2 = 2 C / (M_tot R^2). Measured from the zero crossings of dv(t).
TEST(Simulation, BreathingFrequencyMatchesTheAnalyticValue) {
  Scene scene = small_scene("verlet");
  scene.velocity = 1.0;
  scene.observe_every = 1;
  scene.max_time = 0.03;
  const SimulationResult r = simulate(scene);
  const auto& t = r.observables.time;
  const auto& dv = r.observables.dv;
  std::vector<double> crossings;
  for (std::size_t k = 1; k < dv.size(); ++k) {
    if (dv[k - 1] > 0 && dv[k] <= 0)
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * dv[k - 1] / (dv[k - 1] - dv[k]));
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double omega = std::sqrt(2.0 * mesh_c(r, scene) / (r.total_mass * scene.radius * scene.radius));
  EXPECT_NEAR(2.0 * std::numbers::pi / period / omega, 1.0, 0.02) << "period " << period;
  EXPECT_NEAR(r.breathing_omega, omega, 1e-12 * omega);
}

TEST(Simulation, SameSeedSameResultWithOneAndTwoThreads) {
  Scene scene = small_scene("gear");
  scene.nodes = 600;
  scene.breaking_strain = 0.03;
  scene.loading = Loading::pressure;
  scene.pressure = 40000.0;  // breaks within ~0.3 ms
  scene.damping = 0.1;
  scene.max_time = 0.001;
  scene.parallel_min_nodes = 0;  // run the threaded loops even on this small mesh
  scene.threads = 1;
  const SimulationResult one = simulate(scene);
  scene.threads = 2;
  const SimulationResult two = simulate(scene);
  ASSERT_GT(one.breaks.size(), 100u);
  EXPECT_EQ(one.fragments.mass, two.fragments.mass);
  EXPECT_EQ(one.fragments.node_fragment, two.fragments.node_fragment);
  EXPECT_EQ(one.observables.kinetic, two.observables.kinetic);
  EXPECT_EQ(one.observables.elastic, two.observables.elastic);
  EXPECT_EQ(one.observables.residual, two.observables.residual);
  EXPECT_EQ(one.final_position, two.final_position);
  ASSERT_EQ(one.breaks.size(), two.breaks.size());
  for (std::size_t k = 0; k < one.breaks.size(); ++k) {
    EXPECT_EQ(one.breaks[k].spring, two.breaks[k].spring);
    EXPECT_EQ(one.breaks[k].step, two.breaks[k].step);
  }
  // Fragments partition the shell: masses sum to M_tot.
  const double sum = std::accumulate(one.fragments.mass.begin(), one.fragments.mass.end(), 0.0);
  EXPECT_NEAR(sum, one.total_mass, 1e-12 * one.total_mass);
  EXPECT_GT(one.fragments.mass.size(), 10u);
  // Another seed, another mesh and other fragments.
  scene.seed = 18;
  EXPECT_NE(simulate(scene).fragments.mass, one.fragments.mass);
}

// The plate, the bending hinges and the angular springs keep the bits of any thread count too (each term is one pass
// over fixed blocks, gathered per node in a fixed order).
TEST(Simulation, PlateBendingAndAngularTermsGiveTheSameBitsWithOneAndTwoThreads) {
  Scene scene = small_scene("verlet");
  scene.nodes = 600;
  scene.breaking_strain = 0.03;
  scene.impact = ImpactMotion::plate;
  scene.velocity = 60.0;
  scene.bending_rigidity = 0.5;
  scene.angular_stiffness = 0.3;
  scene.damping = 0.1;
  scene.max_time = 0.004;
  scene.parallel_min_nodes = 0;
  scene.threads = 1;
  const SimulationResult one = simulate(scene);
  scene.threads = 2;
  const SimulationResult two = simulate(scene);
  ASSERT_GT(one.breaks.size(), 20u);
  EXPECT_EQ(one.final_position, two.final_position);
  EXPECT_EQ(one.observables.bending, two.observables.bending);
  EXPECT_EQ(one.observables.angular, two.observables.angular);
  EXPECT_EQ(one.observables.plate, two.observables.plate);
  EXPECT_EQ(one.observables.residual, two.observables.residual);
  EXPECT_EQ(one.fragments.mass, two.fragments.mass);
  // Through the breaks, with hinges and corners lost as their springs go, the balance holds.
  const double e0 = 0.5 * one.total_mass * scene.velocity * scene.velocity;
  double worst = 0.0;
  for (const double res : one.observables.residual) worst = std::max(worst, std::abs(res));
  EXPECT_LT(worst, 1e-3 * e0);
}

TEST(Simulation, HardCoreMeshIsAValidShell) {
  Scene scene = small_scene("verlet");
  scene.nodes = 400;
  scene.points = PointProcess::hard_core;
  scene.min_distance = 0.6;
  const ShellMesh mesh = make_mesh(scene);
  EXPECT_EQ(mesh.triangles.size(), 2u * 400 - 4);
  const double spacing = std::sqrt(4.0 * std::numbers::pi / 400.0);
  EXPECT_GE(*std::min_element(mesh.rest_length.begin(), mesh.rest_length.end()), 0.6 * spacing);
  const ShellMesh uniform = make_mesh(small_scene("verlet"));
  EXPECT_LT(*std::min_element(uniform.rest_length.begin(), uniform.rest_length.end()), 0.6 * spacing);
}

TEST(Simulation, UnstableTimeStepIsRefusedUnlessOverridden) {
  Scene scene = small_scene("verlet");
  scene.max_time = 1e-4;
  const SimulationResult ok = simulate(scene);
  EXPECT_NEAR(ok.dt, kAutoFraction * ok.stable_dt, 1e-15);
  Scene larger = scene;
  larger.auto_fraction = 0.8;  // time.auto_fraction: the same limit, a larger share of it
  const SimulationResult faster = simulate(larger);
  EXPECT_EQ(faster.stable_dt, ok.stable_dt);
  EXPECT_NEAR(faster.dt, 0.8 * ok.stable_dt, 1e-15);
  EXPECT_NEAR(ok.stable_dt, kSafety * 2.0 / ok.stability.power_omega, 1e-15);
  EXPECT_LE(ok.stability.power_omega, ok.stability.gershgorin_omega);
  scene.dt = 1.01 * ok.stable_dt;
  const std::string message = testing::error_message_of<NumericalError>([&] { (void)simulate(scene); });
  EXPECT_NE(message.find("exceeds the stable limit"), std::string::npos) << message;
  scene.allow_unstable_dt = true;
  EXPECT_NO_THROW((void)simulate(scene));
  scene.integrator = "gear";  // Gear's limit is about half of Verlet's
  scene.allow_unstable_dt = false;
  scene.dt = 0.6 * ok.stable_dt;
  EXPECT_THROW((void)simulate(scene), NumericalError);
}

}  // namespace
}  // namespace shellfrag::sim
