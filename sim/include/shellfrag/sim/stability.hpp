#pragma once
// The stability limit of explicit time stepping on the shell: dt < (omega dt)_max / omega_max
// with omega_max^2 the largest eigenvalue of M^-1 K (K: stiffness matrix of the springs,
// linearised at the rest state, K = sum_ij k_ij e_ij e_ij^T blocks, plus k g g^T of each bending
// hinge and angular corner, g its angle's gradient, where the scene has them). Those are
// linearised at rest too: a hinge or corner stiffens as its triangle is crushed (up to 16 times
// before the quarter-area rule drops it), which the energy monitor, not this bound, guards.
#include <cstdint>

namespace shellfrag::sim {

class ShellModel;

struct StabilityEstimate {
  // Upper bound from x^T K x = sum k (e.(x_i - x_j))^2 <= 2 sum k (|x_i|^2 + |x_j|^2):
  // omega_max^2 <= max_i 2 sum_j k_ij / m_i (a per-node Gershgorin-type bound; plus the block row
  // sums k |g_i| sum_c |g_c| of the hinges and corners on node i) [rad/s].
  double gershgorin_omega = 0.0;
  // Rayleigh quotient of a power iteration on M^-1/2 K M^-1/2 (a lower bound converging to
  // omega_max from below) [rad/s].
  double power_omega = 0.0;
  // With a plate (impact on a plate) both add max_i k_w,i / m_i to omega^2: the contact's
  // stiffness on the stiffest node, an upper bound of its share (Weyl's inequality).
  std::int64_t iterations = 0;
  // Largest damping rate of the dashpots: largest eigenvalue of M^-1 C (C: sum gamma e_ij
  // e_ij^T blocks for the spring dashpot, power iteration as for K; node damping: max
  // gamma / m_i); 0 without damping [1/s]. The accepted step takes it together with omega_max
  // as one mode a = -omega^2 x - delta v, zeta = delta / (2 omega_max): the worst pair, so on
  // the safe side (simulation.cpp, integrator.hpp damped_omega_dt_limit).
  double damping_rate = 0.0;
  [[nodiscard]] double damping_ratio() const { return power_omega > 0.0 ? damping_rate / (2.0 * power_omega) : 0.0; }
  // 2 / power_omega: the central-difference (Verlet) limit of this mesh [s].
  [[nodiscard]] double limit_dt() const { return 2.0 / power_omega; }
};

// Power iteration until the Rayleigh quotient changes by less than `tolerance` (relative)
// over 10 iterations (at least 200 iterations), at most `max_iterations`. Deterministic (fixed start vector).
StabilityEstimate estimate_stability(const ShellModel& model, double tolerance = 1e-7,
                                     std::int64_t max_iterations = 5000);

}  // namespace shellfrag::sim
