#pragma once
// Time integrators behind one interface, chosen by name from one table.
//   velocity Verlet (velocity_verlet.cpp): second order (dashpots too), symplectic when undamped,
//   stable for omega dt < 2 undamped.
//   Gear 4th-order predictor-corrector with 5 values (gear_integrator.cpp), as the paper.
// An integrator advances a ShellModel; its virtual calls happen once per step, never inside
// the loops over nodes or springs.
#include <array>
#include <memory>
#include <string_view>

namespace shellfrag::sim {

class ShellModel;

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Once before the first step: evaluates the forces of the initial state.
  virtual void start(ShellModel& model, double dt) = 0;
  // Advances positions and velocities (and the integrator's own values) by dt; evaluates the
  // model once (which also breaks springs). Returns false when a position or velocity of the
  // new state is not finite: a running check folded into the update loops (the sum of
  // 0 * value over the updated values is 0, or NaN exactly when one is NaN or infinite), so
  // it costs one add per value and no branch (bench/sim_step_bench.cpp).
  virtual bool step(ShellModel& model, double dt) = 0;
};

// Every scheme's evaluation sees positions and an estimate of the velocity at t + dt with an
// error O(dt^2) (Verlet: v(t + dt/2) + a(t) dt/2; Gear: the predictor), so the run sums the
// pressure work and dissipated energy from the powers by the trapezoidal rule (simulation.cpp).
struct IntegratorEntry {
  std::string_view name;
  // Largest omega dt accepted on an undamped mesh (times kSafety); with dashpots the limit is
  // lowered to the damped oscillator's (damped_omega_dt_limit).
  double stable_omega_dt;
  std::unique_ptr<Integrator> (*make)();
  std::string_view description;
  // Largest omega dt for which the undamped oscillator is stable (theory).
  double oscillator_omega_dt = 0.0;
  // Spectral radius of one step of the scheme on the damped oscillator
  // x'' = -omega^2 x - 2 zeta omega x' (power iteration over the scheme's own update).
  double (*oscillator_growth)(double omega_dt, double zeta) = nullptr;
};

std::unique_ptr<Integrator> make_velocity_verlet();
std::unique_ptr<Integrator> make_gear_integrator();
double verlet_oscillator_growth(double omega_dt, double zeta);
double gear_oscillator_growth(double omega_dt, double zeta);

inline constexpr std::array integrator_table{
    // Central difference: |eigenvalues| = 1 for omega dt <= 2.
    IntegratorEntry{"verlet", 2.0, make_velocity_verlet, "velocity Verlet (2nd order; symplectic when undamped)", 2.0,
                    verlet_oscillator_growth},
    // Amplification matrix of the 5-value scheme with one corrector on x'' = -omega^2 x:
    // radius below 1 at omega dt 1.056-1.10 and > 1 + 1e-3 beyond 1.11; below 1.05 it exceeds
    // 1 by at most 0.0032 (at 0.9), a slow growth that damping removes.
    IntegratorEntry{"gear", 1.0, make_gear_integrator, "Gear predictor-corrector, 5 values (4th order), as the paper",
                    1.056, gear_oscillator_growth},
};

// The largest omega dt (at most stable_omega_dt) below which the scheme's spectral radius on
// the damped oscillator with ratio zeta stays <= 1 + 1e-3 (scan in steps of 0.02 from 0, then
// 12 bisections). A dashpot evaluated explicitly lowers the limit: Verlet 2 at zeta = 0, 1.64,
// 0.83 and 0.47 at zeta = 0.1, 0.5 and 1; Gear 0.77, 0.28 and 0.15 (the radius of the schemes'
// step matrices; tests/sim/oscillator_growth_test.cpp). The accepted step uses this with the
// mesh's zeta (StabilityEstimate::damping_ratio).
double damped_omega_dt_limit(const IntegratorEntry& entry, double zeta);

// The entry named `name`; nullptr when there is none.
const IntegratorEntry* find_integrator(std::string_view name);

}  // namespace shellfrag::sim
