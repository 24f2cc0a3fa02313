#pragma once
// Time integrators behind one interface, chosen by name from one table.
//   velocity Verlet (velocity_verlet.hpp): second order, symplectic, stable for omega dt < 2.
//   Gear 4th-order predictor-corrector with 5 values (gear_integrator.hpp), as the paper.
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

struct IntegratorEntry {
  std::string_view name;
  // Largest omega dt for which the scheme is stable on a harmonic oscillator.
  double stable_omega_dt;
  std::unique_ptr<Integrator> (*make)();
  std::string_view description;
  // The velocity the step's evaluation sees: true for the half-step v(t + dt/2) (Verlet), whose
  // power P dt is already the midpoint rule for the work over the step; false for an estimate
  // of v(t + dt) (Gear's predictor), for which the run sums the power by the trapezoidal rule.
  // (Pressure work and dissipated energy, simulation.cpp; a one-sided sum would be first order
  // and overstate the work from rest by W / steps.)
  bool half_step_velocity = false;
};

std::unique_ptr<Integrator> make_velocity_verlet();
std::unique_ptr<Integrator> make_gear_integrator();

inline constexpr std::array integrator_table{
    // Central difference: |eigenvalues| = 1 for omega dt <= 2.
    IntegratorEntry{"verlet", 2.0, make_velocity_verlet, "velocity Verlet (2nd order, symplectic)", true},
    // Amplification matrix of the 5-value scheme with one corrector on x'' = -omega^2 x:
    // spectral radius > 1 + 1e-3 beyond omega dt = 1.056 (computed with Eigen; below it the
    // radius exceeds 1 by only ~ (omega dt)^6 / 30, a slow growth that damping removes).
    IntegratorEntry{"gear", 1.0, make_gear_integrator, "Gear predictor-corrector, 5 values (4th order), as the paper"},
};

// The entry named `name`; nullptr when there is none.
const IntegratorEntry* find_integrator(std::string_view name);

}  // namespace shellfrag::sim
