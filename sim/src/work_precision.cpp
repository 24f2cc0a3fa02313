#include "shellfrag/sim/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "shellfrag/compare/power_law_fit.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNever = 1e300;              // a time or strain no run reaches
constexpr std::int64_t kFractureObserve = 4;  // fracture runs observe every 4 steps of dt_0

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("numerics: " + what);
}

// max over the observations of |residual| / scale (the monitor's ratio, simulation.hpp).
double worst_energy_ratio(const Observables& o) {
  double worst = 0.0;
  if (o.kinetic.empty()) return kNaN;
  const double kinetic0 = o.kinetic.front();
  for (std::size_t k = 0; k < o.residual.size(); ++k) {
    // The stored energy of the optional terms, where the scene has them (as the run monitor).
    const double stored = (o.bending.empty() ? 0.0 : o.bending[k]) + (o.angular.empty() ? 0.0 : o.angular[k]);
    const double content = o.kinetic[k] + o.elastic[k] + stored + o.dissipated[k] + o.broken[k];
    const double scale = std::max(kinetic0 + std::abs(o.pressure_work[k]), content);
    if (scale > 0.0) worst = std::max(worst, std::abs(o.residual[k]) / scale);
  }
  return worst;
}

double rms_relative_difference(const std::vector<double>& x, const std::vector<double>& ref,
                               const std::vector<double>& x0) {
  double diff = 0.0, moved = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    diff += (x[k] - ref[k]) * (x[k] - ref[k]);
    moved += (ref[k] - x0[k]) * (ref[k] - x0[k]);
  }
  return moved > 0.0 ? std::sqrt(diff / moved) : kNaN;
}

std::vector<double> initial_positions(const SimulationResult& r) {
  std::vector<double> x0;
  x0.reserve(3 * r.mesh.positions.size());
  for (const auto& p : r.mesh.positions) x0.insert(x0.end(), p.begin(), p.end());
  return x0;
}

// What the fracture observables need from one run.
struct FractureRun {
  bool completed = false;
  std::string status;
  double fragments = kNaN, largest_fraction = kNaN, tau = kNaN, energy = kNaN, wall = 0.0;
  std::int64_t steps = 0;
  std::vector<double> broken;  // broken springs at observation j (time j * kFractureObserve * dt_0)
  double springs = 0.0;
};

FractureRun fracture_observables(const SimulationResult& r, std::int64_t observe_every) {
  FractureRun f;
  f.completed = r.completed();
  f.status = std::string(status_name(r.status));
  f.wall = r.stepping_seconds;
  f.steps = r.steps;
  f.springs = static_cast<double>(r.mesh.springs.size());
  if (!f.completed) return f;
  f.fragments = static_cast<double>(r.fragments.mass.size());
  f.largest_fraction = r.fragments.mass.front() / r.total_mass;
  try {
    f.tau = fit_power_law(r.fragments.mass, PowerLawOptions{}, "fragments").tau;
  } catch (const Error&) {
    f.tau = kNaN;  // too few fragments for a tail
  }
  f.energy = worst_energy_ratio(r.observables);
  const auto& o = r.observables;
  for (std::size_t k = 0; k < o.step.size(); ++k) {
    if (o.step[k] % observe_every == 0) f.broken.push_back(f.springs - static_cast<double>(o.intact[k]));
  }
  if (!o.intact.empty()) f.broken.push_back(f.springs - static_cast<double>(o.intact.back()));
  return f;
}

double curve_difference(const std::vector<double>& a, const std::vector<double>& b, double springs) {
  if (a.empty() || b.empty()) return kNaN;
  double worst = 0.0;
  for (std::size_t j = 0; j < std::max(a.size(), b.size()); ++j) {
    const double x = a[std::min(j, a.size() - 1)], y = b[std::min(j, b.size() - 1)];
    worst = std::max(worst, std::abs(x - y));
  }
  return worst / springs;
}

struct MeanSd {
  double mean = kNaN, sd = kNaN;
};
MeanSd mean_sd(const std::vector<double>& values) {
  std::vector<double> v;
  for (const double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  MeanSd m;
  if (v.empty()) return m;
  double sum = 0.0;
  for (const double x : v) sum += x;
  m.mean = sum / static_cast<double>(v.size());
  if (v.size() < 2) return m;
  double ss = 0.0;
  for (const double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return m;
}

// The linear breathing solution of the affine shell (see the header): dv_lin(t) and its
// amplitude max |dv_lin|.
std::pair<double, double> breathing(const Scene& scene, const SimulationResult& r, double t) {
  const double omega = r.breathing_omega;
  const double c = r.affine_c;
  if (scene.loading == Loading::impact) {
    const double amplitude = r.initial_velocity / (omega * scene.radius);
    const double e = amplitude * std::sin(omega * t);
    return {std::pow(1.0 + e, 3) - 1.0, std::pow(1.0 + amplitude, 3) - 1.0};
  }
  const double v0 = 4.0 / 3.0 * std::numbers::pi * std::pow(scene.radius, 3);
  const double e_eq = 3.0 * scene.pressure * v0 / (2.0 * c);
  const double e = e_eq * (1.0 - std::cos(omega * t));
  return {std::pow(1.0 + e, 3) - 1.0, std::pow(1.0 + 2.0 * e_eq, 3) - 1.0};
}

}  // namespace

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
    if (!(x[k] > 0.0 && y[k] > 0.0 && std::isfinite(x[k]) && std::isfinite(y[k]))) continue;
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  if (n < 2) return kNaN;
  const double denominator = n * sxx - sx * sx;
  return denominator > 0.0 ? (n * sxy - sx * sy) / denominator : kNaN;
}

void validate(const WorkPrecisionOptions& opt) {
  require(opt.levels >= 1 && opt.levels <= 12, "levels " + std::to_string(opt.levels) + " out of range [1, 12]");
  require(opt.reference_levels >= 1 && opt.reference_levels <= 8,
          "reference levels " + std::to_string(opt.reference_levels) + " out of range [1, 8]");
  require(opt.fracture_reference_levels >= 0 && opt.fracture_reference_levels <= 6,
          "fracture reference levels out of range [0, 6]");
  require(opt.seeds >= 1 && opt.seeds <= 100, "seeds " + std::to_string(opt.seeds) + " out of range [1, 100]");
  require(opt.bisections >= 1 && opt.bisections <= 30, "bisections out of range [1, 30]");
  require(opt.threads >= 1 && opt.threads <= 1024,
          "threads " + std::to_string(opt.threads) + " out of range [1, 1024]");
  require(opt.stability_steps >= 10 && opt.stability_steps <= 10'000'000, "stability steps out of range [10, 1e7]");
  require(find_integrator(opt.reference_integrator) != nullptr,
          "unknown reference integrator '" + opt.reference_integrator + "'");
}

namespace {

using Say = std::function<void(const std::string&)>;

SimulationResult run_at(Scene s, const std::string& integrator, double dt) {
  s.integrator = integrator;
  s.dt = dt;
  return simulate(s, {}, OnFailure::return_result);
}

// omega_max (power iteration and Gershgorin), the damping ratio and the mesh's size.
void measure_mesh(const Scene& base, WorkPrecisionStudy& study) {
  const ShellMesh probe_mesh = make_mesh(base);
  const ShellModel probe(probe_mesh, model_parameters(base, probe_mesh));
  const StabilityEstimate e = estimate_stability(probe);
  study.omega_power = e.power_omega;
  study.omega_gershgorin = e.gershgorin_omega;
  study.damping_ratio = e.damping_ratio();
  study.nodes = static_cast<std::int64_t>(probe.node_count());
  study.springs = static_cast<std::int64_t>(probe.spring_count());
}

// The reference fracture runs, one per seed (none without a ladder, one without fracture);
// the first also gives the breathing omega and the first break t_b.
std::vector<FractureRun> reference_runs(const Scene& base, const WorkPrecisionOptions& opt, WorkPrecisionStudy& study,
                                        const Say& say) {
  const int finest = opt.levels - 1;
  const int fracture_seeds = opt.ladder && opt.fracture ? opt.seeds : (opt.ladder ? 1 : 0);
  std::vector<FractureRun> reference(static_cast<std::size_t>(fracture_seeds));
  const std::int64_t ref_observe = kFractureObserve << (finest + opt.fracture_reference_levels);
  study.first_break_time = kNaN;
  for (int k = 0; k < fracture_seeds; ++k) {
    Scene s = base;
    s.seed = base.seed + static_cast<std::uint64_t>(k);
    s.observe_every = ref_observe;
    const SimulationResult r = run_at(s, opt.reference_integrator, study.fracture_reference_dt);
    if (!r.completed()) {
      throw NumericalError("numerics: the reference run (" + opt.reference_integrator +
                           ", dt = " + shortest_decimal(study.fracture_reference_dt) + " s, seed " +
                           std::to_string(s.seed) + ") failed: " + r.failure);
    }
    if (k == 0) {
      study.breathing_omega = r.breathing_omega;
      if (!r.breaks.empty()) study.first_break_time = r.breaks.front().time;
    }
    reference[static_cast<std::size_t>(k)] = fracture_observables(r, ref_observe);
    say("reference " + opt.reference_integrator + " dt " + significant(study.fracture_reference_dt, 3) + " seed " +
        std::to_string(s.seed) + ": " + std::to_string(r.steps) + " steps, " + significant(r.stepping_seconds, 3) +
        " s");
  }

  return reference;
}

// The intact phase: positions at t_a against the reference, the energy residual and the
// linear breathing solution, per integrator and level.
void intact_ladder(const Scene& base, const WorkPrecisionOptions& opt, WorkPrecisionStudy& study, const Say& say) {
  const double dt0 = study.dt0;
  const int finest = opt.levels - 1;
  // t_a: a multiple of dt_0 (so every level lands on it exactly) near half the first break.
  if (std::isfinite(study.first_break_time)) {
    study.position_time = std::floor(0.5 * study.first_break_time / dt0) * dt0;
  } else {
    const double periods = 2.0 * 2.0 * std::numbers::pi / study.breathing_omega;
    study.position_time = std::max(1.0, std::floor(std::min(periods, base.max_time) / dt0)) * dt0;
  }
  if (study.position_time < dt0) study.position_time = kNaN;

  const bool intact_phase = std::isfinite(study.position_time);
  Scene intact = base;
  intact.max_time = study.position_time;
  intact.quiet_time = kNever;
  std::vector<double> x_ref, x0;
  if (intact_phase) {
    auto at = [&](const std::string& integrator, int level) {
      Scene s = intact;
      s.observe_every = std::int64_t{1} << level;
      return run_at(s, integrator, std::ldexp(dt0, -level));
    };
    const int ref_level = finest + opt.reference_levels;
    const SimulationResult ref = at(opt.reference_integrator, ref_level);
    const SimulationResult finer = at(opt.reference_integrator, ref_level + 1);
    if (!ref.completed() || !finer.completed()) {
      throw NumericalError("numerics: the position reference run failed: " + ref.failure + finer.failure);
    }
    x_ref = ref.final_position;
    x0 = initial_positions(ref);
    study.reference_position_error = rms_relative_difference(finer.final_position, x_ref, x0);
    for (const auto& entry : integrator_table) {
      const std::string name(entry.name);
      for (int level = 0; level <= finest; ++level) {
        const SimulationResult r = at(name, level);
        const double dt = std::ldexp(dt0, -level);
        const std::string status(status_name(r.status));
        const bool ok = r.completed();
        const auto [dv_lin, amplitude] = breathing(base, r, study.position_time);
        const double values[3] = {ok ? rms_relative_difference(r.final_position, x_ref, x0) : kNaN,
                                  ok ? worst_energy_ratio(r.observables) : kNaN,
                                  ok ? std::abs(r.observables.dv.back() - dv_lin) / amplitude : kNaN};
        const char* names[3] = {"position", "energy", "breathing"};
        for (int q = 0; q < 3; ++q) {
          study.ladder.push_back({name, level, dt, study.omega_power * dt, names[q], status, values[q], kNaN,
                                  r.stepping_seconds, r.steps});
        }
        say(name + " level " + std::to_string(level) + " (intact phase): " + status);
      }
    }
  }
}

// After fracture: fragments, Mmax/Mtot, tau, B(t) and the energy residual against the
// reference runs of the same seeds, with the seed spread of the references as noise floors.
void fracture_ladder(const Scene& base, const WorkPrecisionOptions& opt, const std::vector<FractureRun>& reference,
                     WorkPrecisionStudy& study, const Say& say) {
  const double dt0 = study.dt0;
  const int finest = opt.levels - 1;
  std::vector<std::vector<double>> ref_values(4);  // fragments, largest, tau, broken_curve (per seed)
  for (const auto& f : reference) {
    ref_values[0].push_back(f.fragments);
    ref_values[1].push_back(f.largest_fraction);
    ref_values[2].push_back(f.tau);
  }
  // The spread of B(t) over seeds: max over t of the sd across seeds, / springs.
  double curve_sd = 0.0;
  const std::size_t longest = [&] {
    std::size_t m = 0;
    for (const auto& f : reference) m = std::max(m, f.broken.size());
    return m;
  }();
  for (std::size_t j = 0; j < longest; ++j) {
    std::vector<double> at_j;
    for (const auto& f : reference) {
      at_j.push_back(f.broken.empty() ? kNaN : f.broken[std::min(j, f.broken.size() - 1)] / f.springs);
    }
    const double sd = mean_sd(at_j).sd;
    if (std::isfinite(sd)) curve_sd = std::max(curve_sd, sd);
  }
  const char* names[5] = {"fragments", "largest_fraction", "tau", "broken_curve", "energy_fracture"};
  double floors[5];
  for (int q = 0; q < 3; ++q) {
    const MeanSd m = mean_sd(ref_values[static_cast<std::size_t>(q)]);
    floors[q] = q == 0 ? m.sd / m.mean : m.sd;  // fragments: relative, like its error
    study.reference_spread.push_back({names[q], m.mean, m.sd});
  }
  floors[3] = opt.seeds > 1 ? curve_sd : kNaN;
  floors[4] = kNaN;
  study.reference_spread.push_back({names[3], kNaN, floors[3]});

  for (const auto& entry : integrator_table) {
    const std::string name(entry.name);
    for (int level = 0; level <= finest; ++level) {
      const double dt = std::ldexp(dt0, -level);
      const std::int64_t observe = kFractureObserve << level;
      std::vector<std::vector<double>> errors(5);
      double wall = 0.0;
      std::int64_t steps = 0;
      std::string status = "completed";
      for (int k = 0; k < opt.seeds; ++k) {
        Scene s = base;
        s.seed = base.seed + static_cast<std::uint64_t>(k);
        s.observe_every = observe;
        const FractureRun f = fracture_observables(run_at(s, name, dt), observe);
        const FractureRun& ref = reference[static_cast<std::size_t>(k)];
        wall += f.wall;
        steps += f.steps;
        if (!f.completed) {
          status = f.status;
          continue;
        }
        errors[0].push_back(std::abs(f.fragments - ref.fragments) / ref.fragments);
        errors[1].push_back(std::abs(f.largest_fraction - ref.largest_fraction));
        errors[2].push_back(std::abs(f.tau - ref.tau));
        errors[3].push_back(curve_difference(f.broken, ref.broken, f.springs));
        errors[4].push_back(f.energy);
      }
      for (int q = 0; q < 5; ++q) {
        const double error = status == "completed" ? mean_sd(errors[static_cast<std::size_t>(q)]).mean : kNaN;
        study.ladder.push_back({name, level, dt, study.omega_power * dt, names[q], status, error, floors[q],
                                wall / opt.seeds, steps / opt.seeds});
      }
      say(name + " level " + std::to_string(level) + " (fracture, " + std::to_string(opt.seeds) + " seeds): " + status);
    }
  }
}

// Convergence orders over the asymptotic range (work_precision.hpp).
void convergence_orders(const WorkPrecisionOptions& opt, WorkPrecisionStudy& study) {
  const int finest = opt.levels - 1;
  // Convergence orders over the asymptotic range (work_precision.hpp).
  const int near_reference = finest + opt.fracture_reference_levels - 3;  // finest usable fracture level
  for (const auto& entry : integrator_table) {
    for (const std::string observable :
         {"position", "energy", "fragments", "largest_fraction", "tau", "broken_curve", "energy_fracture"}) {
      const bool against_fracture_reference =
          observable != "position" && observable != "energy" && observable != "energy_fracture";
      std::vector<double> dts, errs;
      bool any = false;
      for (const auto& p : study.ladder) {
        if (p.integrator != entry.name || p.observable != observable) continue;
        any = true;
        double floor = 1e-13;  // round-off
        if (p.observable == "position") floor = 10.0 * study.reference_position_error;
        if (std::isfinite(p.noise_floor)) floor = std::max(floor, p.noise_floor);
        // Levels beyond half the oscillator limit are not in the asymptotic range.
        if (p.status == "completed" && p.error > floor && p.omega_dt <= 0.5 * entry.oscillator_omega_dt &&
            (!against_fracture_reference || p.level <= near_reference)) {
          dts.push_back(p.dt);
          errs.push_back(p.error);
        }
      }
      if (!any) continue;
      ConvergenceOrder o{std::string(entry.name), observable, kNaN, static_cast<int>(dts.size()), false, {}, false};
      for (std::size_t k = 1; k < dts.size(); ++k) {
        o.local_slopes.push_back(std::log(errs[k - 1] / errs[k]) / std::log(dts[k - 1] / dts[k]));
      }
      o.at_floor = dts.size() < 3;
      if (!o.local_slopes.empty()) {
        const auto [lo, hi] = std::minmax_element(o.local_slopes.begin(), o.local_slopes.end());
        o.curved = *hi - *lo > 0.3;
      }
      if (!o.at_floor) o.order = log_log_slope(dts, errs);
      study.orders.push_back(std::move(o));
    }
  }
}

// Stability per integrator: the blow-up step by bisection, and the scene at its "auto" step.
void stability_rows(const Scene& base, const WorkPrecisionOptions& opt, WorkPrecisionStudy& study, const Say& say) {
  // Stability: bisection of the blow-up step on the scene with breaking off.
  // The load at 1% (velocity, pressure; energy 1e-4): the linear regime that omega_max
  // describes. At full load an unbreakable shell strains far (150% at 100 P_c), stiffens
  // and excites its fast modes, and the monitor fires well below the linear limit.
  Scene unbreakable = base;
  unbreakable.velocity *= 0.01;
  unbreakable.energy *= 1e-4;
  unbreakable.pressure *= 0.01;
  unbreakable.breaking_strain = kNever;
  unbreakable.quiet_time = kNever;
  unbreakable.observe_every = std::max<std::int64_t>(1, opt.stability_steps / 20);
  for (const auto& entry : integrator_table) {
    if (!opt.stability) break;
    const std::string name(entry.name);
    StabilityRow row;
    row.integrator = name;
    row.theory_omega_dt = damped_omega_dt_limit(entry, study.damping_ratio);
    row.accepted_dt = kSafety * row.theory_omega_dt / study.omega_power;
    row.auto_dt = kAutoFraction * row.accepted_dt;
    std::string reason;
    auto fails = [&](double dt) {
      Scene s = unbreakable;
      s.max_time = static_cast<double>(opt.stability_steps) * dt;
      const SimulationResult r = run_at(s, name, dt);
      if (!r.completed()) reason = r.failure;
      return !r.completed();
    };
    double lo = 0.25 * entry.stable_omega_dt / study.omega_power;
    double hi = 4.0 * entry.stable_omega_dt / study.omega_power;
    row.blowup_dt = kNaN;
    row.stable_dt = kNaN;
    const bool hi_fails = fails(hi);
    std::string hi_reason = reason;
    if (!hi_fails) {
      row.stable_dt = hi;  // no blow-up up to 4x the theory
    } else if (fails(lo)) {
      row.blowup_dt = lo;  // blows up already at a quarter of the theory
      row.blowup_reason = reason;
    } else {
      for (int b = 0; b < opt.bisections; ++b) {
        const double mid = std::sqrt(lo * hi);
        if (fails(mid)) {
          hi = mid;
          hi_reason = reason;
        } else {
          lo = mid;
        }
      }
      row.blowup_dt = hi;
      row.stable_dt = lo;
      row.blowup_reason = hi_reason;
    }
    row.blowup_omega_dt = study.omega_power * row.blowup_dt;
    // The scene as given, at the integrator's "auto" step.
    Scene s = base;
    s.allow_unstable_dt = false;
    const SimulationResult r = run_at(s, name, 0.0);
    row.auto_status = std::string(status_name(r.status));
    row.auto_energy_error = worst_energy_ratio(r.observables);
    row.auto_broken_fraction = static_cast<double>(r.breaks.size()) / static_cast<double>(r.mesh.springs.size());
    row.auto_fragments = static_cast<std::int64_t>(r.fragments.mass.size());
    row.auto_wall_seconds = r.stepping_seconds;
    row.auto_steps = r.steps;
    say(name + " stability: blow-up at omega dt = " + significant(row.blowup_omega_dt, 4) + "; auto run " +
        row.auto_status);
    study.stability.push_back(row);
  }
}

}  // namespace

WorkPrecisionStudy run_work_precision(const Scene& scene_in, const std::string& scene_name,
                                      const WorkPrecisionOptions& opt,
                                      const std::function<void(const std::string&)>& progress) {
  validate(opt);
  // Its intact-phase reference is the breathing mode's solution (breathing() above), which a
  // shell moving onto a plate does not follow.
  if (scene_in.loading == Loading::impact && scene_in.impact == ImpactMotion::plate) {
    throw InputError(scene_name +
                     ": load.impact = \"plate\" has no breathing-mode reference for the numerics study; "
                     "study the integrators on a radial impact or a pressure scene");
  }
  const Say say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  Scene base = scene_in;
  base.threads = opt.threads;
  base.allow_unstable_dt = true;
  base.snapshot_every = 0;
  WorkPrecisionStudy study;
  study.scene_name = scene_name;
  double widest = 0.0;  // the largest (omega dt)_max of the table: Verlet's
  for (const auto& entry : integrator_table) widest = std::max(widest, entry.stable_omega_dt);
  measure_mesh(base, study);
  const double dt0 = kSafety * widest / study.omega_power;
  study.dt0 = dt0;
  const int finest = opt.levels - 1;
  study.reference_dt = std::ldexp(dt0, -(finest + opt.reference_levels));
  study.fracture_reference_dt = std::ldexp(dt0, -(finest + opt.fracture_reference_levels));
  const std::vector<FractureRun> reference = reference_runs(base, opt, study, say);
  if (opt.ladder) {
    intact_ladder(base, opt, study, say);
    if (opt.fracture) fracture_ladder(base, opt, reference, study, say);
    convergence_orders(opt, study);
  }
  stability_rows(base, opt, study, say);
  return study;
}

}  // namespace shellfrag::sim
