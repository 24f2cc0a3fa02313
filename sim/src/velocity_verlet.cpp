// Velocity Verlet (Swope et al. 1982): v += a dt/2; x += v dt; a = F(x, v)/m; v += a dt/2.
// Velocity-dependent forces (dashpots) see the half-step velocity v(t + dt/2).
#include <cstdint>
#include <memory>

#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/shell_model.hpp"

namespace shellfrag::sim {
namespace {

class VelocityVerlet final : public Integrator {
 public:
  void start(ShellModel& model, double) override { model.evaluate(); }
  bool step(ShellModel& model, double dt) override {
    const auto count = static_cast<std::int64_t>(model.position.size());
    double* __restrict x = model.position.data();
    double* __restrict v = model.velocity.data();
    const double* __restrict a = model.acceleration.data();
    const double half = 0.5 * dt;
    double probe = 0.0;  // 0, or NaN when a new x or v is not finite (order-independent)
#pragma omp parallel for simd num_threads(model.threads()) schedule(static) reduction(+ : probe)
    for (std::int64_t k = 0; k < count; ++k) {
      v[k] += half * a[k];
      x[k] += dt * v[k];
      probe += 0.0 * x[k];
    }
    model.evaluate();
#pragma omp parallel for simd num_threads(model.threads()) schedule(static) reduction(+ : probe)
    for (std::int64_t k = 0; k < count; ++k) {
      v[k] += half * a[k];
      probe += 0.0 * v[k];
    }
    return probe == 0.0;
  }
};

}  // namespace

std::unique_ptr<Integrator> make_velocity_verlet() { return std::make_unique<VelocityVerlet>(); }

}  // namespace shellfrag::sim
