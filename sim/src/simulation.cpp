#include "shellfrag/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/stop_rule.hpp"

namespace shellfrag::sim {

std::string_view status_name(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::non_finite:
      return "non_finite";
    case RunStatus::energy_balance:
      return "energy_balance";
  }
  return "unknown";
}

ShellMesh make_mesh(const Scene& scene) {
  const auto n = static_cast<std::size_t>(scene.nodes);
  if (scene.points == PointProcess::uniform) {
    return build_shell_mesh(uniform_sphere_points(n, scene.radius, scene.seed), scene.radius);
  }
  const double spacing = std::sqrt(4.0 * std::numbers::pi * scene.radius * scene.radius / static_cast<double>(n));
  return build_shell_mesh(hard_core_sphere_points(n, scene.radius, scene.min_distance * spacing, scene.seed),
                          scene.radius);
}

ModelParameters model_parameters(const Scene& scene, const ShellMesh& mesh) {
  return model_parameters(scene, resolve_damping(scene, breathing_mode(mesh, scene)));
}

ModelParameters model_parameters(const Scene& scene, const ResolvedDamping& damping) {
  ModelParameters p;
  p.youngs_modulus = scene.youngs_modulus;
  p.thickness = scene.thickness;
  p.density = scene.density;
  p.breaking_strain = scene.breaking_strain;
  p.pressure = scene.loading == Loading::pressure ? scene.pressure : 0.0;
  p.venting = scene.venting;
  p.damping = damping.gamma;
  p.damping_kind = scene.damping_kind;
  p.threads = static_cast<int>(scene.threads);
  p.parallel_min_nodes = scene.parallel_min_nodes;
  return p;
}

SimulationResult simulate(const Scene& scene, const std::function<void(const Progress&)>& progress,
                          OnFailure on_failure) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  SimulationResult result;
  result.mesh = make_mesh(scene);
  const BreathingMode mode = breathing_mode(result.mesh, scene);
  result.affine_c = mode.elastic_constant;
  result.breathing_omega = mode.omega;
  result.damping = resolve_damping(scene, mode);
  ShellModel model(result.mesh, model_parameters(scene, result.damping));
  const std::size_t n = model.node_count();
  result.node_mass = model.mass;
  result.total_mass = model.total_mass();
  result.stiffness = model.stiffness;

  const IntegratorEntry* entry = find_integrator(scene.integrator);
  if (entry == nullptr) throw InputError("unknown integrator '" + scene.integrator + "'");
  result.stability = estimate_stability(model);
  // The scheme's limit on the damped oscillator with the mesh's damping ratio (integrator.hpp).
  const double limit_omega_dt = damped_omega_dt_limit(*entry, result.stability.damping_ratio());
  result.stable_dt = kSafety * limit_omega_dt / result.stability.power_omega;
  result.dt = scene.dt > 0.0 ? scene.dt : kAutoFraction * result.stable_dt;
  if (result.dt > result.stable_dt && !scene.allow_unstable_dt) {
    throw NumericalError("time.dt = " + shortest_decimal(result.dt) + " s exceeds the stable limit " +
                         shortest_decimal(result.stable_dt) + " s of integrator '" + scene.integrator +
                         "' on this mesh (omega_max = " + shortest_decimal(result.stability.power_omega) +
                         " rad/s; limit " + shortest_decimal(kSafety) + " * " + significant(limit_omega_dt, 4) +
                         " / omega_max, damping ratio " + significant(result.stability.damping_ratio(), 3) +
                         "); lower time.dt, use \"auto\", or set time.allow_unstable_dt = true");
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
  double dissipation_before = model.dissipation_power(), pressure_power_before = model.pressure_power();
  double last_break_time = 0.0;
  std::size_t breaks_seen = model.breaks().size();
  double largest = result.total_mass;
  std::size_t breaks_at_largest = 0;
  Observables& obs = result.observables;
  // The last good state: the positions at the last observation that passed every check.
  std::vector<double> good_position = model.position;
  std::int64_t good_step = 0;
  double good_time = 0.0;
  auto fail = [&](RunStatus status, std::int64_t step, double time, const std::string& what) {
    result.status = status;
    result.failed_step = step;
    result.failure = "step " + std::to_string(step) + " (t = " + shortest_decimal(time) + " s): " + what;
  };
  // Appends an observation; false (and the run failed) when a check does not pass.
  auto observe = [&](std::int64_t step, double time) {
    const double kinetic = model.kinetic_energy();
    const double elastic = model.elastic_energy();
    const double volume = model.volume();
    const double work = pressure_work;
    for (const auto& [value, name] :
         {std::pair{kinetic, "kinetic energy"}, std::pair{elastic, "elastic energy"}, std::pair{volume, "volume"},
          std::pair{work, "pressure work"}, std::pair{dissipated, "dissipated energy"}}) {
      if (!std::isfinite(value)) {
        fail(RunStatus::non_finite, step, time, std::string(name) + " is not finite");
        return false;
      }
    }
    const double residual = kinetic + elastic + dissipated + model.broken_energy() - work - kinetic0;
    const double scale = std::max(kinetic0 + std::abs(work), kinetic + elastic + dissipated + model.broken_energy());
    if (std::abs(residual) > scene.energy_tolerance * scale) {
      fail(RunStatus::energy_balance, step, time,
           "energy balance residual " + significant(residual, 4) + " J exceeds the tolerance " +
               significant(scene.energy_tolerance * scale, 4) + " J (monitor.energy_tolerance = " +
               shortest_decimal(scene.energy_tolerance) + " of " + significant(scale, 4) + " J)");
      return false;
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
    obs.residual.push_back(residual);
    obs.volume.push_back(volume);
    obs.dv.push_back((volume - volume0) / volume0);
    obs.intact.push_back(static_cast<std::int64_t>(model.intact_count()));
    obs.largest_fragment.push_back(largest);
    obs.max_strain.push_back(model.max_strain());
    good_position = model.position;
    good_step = step;
    good_time = time;
    return true;
  };
  auto snapshot = [&](std::int64_t step, double time) {
    result.snapshots.step.push_back(step);
    result.snapshots.time.push_back(time);
    result.snapshots.position.insert(result.snapshots.position.end(), model.position.begin(), model.position.end());
  };
  // The first node whose position or velocity is not finite (after a failed step).
  auto non_finite_node = [&] {
    for (std::size_t i = 0; i < n; ++i) {
      for (const auto* values : {&model.position, &model.velocity}) {
        for (int d = 0; d < 3; ++d) {
          if (!std::isfinite((*values)[3 * i + d])) {
            return "node " + std::to_string(i) + (values == &model.position ? " position" : " velocity") +
                   " is not finite";
          }
        }
      }
    }
    return std::string("state is not finite");
  };
  // (Clamped before the cast: quiet_time may be "never", 1e300 s.)
  const auto strain_every =
      static_cast<std::int64_t>(std::clamp(std::floor(scene.quiet_time / (16.0 * dt)), 1.0, 1e15));
  std::vector<double> strain_time{0.0}, strain_value{model.max_strain()};
  const auto loop_start = Clock::now();
  bool running = observe(0, 0.0);
  if (scene.snapshot_every > 0) snapshot(0, 0.0);

  std::int64_t step = 0;
  double time = 0.0;
  auto last_progress = Clock::now();
  result.stop_reason = "max_time";
  while (running) {
    ++step;
    time = static_cast<double>(step) * dt;
    model.set_clock(step, time);
    if (!integrator->step(model, dt)) {
      fail(RunStatus::non_finite, step, time, non_finite_node());
      break;
    }
    // Work over the step by the trapezoidal rule (second order: integrator.hpp).
    dissipated += 0.5 * (dissipation_before + model.dissipation_power()) * dt;
    pressure_work += 0.5 * (pressure_power_before + model.pressure_power()) * dt;
    dissipation_before = model.dissipation_power();
    pressure_power_before = model.pressure_power();
    if (model.breaks().size() != breaks_seen) {
      breaks_seen = model.breaks().size();
      last_break_time = time;
    }
    const bool quiet = time - last_break_time >= scene.quiet_time;
    const bool at_max_time = time >= scene.max_time;
    const bool observe_now = step % scene.observe_every == 0;
    bool done = at_max_time || (quiet && scene.stop_rule == StopRule::quiet);
    const bool observed = observe_now || done;
    if (observed && !observe(step, time)) break;
    // The final-state rule looks at the strains of the quiet window (stop_rule.hpp), sampled
    // on its own cadence (16 per window) whatever output.observe_every is.
    bool settled = false;
    if (scene.stop_rule == StopRule::final_state && step % strain_every == 0) {
      strain_time.push_back(time);
      strain_value.push_back(observed ? obs.max_strain.back() : model.max_strain());  // the same state
      if (!done && quiet) {
        settled = strains_settled(strain_trend(strain_time, strain_value, time, scene.quiet_time), time,
                                  scene.quiet_time, scene.max_time, scene.breaking_strain);
        done = settled;
      }
    }
    if (scene.snapshot_every > 0 && (step % scene.snapshot_every == 0 || done)) snapshot(step, time);
    if (progress && Clock::now() - last_progress > std::chrono::seconds(1)) {
      last_progress = Clock::now();
      progress({step, time, scene.max_time, model.breaks().size(),
                std::chrono::duration<double>(last_progress - wall_start).count()});
    }
    if (done) {
      result.stop_reason = settled ? "final" : (at_max_time ? "max_time" : "quiet");
      break;
    }
  }
  result.stepping_seconds = std::chrono::duration<double>(Clock::now() - loop_start).count();
  result.breaks = model.breaks();
  result.intact = model.intact;
  if (result.status == RunStatus::completed) {
    result.steps = step;
    result.end_time = time;
    result.final_position = model.position;
  } else {  // back to the last good observation: nothing after it is a result
    result.stop_reason = std::string(status_name(result.status));
    result.steps = good_step;
    result.end_time = good_time;
    result.final_position = std::move(good_position);
    while (!result.breaks.empty() && result.breaks.back().step > good_step) {
      result.intact[static_cast<std::size_t>(result.breaks.back().spring)] = 1;
      result.breaks.pop_back();
    }
    auto& snaps = result.snapshots;
    while (!snaps.step.empty() && snaps.step.back() > good_step) {
      snaps.step.pop_back();
      snaps.time.pop_back();
      snaps.position.resize(snaps.position.size() - 3 * n);
    }
  }
  result.fragments = find_fragments(model.spring_i, model.spring_j, result.intact, model.mass);
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (!result.completed() && on_failure == OnFailure::throw_error) {
    // With an automatic dt the step is already within its stability limit: lowering it is no
    // advice; a state that overflows then comes from the scene's values (1e300 Pa, 1e308 J).
    const std::string advice =
        scene.dt > 0 ? "lower time.dt"
                     : "time.dt was automatic, within the stability limit: check the scene's material and load values";
    throw NumericalError(result.failure + "; no result (" + advice +
                         (result.status == RunStatus::energy_balance ? " or raise monitor.energy_tolerance)" : ")"));
  }
  return result;
}

}  // namespace shellfrag::sim
