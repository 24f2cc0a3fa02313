#include "shellfrag/sim/simulation.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sim/integrator.hpp"

namespace shellfrag::sim {

ShellMesh make_mesh(const Scene& scene) {
  const auto n = static_cast<std::size_t>(scene.nodes);
  if (scene.points == PointProcess::uniform) {
    return build_shell_mesh(uniform_sphere_points(n, scene.radius, scene.seed), scene.radius);
  }
  const double spacing = std::sqrt(4.0 * std::numbers::pi * scene.radius * scene.radius / static_cast<double>(n));
  return build_shell_mesh(hard_core_sphere_points(n, scene.radius, scene.min_distance * spacing, scene.seed),
                          scene.radius);
}

ModelParameters model_parameters(const Scene& scene) {
  ModelParameters p;
  p.youngs_modulus = scene.youngs_modulus;
  p.thickness = scene.thickness;
  p.density = scene.density;
  p.breaking_strain = scene.breaking_strain;
  p.pressure = scene.loading == Loading::pressure ? scene.pressure : 0.0;
  p.damping = scene.damping;
  p.damping_kind = scene.damping_kind;
  p.threads = static_cast<int>(scene.threads);
  p.parallel_min_nodes = scene.parallel_min_nodes;
  return p;
}

SimulationResult simulate(const Scene& scene, const std::function<void(const Progress&)>& progress) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  SimulationResult result;
  result.mesh = make_mesh(scene);
  ShellModel model(result.mesh, model_parameters(scene));
  const std::size_t n = model.node_count();
  result.node_mass = model.mass;
  result.total_mass = model.total_mass();
  result.stiffness = model.stiffness;
  double wl = 0.0;
  for (std::size_t s = 0; s < result.mesh.springs.size(); ++s)
    wl += result.mesh.dual_length[s] * result.mesh.rest_length[s];
  result.affine_c = 0.5 * scene.youngs_modulus * scene.thickness * wl;
  result.breathing_omega = std::sqrt(2.0 * result.affine_c / (result.total_mass * scene.radius * scene.radius));

  const IntegratorEntry* entry = find_integrator(scene.integrator);
  if (entry == nullptr) throw InputError("unknown integrator '" + scene.integrator + "'");
  result.stability = estimate_stability(model);
  result.stable_dt = kSafety * entry->stable_omega_dt / result.stability.power_omega;
  result.dt = scene.dt > 0.0 ? scene.dt : kAutoFraction * result.stable_dt;
  if (result.dt > result.stable_dt && !scene.allow_unstable_dt) {
    throw NumericalError("time.dt = " + shortest_decimal(result.dt) + " s exceeds the stable limit " +
                         shortest_decimal(result.stable_dt) + " s of integrator '" + scene.integrator +
                         "' on this mesh (omega_max = " + shortest_decimal(result.stability.power_omega) +
                         " rad/s; limit " + shortest_decimal(kSafety) + " * " +
                         shortest_decimal(entry->stable_omega_dt) +
                         " / omega_max); lower time.dt, use \"auto\", or set time.allow_unstable_dt = true");
  }
  const double dt = result.dt;

  // Loading: impact = the same radial velocity v0 on every node, E0 = M_tot v0^2 / 2.
  if (scene.loading == Loading::impact) {
    result.initial_velocity = scene.energy > 0.0 ? std::sqrt(2.0 * scene.energy / result.total_mass) : scene.velocity;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = std::hypot(model.position[3 * i], model.position[3 * i + 1], model.position[3 * i + 2]);
      for (int d = 0; d < 3; ++d) model.velocity[3 * i + d] = result.initial_velocity * model.position[3 * i + d] / r;
    }
  }
  const double volume0 = model.volume();
  const double kinetic0 = model.kinetic_energy();

  auto integrator = entry->make();
  model.set_clock(0, 0.0);
  integrator->start(model, dt);

  double dissipated = 0.0;
  double pressure_work = 0.0;
  double last_break_time = 0.0;
  std::size_t breaks_seen = model.breaks().size();
  double largest = result.total_mass;
  std::size_t breaks_at_largest = 0;
  Observables& obs = result.observables;
  auto observe = [&](std::int64_t step, double time) {
    const double kinetic = model.kinetic_energy();
    const double elastic = model.elastic_energy();
    const double volume = model.volume();
    const double work = pressure_work;
    if (!std::isfinite(kinetic) || !std::isfinite(volume)) {
      throw NumericalError("simulation diverged at step " + std::to_string(step) + " (t = " + shortest_decimal(time) +
                           " s): non-finite state; lower time.dt");
    }
    if (model.breaks().size() != breaks_at_largest) {
      largest = find_fragments(model.spring_i, model.spring_j, model.intact, model.mass).mass.front();
      breaks_at_largest = model.breaks().size();
    }
    obs.step.push_back(step);
    obs.time.push_back(time);
    obs.kinetic.push_back(kinetic);
    obs.elastic.push_back(elastic);
    obs.pressure_work.push_back(work);
    obs.dissipated.push_back(dissipated);
    obs.broken.push_back(model.broken_energy());
    obs.residual.push_back(kinetic + elastic + dissipated + model.broken_energy() - work - kinetic0);
    obs.volume.push_back(volume);
    obs.dv.push_back((volume - volume0) / volume0);
    obs.intact.push_back(static_cast<std::int64_t>(model.intact_count()));
    obs.largest_fragment.push_back(largest);
  };
  auto snapshot = [&](std::int64_t step, double time) {
    result.snapshots.step.push_back(step);
    result.snapshots.time.push_back(time);
    result.snapshots.position.insert(result.snapshots.position.end(), model.position.begin(), model.position.end());
  };
  observe(0, 0.0);
  if (scene.snapshot_every > 0) snapshot(0, 0.0);

  std::int64_t step = 0;
  double time = 0.0;
  auto last_progress = Clock::now();
  result.stop_reason = "max_time";
  while (true) {
    ++step;
    time = static_cast<double>(step) * dt;
    model.set_clock(step, time);
    integrator->step(model, dt);
    dissipated += model.dissipation_power() * dt;
    pressure_work += model.pressure_power() * dt;
    if (model.breaks().size() != breaks_seen) {
      breaks_seen = model.breaks().size();
      last_break_time = time;
    }
    const bool quiet = time - last_break_time >= scene.quiet_time;
    const bool done = quiet || time >= scene.max_time;
    if (step % scene.observe_every == 0 || done) observe(step, time);
    if (scene.snapshot_every > 0 && (step % scene.snapshot_every == 0 || done)) snapshot(step, time);
    if (progress && Clock::now() - last_progress > std::chrono::seconds(1)) {
      last_progress = Clock::now();
      progress({step, time, scene.max_time, model.breaks().size(),
                std::chrono::duration<double>(last_progress - wall_start).count()});
    }
    if (done) {
      result.stop_reason = quiet ? "quiet" : "max_time";
      break;
    }
  }
  result.steps = step;
  result.end_time = time;
  result.breaks = model.breaks();
  result.intact = model.intact;
  result.final_position = model.position;
  result.fragments = find_fragments(model.spring_i, model.spring_j, model.intact, model.mass);
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace shellfrag::sim
