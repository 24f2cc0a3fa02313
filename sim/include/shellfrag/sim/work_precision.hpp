#pragma once
// The work-precision study of a scene (`shellfrag numerics`): for every integrator of the
// table over a ladder of steps dt_k = dt_0 2^-k (dt_0 = kSafety * 2 / omega_max, the largest
// step Verlet accepts; Gear is run there too, with allow_unstable_dt), the wall time of the
// time loop and the error against a reference (the same scene with
// `reference_integrator` at a much smaller step):
//   position          RMS_i |x_i - x_i,ref| / RMS_i |x_i,ref - x_i(0)| at t_a, a multiple of
//                     dt_0 near half the reference's first break (or two breathing periods
//                     when nothing breaks): the intact phase, where trajectories converge;
//   energy            max over [0, t_a] of |residual| / energy scale (simulation.hpp); needs
//                     no reference;
//   breathing         |dv(t_a) - dv_lin(t_a)| / max |dv_lin|, against the linear breathing
//                     solution of the affine shell (omega^2 = 2 C / (M R^2)): impact
//                     e = v0/(omega R) sin(omega t), pressure e = e_eq (1 - cos omega t) with
//                     e_eq = 3 P0 V0 / (2 C); dv_lin = (1 + e)^3 - 1. A model error floor (the
//                     random network is softer than the affine shell, C_eff ~ 0.91 C), not an
//                     integration error;
//   after fracture, per seed against the reference of the same seed, mean over `seeds`:
//   fragments         |n - n_ref| / n_ref,
//   largest_fraction  |Mmax/Mtot - ref|,
//   tau               |tau - tau_ref| (compare's fit_power_law, continuous, xmin by KS),
//   broken_curve      max_t |B(t) - B_ref(t)| / springs (B: broken springs at time t),
//   energy_fracture   max over the whole run of |residual| / energy scale (no reference).
// The noise floor of a fracture observable is its standard deviation over the seeds'
// reference runs: another mesh of the same scene, so no smaller step can beat it.
// Convergence orders: least-squares slope of ln(error) against ln(dt) over the asymptotic
// range only: completed levels with omega_max dt <= half the scheme's oscillator limit
// (integrator.hpp; Verlet 1.0, Gear 0.528), whose error is above the floor (10 x the
// reference's own error for positions, the noise floor after fracture, 1e-13 otherwise),
// and, for the observables measured against the fracture reference, at least 3 halvings
// above that reference (e_k = C (dt_k^p - dt_ref^p) would bias the slope up). Fewer than 3
// such levels: order NaN, `at_floor`. `breathing` is a model floor and gets no order.
// The local slopes between neighbouring used levels come with each order (`curved` when they
// differ by more than 0.3).
// Stability: omega_max (power iteration) and the Gershgorin bound against the step where each
// integrator is observed to blow up (bisection in ln dt, `bisections` times, on the scene
// with breaking off and its load at 1% (the linear regime omega_max describes),
// `stability_steps` steps per try, failed = the run's non-finite or energy monitor fired),
// bracketed by [1/4, 4] x (omega dt)_max / omega_max; plus a run of each integrator at its
// "auto" step on the scene as given.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "shellfrag/sim/scene.hpp"

namespace shellfrag::sim {

struct WorkPrecisionOptions {
  int levels = 5;                     // ladder dt_0 2^-k, k = 0 .. levels-1; [1, 12]
  int reference_levels = 3;           // position reference at dt_0 2^-(levels-1+reference_levels); [1, 8]
  int fracture_reference_levels = 2;  // fracture reference at dt_0 2^-(levels-1+this); [0, 6]
  std::string reference_integrator = "gear";
  int seeds = 3;  // fracture runs on seeds scene.seed, scene.seed + 1, ...; [1, 100]
  int threads = 1;
  bool ladder = true;                   // false: only the stability table (extreme scenes)
  bool fracture = true;                 // the after-fracture observables (the expensive part)
  bool stability = true;                // the stability table (blow-up bisection and runs at "auto")
  int bisections = 8;                   // of the blow-up step; [1, 30]
  std::int64_t stability_steps = 2000;  // steps per stability try; [10, 1e7]
};

// One (integrator, level, observable) of the ladder.
struct LadderPoint {
  std::string integrator;
  int level = 0;
  double dt = 0.0;            // [s]
  double omega_dt = 0.0;      // omega_max (power iteration) * dt
  std::string observable;     // position, energy, breathing, fragments, largest_fraction, tau,
                              // broken_curve, energy_fracture
  std::string status;         // status_name() of the run(s): completed, non_finite, energy_balance
  double error = 0.0;         // NaN when the run failed or the value does not exist
  double noise_floor = 0.0;   // fracture observables: sd over seeds of the reference; else NaN
  double wall_seconds = 0.0;  // time loop, mean per run (fracture: per seed)
  std::int64_t steps = 0;
};

struct ConvergenceOrder {
  std::string integrator;
  std::string observable;
  double order = 0.0;                // slope of ln error vs ln dt; NaN with fewer than 3 usable levels
  int points = 0;                    // levels used
  bool at_floor = false;             // fewer than 3 usable levels (at a floor or unstable)
  std::vector<double> local_slopes;  // between neighbouring used levels, coarse to fine
  bool curved = false;               // the local slopes differ by more than 0.3: not (yet) one power law
};

struct StabilityRow {
  std::string integrator;
  double theory_omega_dt = 0.0;  // (omega dt)_max of the scheme on the damped oscillator (integrator.hpp)
  double accepted_dt = 0.0;      // the largest dt simulate() accepts [s]
  double auto_dt = 0.0;          // time.dt = "auto" [s]
  double blowup_dt = 0.0;        // smallest dt observed to fail [s]; NaN: none up to the bracket
  double stable_dt = 0.0;        // largest dt observed to pass [s]; NaN: none down to the bracket
  double blowup_omega_dt = 0.0;  // omega_max (power) * blowup_dt
  std::string blowup_reason;     // failure of the first blown-up try at blowup_dt
  // The scene as given at its "auto" step (same checks, breaking on):
  std::string auto_status;
  double auto_energy_error = 0.0;  // max |residual| / scale
  double auto_broken_fraction = 0.0;
  std::int64_t auto_fragments = 0;
  double auto_wall_seconds = 0.0;
  std::int64_t auto_steps = 0;
};

struct WorkPrecisionStudy {
  std::string scene_name;
  std::int64_t nodes = 0;
  std::int64_t springs = 0;
  double omega_power = 0.0;       // [rad/s]
  double omega_gershgorin = 0.0;  // [rad/s]
  double damping_ratio = 0.0;     // zeta of the fastest mode (StabilityEstimate::damping_ratio)
  double breathing_omega = 0.0;   // [rad/s]
  double dt0 = 0.0;               // top of the ladder [s]
  double position_time = 0.0;     // t_a [s]; NaN when the shell breaks before dt_0
  double first_break_time = 0.0;  // of the reference (first seed) [s]; NaN: no break
  double reference_dt = 0.0, fracture_reference_dt = 0.0;
  double reference_position_error = 0.0;  // reference vs reference at half its step
  std::vector<LadderPoint> ladder;
  std::vector<ConvergenceOrder> orders;
  std::vector<StabilityRow> stability;
  // Reference fracture observables over the seeds (mean, sd).
  struct Spread {
    std::string observable;
    double mean = 0.0, sd = 0.0;
  };
  std::vector<Spread> reference_spread;
};

// Throws InputError naming the first option out of range (or an unknown reference integrator).
void validate(const WorkPrecisionOptions& options);

// Runs the study of `scene` (its seed is the first seed; scene.threads is replaced by
// options.threads). Throws InputError for options out of range or an unknown reference
// integrator. `progress` (may be empty) gets one line per finished run.
WorkPrecisionStudy run_work_precision(const Scene& scene, const std::string& scene_name,
                                      const WorkPrecisionOptions& options,
                                      const std::function<void(const std::string&)>& progress = {});

// Least-squares slope of ln y against ln x over the pairs with finite x, y > 0; NaN with
// fewer than 2 such pairs.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace shellfrag::sim
