// Gear's predictor-corrector for second-order equations with 5 values, in the
// form of Allen & Tildesley, "Computer Simulation of Liquids" (1987), section 3.2 and
// appendix E: values x, v, a, b = da/dt, c = d2a/dt2 are predicted by their Taylor series,
// the force is evaluated once at the predicted x and v, and with
// delta = (a_evaluated - a_predicted) dt^2 / 2 each scaled value r_n = x^(n) dt^n / n!
// is corrected by alpha_n delta, alpha = (19/120, 3/4, 1, 1/2, 1/12).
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

constexpr double kAlpha0 = 19.0 / 120.0, kAlpha1 = 3.0 / 4.0, kAlpha3 = 1.0 / 2.0, kAlpha4 = 1.0 / 12.0;

class GearIntegrator final : public Integrator {
 public:
  // The start values b0 = da/dt and c0 = d2a/dt2 by central differences of the acceleration
  // along the Taylor trajectory x(+-h), v(+-h), h = dt, evaluated without breaking:
  //   b0 = (a+ - a-) / 2h, c0 = (a+ - 2 a0 + a-) / h^2.
  // Starting with b = c = 0 instead leaves an O(dt^2) velocity offset (dt^2 b0 / 8 after the
  // first step) wherever b0 != 0 (every impact), and the scheme converges at order 2 only.
  // Two passes: the second puts the first pass's b, c into the Taylor points, so that
  // velocity-dependent forces (dashpots) see v(+-h) to O(h^3) and c0 is O(h^2) accurate too.
  void start(ShellModel& model, double dt) override {
    const std::vector<double> x0 = model.position, v0 = model.velocity;
    model.evaluate(/*break_springs=*/false);
    const std::vector<double> a0 = model.acceleration;
    const std::size_t count = a0.size();
    b_.assign(count, 0.0);
    c_.assign(count, 0.0);
    std::vector<double> plus(count), minus(count);
    const double h = dt, h2 = h * h / 2.0, h3 = h * h * h / 6.0;
    auto acceleration_at = [&](double sign, std::vector<double>& out) {
      for (std::size_t k = 0; k < count; ++k) {
        model.position[k] = x0[k] + sign * h * v0[k] + h2 * a0[k] + sign * h3 * b_[k];
        model.velocity[k] = v0[k] + sign * h * a0[k] + h2 * b_[k] + sign * h3 * c_[k];
      }
      model.evaluate(/*break_springs=*/false);
      out = model.acceleration;
    };
    for (int pass = 0; pass < 2; ++pass) {
      acceleration_at(1.0, plus);
      acceleration_at(-1.0, minus);
      for (std::size_t k = 0; k < count; ++k) {
        b_[k] = (plus[k] - minus[k]) / (2.0 * h);
        c_[k] = (plus[k] - 2.0 * a0[k] + minus[k]) / (h * h);
      }
    }
    model.position = x0;
    model.velocity = v0;
    model.evaluate();  // the initial state's evaluation proper (breaks, powers)
    a_ = model.acceleration;
  }
  bool step(ShellModel& model, double dt) override {
    const auto count = static_cast<std::int64_t>(model.position.size());
    double* __restrict x = model.position.data();
    double* __restrict v = model.velocity.data();
    double* __restrict a = a_.data();
    double* __restrict b = b_.data();
    double* __restrict c = c_.data();
    const double dt2 = dt * dt / 2.0, dt3 = dt * dt * dt / 6.0, dt4 = dt * dt * dt * dt / 24.0;
#pragma omp parallel for num_threads(model.threads()) schedule(static)
    for (std::int64_t k = 0; k < count; ++k) {  // predictor
      x[k] += dt * v[k] + dt2 * a[k] + dt3 * b[k] + dt4 * c[k];
      v[k] += dt * a[k] + dt2 * b[k] + dt3 * c[k];
      a[k] += dt * b[k] + dt2 * c[k];
      b[k] += dt * c[k];
    }
    model.evaluate();
    const double* __restrict evaluated = model.acceleration.data();
    const double cx = kAlpha0 * dt * dt / 2.0, cv = kAlpha1 * dt / 2.0, cb = kAlpha3 * 3.0 / dt,
                 cc = kAlpha4 * 12.0 / (dt * dt);
    double probe = 0.0;  // 0, or NaN when a corrected x or v is not finite (order-independent)
#pragma omp parallel for simd num_threads(model.threads()) schedule(static) reduction(+ : probe)
    for (std::int64_t k = 0; k < count; ++k) {  // corrector
      const double delta = evaluated[k] - a[k];
      x[k] += cx * delta;
      v[k] += cv * delta;
      a[k] = evaluated[k];  // alpha_2 = 1
      b[k] += cb * delta;
      c[k] += cc * delta;
      probe += 0.0 * x[k] + 0.0 * v[k];
    }
    return probe == 0.0;
  }

 private:
  std::vector<double> a_, b_, c_;  // corrected a, b, c per coordinate (3N)
};

}  // namespace

// The same predictor-corrector on x'' = -x - 2 zeta x' with dt = omega_dt (omega = 1): growth
// per step of the state norm after a transient.
double gear_oscillator_growth(double omega_dt, double zeta) {
  const double dt = omega_dt, dt2 = dt * dt / 2.0, dt3 = dt * dt * dt / 6.0, dt4 = dt * dt * dt * dt / 24.0;
  return step_growth(std::array<double, 5>{1.0, 0.37, -0.5, 0.2, 0.1}, 5, [&](std::array<double, 5>& s) {
    auto& [x, v, a, b, c] = s;
    x += dt * v + dt2 * a + dt3 * b + dt4 * c;
    v += dt * a + dt2 * b + dt3 * c;
    a += dt * b + dt2 * c;
    b += dt * c;
    const double delta = -x - 2.0 * zeta * v - a;
    x += kAlpha0 * dt * dt / 2.0 * delta;
    v += kAlpha1 * dt / 2.0 * delta;
    a += delta;
    b += kAlpha3 * 3.0 / dt * delta;
    c += kAlpha4 * 12.0 / (dt * dt) * delta;
  });
}

std::unique_ptr<Integrator> make_gear_integrator() { return std::make_unique<GearIntegrator>(); }

}  // namespace shellfrag::sim
