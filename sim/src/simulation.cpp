#include "shellfrag/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "shellfrag/core/enum_names.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/stop_rule.hpp"

namespace shellfrag::sim {

std::string_view status_name(RunStatus status) {
  constexpr EnumNames<RunStatus, 3> names{{{"completed", RunStatus::completed},
                                           {"non_finite", RunStatus::non_finite},
                                           {"energy_balance", RunStatus::energy_balance}}};
  return name_in(names, status);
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
  p.bending_rigidity = scene.bending_rigidity;
  p.angular_stiffness = scene.angular_stiffness;
  p.pressure = scene.loading == Loading::pressure ? scene.pressure : 0.0;
  p.venting = scene.venting;
  p.damping = damping.gamma;
  p.damping_kind = scene.damping_kind;
  p.plate_stiffness =
      scene.loading == Loading::impact && scene.impact == ImpactMotion::plate ? scene.plate_stiffness : 0.0;
  p.threads = static_cast<int>(scene.threads);
  p.parallel_min_nodes = scene.parallel_min_nodes;
  return p;
}

namespace {

using Clock = std::chrono::steady_clock;

// The integrator's step: the scene's, or its auto_fraction of the stable limit; NumericalError for
// a given step above the limit unless the scene allows it.
void choose_time_step(const Scene& scene, const IntegratorEntry& entry, SimulationResult& result) {
  // The scheme's limit on the damped oscillator with the mesh's damping ratio (integrator.hpp).
  const double limit_omega_dt = damped_omega_dt_limit(entry, result.stability.damping_ratio());
  result.stable_dt = kSafety * limit_omega_dt / result.stability.power_omega;
  result.dt = scene.dt > 0.0 ? scene.dt : scene.auto_fraction * result.stable_dt;
  if (result.dt > result.stable_dt && !scene.allow_unstable_dt) {
    throw NumericalError("time.dt = " + shortest_decimal(result.dt) + " s exceeds the stable limit " +
                         shortest_decimal(result.stable_dt) + " s of integrator '" + scene.integrator +
                         "' on this mesh (omega_max = " + shortest_decimal(result.stability.power_omega) +
                         " rad/s; limit " + shortest_decimal(kSafety) + " * " + significant(limit_omega_dt, 4) +
                         " / omega_max, damping ratio " + significant(result.stability.damping_ratio(), 3) +
                         "); lower time.dt, use \"auto\", or set time.allow_unstable_dt = true");
  }
}

// Impact, E0 = M_tot v0^2 / 2: the same radial velocity v0 on every node, or the same velocity
// v0 towards the plate (-z) on every node.
void apply_impact(const Scene& scene, ShellModel& model, SimulationResult& result) {
  const double v0 = scene.energy > 0.0 ? std::sqrt(2.0 * scene.energy / result.total_mass) : scene.velocity;
  result.initial_velocity = v0;
  for (std::size_t i = 0; i < model.node_count(); ++i) {
    double* v = &model.velocity[3 * i];
    const double* x = &model.position[3 * i];
    if (scene.impact == ImpactMotion::plate) {
      v[2] = -v0;
      continue;
    }
    const double r = std::hypot(x[0], x[1], x[2]);
    for (int d = 0; d < 3; ++d) v[d] = v0 * x[d] / r;
  }
}

// One run of the time loop: the integrated works, the observations with their checks, the
// snapshots and the stop rules, and the last state that passed every check.
class TimeLoop {
 public:
  // After the integrator's start (its forces give the powers at t = 0); volume0 and kinetic0
  // are the loaded shell's before it.
  TimeLoop(const Scene& scene, ShellModel& model, Integrator& integrator, SimulationResult& result, double volume0,
           double kinetic0)
      : scene_(scene),
        model_(model),
        result_(result),
        integrator_(&integrator),
        dt_(result.dt),
        volume0_(volume0),
        kinetic0_(kinetic0) {
    dissipation_before_ = model.dissipation_power();
    pressure_power_before_ = model.pressure_power();
    breaks_seen_ = model.breaks().size();
    largest_ = result.total_mass;
    good_position_ = model.position;
    if (vents_when_open_) result.gas_escaped_time = std::numeric_limits<double>::quiet_NaN();
  }

  // Steps until a stop rule or a failed check; the result's status and stop reason say which.
  void run(const std::function<void(const Progress&)>& progress, Clock::time_point wall_start) {
    const Scene& scene = scene_;
    ShellModel& model = model_;
    // (Clamped before the cast: quiet_time may be "never", 1e300 s.)
    const auto strain_every =
        static_cast<std::int64_t>(std::clamp(std::floor(scene.quiet_time / (16.0 * dt_)), 1.0, 1e15));
    std::vector<double> strain_time{0.0}, strain_value{model.max_strain()};
    const auto loop_start = Clock::now();
    bool running = observe(0, 0.0);
    if (scene.snapshot_every > 0) snapshot(0, 0.0);
    auto last_progress = Clock::now();
    result_.stop_reason = "max_time";
    while (running) {
      ++step_;
      time_ = static_cast<double>(step_) * dt_;
      model.set_clock(step_, time_);
      if (!integrator_->step(model, dt_)) {
        fail(RunStatus::non_finite, step_, time_, non_finite_node());
        break;
      }
      // Work over the step by the trapezoidal rule (second order: integrator.hpp).
      dissipated_ += 0.5 * (dissipation_before_ + model.dissipation_power()) * dt_;
      pressure_work_ += 0.5 * (pressure_power_before_ + model.pressure_power()) * dt_;
      dissipation_before_ = model.dissipation_power();
      pressure_power_before_ = model.pressure_power();
      if (model.breaks().size() != breaks_seen_) {
        breaks_seen_ = model.breaks().size();
        last_break_time_ = time_;
        if (vents_when_open_ && !model.gas_escaped() && has_come_apart(model)) {
          model.vent_everywhere();  // from the next step on (Venting::open_shell)
          result_.gas_escaped_time = time_;
        }
      }
      const bool quiet = time_ - last_break_time_ >= scene.quiet_time;
      const bool at_max_time = time_ >= scene.max_time;
      const bool observe_now = step_ % scene.observe_every == 0;
      bool done = at_max_time || (quiet && scene.stop_rule == StopRule::quiet);
      const bool observed = observe_now || done;
      if (observed && !observe(step_, time_)) break;
      // The final-state rule looks at the strains of the quiet window (stop_rule.hpp), sampled
      // on its own cadence (16 per window) whatever output.observe_every is.
      bool settled = false;
      if (scene.stop_rule == StopRule::final_state && step_ % strain_every == 0) {
        strain_time.push_back(time_);
        strain_value.push_back(observed ? result_.observables.max_strain.back() : model.max_strain());  // same state
        if (!done && quiet) {
          settled = strains_settled(strain_trend(strain_time, strain_value, time_, scene.quiet_time), time_,
                                    scene.quiet_time, scene.max_time, scene.breaking_strain);
          done = settled;
        }
      }
      if (scene.snapshot_every > 0 && (step_ % scene.snapshot_every == 0 || done)) snapshot(step_, time_);
      if (progress && Clock::now() - last_progress > std::chrono::seconds(1)) {
        last_progress = Clock::now();
        progress({step_, time_, scene.max_time, model.breaks().size(),
                  std::chrono::duration<double>(last_progress - wall_start).count()});
      }
      if (done) {
        result_.stop_reason = settled ? "final" : (at_max_time ? "max_time" : "quiet");
        break;
      }
    }
    result_.stepping_seconds = std::chrono::duration<double>(Clock::now() - loop_start).count();
  }

  // The run's end state into the result: the last step's, or after a failed check the last
  // good observation's (nothing after it is a result).
  void finish() {
    SimulationResult& result = result_;
    result.breaks = model_.breaks();
    result.intact = model_.intact;
    if (result.status == RunStatus::completed) {
      result.steps = step_;
      result.end_time = time_;
      result.final_position = model_.position;
      return;
    }
    result.stop_reason = std::string(status_name(result.status));
    if (result.gas_escaped_time && *result.gas_escaped_time > good_time_) {
      result.gas_escaped_time = std::numeric_limits<double>::quiet_NaN();  // after the last good state
    }
    result.steps = good_step_;
    result.end_time = good_time_;
    result.final_position = std::move(good_position_);
    while (!result.breaks.empty() && result.breaks.back().step > good_step_) {
      result.intact[static_cast<std::size_t>(result.breaks.back().spring)] = 1;
      result.breaks.pop_back();
    }
    auto& snaps = result.snapshots;
    while (!snaps.step.empty() && snaps.step.back() > good_step_) {
      snaps.step.pop_back();
      snaps.time.pop_back();
      snaps.position.resize(snaps.position.size() - 3 * model_.node_count());
    }
  }

 private:
  void fail(RunStatus status, std::int64_t step, double time, const std::string& what) {
    result_.status = status;
    result_.failed_step = step;
    result_.failure = "step " + std::to_string(step) + " (t = " + shortest_decimal(time) + " s): " + what;
  }

  // Appends an observation; false (and the run failed) when a check does not pass.
  bool observe(std::int64_t step, double time) {
    ShellModel& model = model_;
    const double kinetic = model.kinetic_energy();
    const double elastic = model.elastic_energy();
    const double volume = model.volume();
    const double work = pressure_work_;
    const bool on_plate = !model.plate_stiffness.empty();
    // The plate's contact is elastic: what it holds belongs to the stored energy (0 without).
    const double plate = on_plate ? model.plate_energy() : 0.0;
    const bool bending = !model.hinges.empty();
    const double bent = bending ? model.bending_energy() : 0.0;
    const bool angular = !model.corners.empty();
    const double turned = angular ? model.angular_energy() : 0.0;
    for (const auto& [value, name] :
         {std::pair{kinetic, "kinetic energy"}, std::pair{elastic, "elastic energy"}, std::pair{volume, "volume"},
          std::pair{work, "pressure work"}, std::pair{dissipated_, "dissipated energy"},
          std::pair{plate, "plate energy"}, std::pair{bent, "bending energy"}, std::pair{turned, "angular energy"}}) {
      if (!std::isfinite(value)) {
        fail(RunStatus::non_finite, step, time, std::string(name) + " is not finite");
        return false;
      }
    }
    const double stored = elastic + bent + turned + plate;
    const double residual = kinetic + stored + dissipated_ + model.broken_energy() - work - kinetic0_;
    const double scale = std::max(kinetic0_ + std::abs(work), kinetic + stored + dissipated_ + model.broken_energy());
    if (std::abs(residual) > scene_.energy_tolerance * scale) {
      fail(RunStatus::energy_balance, step, time,
           "energy balance residual " + significant(residual, 4) + " J exceeds the tolerance " +
               significant(scene_.energy_tolerance * scale, 4) + " J (monitor.energy_tolerance = " +
               shortest_decimal(scene_.energy_tolerance) + " of " + significant(scale, 4) + " J)");
      return false;
    }
    if (model.breaks().size() != breaks_at_largest_) {
      largest_ = find_fragments(model.spring_i, model.spring_j, model.intact, model.mass).mass.front();
      breaks_at_largest_ = model.breaks().size();
    }
    Observables& obs = result_.observables;
    obs.step.push_back(step);
    obs.time.push_back(time);
    obs.kinetic.push_back(kinetic);
    obs.elastic.push_back(elastic);
    obs.pressure_work.push_back(work);
    if (on_plate) obs.plate.push_back(plate);
    if (bending) obs.bending.push_back(bent);
    if (angular) obs.angular.push_back(turned);
    obs.dissipated.push_back(dissipated_);
    obs.broken.push_back(model.broken_energy());
    obs.residual.push_back(residual);
    obs.volume.push_back(volume);
    obs.dv.push_back((volume - volume0_) / volume0_);
    obs.intact.push_back(static_cast<std::int64_t>(model.intact_count()));
    obs.largest_fragment.push_back(largest_);
    obs.max_strain.push_back(model.max_strain());
    good_position_ = model.position;
    good_step_ = step;
    good_time_ = time;
    return true;
  }

  void snapshot(std::int64_t step, double time) {
    auto& snaps = result_.snapshots;
    snaps.step.push_back(step);
    snaps.time.push_back(time);
    snaps.position.insert(snaps.position.end(), model_.position.begin(), model_.position.end());
  }

  // Whether the intact springs no longer hold every node in one piece.
  static bool has_come_apart(const ShellModel& model) {
    return find_fragments(model.spring_i, model.spring_j, model.intact, model.mass).mass.size() > 1;
  }

  // The first node whose position or velocity is not finite (after a failed step).
  std::string non_finite_node() const {
    for (std::size_t i = 0; i < model_.node_count(); ++i) {
      for (const auto* values : {&model_.position, &model_.velocity}) {
        for (int d = 0; d < 3; ++d) {
          if (!std::isfinite((*values)[3 * i + d])) {
            return "node " + std::to_string(i) + (values == &model_.position ? " position" : " velocity") +
                   " is not finite";
          }
        }
      }
    }
    return "state is not finite";
  }

  const Scene& scene_;
  ShellModel& model_;
  SimulationResult& result_;
  Integrator* integrator_;
  const double dt_;
  const double volume0_, kinetic0_;  // of the loaded shell
  // The gas leaves the whole shell once it has come apart (Venting::open_shell).
  const bool vents_when_open_ = scene_.loading == Loading::pressure && scene_.venting == Venting::open_shell;
  double dissipated_ = 0.0, pressure_work_ = 0.0;  // [J], integrated over the steps
  double dissipation_before_ = 0.0, pressure_power_before_ = 0.0;
  double last_break_time_ = 0.0;
  std::size_t breaks_seen_ = 0;
  double largest_ = 0.0;  // the largest fragment's mass, recomputed when springs broke
  std::size_t breaks_at_largest_ = 0;
  std::vector<double> good_position_;  // the last observation that passed every check
  std::int64_t good_step_ = 0;
  double good_time_ = 0.0;
  std::int64_t step_ = 0;
  double time_ = 0.0;
};

}  // namespace

SimulationResult simulate(const Scene& scene, const std::function<void(const Progress&)>& progress,
                          OnFailure on_failure) {
  const auto wall_start = Clock::now();
  SimulationResult result;
  result.mesh = make_mesh(scene);
  const BreathingMode mode = breathing_mode(result.mesh, scene);
  result.affine_c = mode.elastic_constant;
  result.breathing_omega = mode.omega;
  result.damping = resolve_damping(scene, mode);
  ShellModel model(result.mesh, model_parameters(scene, result.damping));
  result.node_mass = model.mass;
  result.total_mass = model.total_mass();
  result.stiffness = model.stiffness;

  const IntegratorEntry* entry = find_integrator(scene.integrator);
  if (entry == nullptr) throw InputError("unknown integrator '" + scene.integrator + "'");
  result.stability = estimate_stability(model);
  choose_time_step(scene, *entry, result);
  if (scene.loading == Loading::impact) apply_impact(scene, model, result);

  const double volume0 = model.volume();
  const double kinetic0 = model.kinetic_energy();
  auto integrator = entry->make();
  model.set_clock(0, 0.0);
  integrator->start(model, result.dt);
  TimeLoop loop(scene, model, *integrator, result, volume0, kinetic0);
  loop.run(progress, wall_start);
  loop.finish();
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
