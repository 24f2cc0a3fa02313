// Velocity Verlet (Swope et al. 1982): v += a dt/2; x += v dt; a = F(x, v)/m; v += a dt/2.
// The evaluation sees the full-step velocity estimate v* = v(t + dt/2) + a(t) dt/2 (error
// O(dt^2)), not the half-step velocity: a dashpot force from v(t + dt/2) would be an O(dt)
// error per unit time (first-order positions), and the powers F . v* the run sums by the
// trapezoidal rule are then second order like Gear's. The second kick completes
// v(t + dt) = v* + (a(t + dt) - a(t)) dt/2, the same velocity as the textbook scheme.
// Cost: a(t) kept per coordinate (3N doubles), one store and one load per value.
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/shell_model.hpp"
#include "step_growth.hpp"

namespace shellfrag::sim {
namespace {

class VelocityVerlet final : public Integrator {
 public:
  void start(ShellModel& model, double) override {
    model.evaluate();
    previous_.assign(model.acceleration.size(), 0.0);
  }
  bool step(ShellModel& model, double dt) override {
    const auto count = static_cast<std::int64_t>(model.position.size());
    double* __restrict x = model.position.data();
    double* __restrict v = model.velocity.data();
    const double* __restrict a = model.acceleration.data();
    double* __restrict previous = previous_.data();
    const double half = 0.5 * dt;
    double probe = 0.0;  // 0, or NaN when a new x or v is not finite (order-independent)
#pragma omp parallel for simd num_threads(model.threads()) schedule(static) reduction(+ : probe)
    for (std::int64_t k = 0; k < count; ++k) {
      previous[k] = a[k];
      v[k] += half * a[k];
      x[k] += dt * v[k];
      v[k] += half * a[k];  // v*: the velocity the evaluation sees
      probe += 0.0 * x[k];
    }
    model.evaluate();
#pragma omp parallel for simd num_threads(model.threads()) schedule(static) reduction(+ : probe)
    for (std::int64_t k = 0; k < count; ++k) {
      v[k] += half * (a[k] - previous[k]);
      probe += 0.0 * v[k];
    }
    return probe == 0.0;
  }

 private:
  std::vector<double> previous_;  // a(t) of the step in progress (3N)
};

}  // namespace

// The same update on x'' = -x - 2 zeta x' with dt = omega_dt (omega = 1): growth per step of
// the state norm after a transient (power iteration; the 3 x 3 step matrix's spectral radius).
double verlet_oscillator_growth(double omega_dt, double zeta) {
  const double dt = omega_dt, half = 0.5 * dt;
  const double x0 = 1.0, v0 = 0.37;
  // The state is (x, v, a): a carries over from the step before, evaluated with the velocity
  // before that step's last half kick, so it is not -x - 2 zeta v of the state. The norm is
  // over (x, v); a is normalised with them.
  return step_growth(std::array<double, 3>{x0, v0, -x0 - 2.0 * zeta * v0}, 2, [&](std::array<double, 3>& s) {
    auto& [x, v, a] = s;
    const double previous = a;
    v += half * a;
    x += dt * v;
    v += half * a;
    a = -x - 2.0 * zeta * v;
    v += half * (a - previous);
  });
}

std::unique_ptr<Integrator> make_velocity_verlet() { return std::make_unique<VelocityVerlet>(); }

}  // namespace shellfrag::sim
