#include "shellfrag/sim/stability.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/sphere_points.hpp"

namespace shellfrag::sim {

StabilityEstimate estimate_stability(const ShellModel& model, double tolerance, std::int64_t max_iterations) {
  const auto n = static_cast<Eigen::Index>(model.node_count());
  const std::size_t e = model.spring_count();
  const std::size_t un = model.node_count();
  StabilityEstimate result;
  // Unit spring directions at rest, and the Gershgorin bound.
  Eigen::Matrix3Xd direction(3, static_cast<Eigen::Index>(e));
  std::vector<double> stiffness_sum(un, 0.0);
  for (std::size_t s = 0; s < e; ++s) {
    const auto i = static_cast<std::size_t>(model.spring_i[s]), j = static_cast<std::size_t>(model.spring_j[s]);
    Eigen::Vector3d d(model.position[3 * j] - model.position[3 * i],
                      model.position[3 * j + 1] - model.position[3 * i + 1],
                      model.position[3 * j + 2] - model.position[3 * i + 2]);
    direction.col(static_cast<Eigen::Index>(s)) = d.normalized();
    stiffness_sum[i] += model.stiffness[s];
    stiffness_sum[j] += model.stiffness[s];
  }
  // Bending hinges, linearised at rest: K_h = k_h g g^T with g = grad phi of the hinge's four
  // nodes (force_terms.hpp); the bound takes its block row sums, k_h |g_i| sum_c |g_c| on node i.
  std::vector<std::array<Eigen::Vector3d, 4>> hinge_gradient(model.hinges.size());
  std::vector<double> hinge_row(un, 0.0);
  for (std::size_t h = 0; h < model.hinges.size(); ++h) {
    const auto& hinge = model.hinges[h];
    std::array<std::array<double, 3>, 4> x{};
    for (std::size_t c = 0; c < 4; ++c) {
      const auto node = static_cast<std::size_t>(hinge.nodes[c]);
      x[c] = {model.position[3 * node], model.position[3 * node + 1], model.position[3 * node + 2]};
    }
    const auto dihedral = HingeBending::dihedral(x[0], x[1], x[2], x[3]);
    double norm_sum = 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
      hinge_gradient[h][c] = Eigen::Vector3d(dihedral.gradient[c][0], dihedral.gradient[c][1], dihedral.gradient[c][2]);
      norm_sum += hinge_gradient[h][c].norm();
    }
    for (std::size_t c = 0; c < 4; ++c) {
      hinge_row[static_cast<std::size_t>(hinge.nodes[c])] += hinge.stiffness * hinge_gradient[h][c].norm() * norm_sum;
    }
  }
  double bound = 0.0;
  for (std::size_t i = 0; i < un; ++i) {
    bound = std::max(bound, (2.0 * stiffness_sum[i] + hinge_row[i]) / model.mass[i]);
  }
  result.gershgorin_omega = std::sqrt(bound);
  // Power iteration on S = M^-1/2 K M^-1/2 (symmetric, same eigenvalues as M^-1 K).
  Eigen::VectorXd inv_sqrt_mass(n);
  for (Eigen::Index i = 0; i < n; ++i) inv_sqrt_mass[i] = 1.0 / std::sqrt(model.mass[static_cast<std::size_t>(i)]);
  Eigen::Matrix3Xd x(3, n), y(3, n);
  std::mt19937_64 engine(20050116);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) x(d, i) = unit_uniform(engine) - 0.5;
  }
  x /= x.norm();
  double lambda = 0.0, lambda_before = 0.0;
  for (std::int64_t it = 1; it <= max_iterations; ++it) {
    y.setZero();
    for (std::size_t s = 0; s < e; ++s) {
      const auto i = model.spring_i[s], j = model.spring_j[s];
      const Eigen::Vector3d u = direction.col(static_cast<Eigen::Index>(s));
      const double stretch = u.dot(x.col(j) * inv_sqrt_mass[j] - x.col(i) * inv_sqrt_mass[i]);
      const Eigen::Vector3d f = model.stiffness[s] * stretch * u;
      y.col(i) += f * inv_sqrt_mass[i];
      y.col(j) -= f * inv_sqrt_mass[j];
    }
    for (std::size_t h = 0; h < model.hinges.size(); ++h) {  // + K_h: k_h g (g . x)
      const auto& nodes = model.hinges[h].nodes;
      double along = 0.0;
      for (std::size_t c = 0; c < 4; ++c) along += hinge_gradient[h][c].dot(x.col(nodes[c])) * inv_sqrt_mass[nodes[c]];
      for (std::size_t c = 0; c < 4; ++c) {
        y.col(nodes[c]) -= model.hinges[h].stiffness * along * hinge_gradient[h][c] * inv_sqrt_mass[nodes[c]];
      }
    }
    y = -y;                            // S x = M^-1/2 K M^-1/2 x; the loop built -K
    lambda = x.cwiseProduct(y).sum();  // Rayleigh quotient (|x| = 1)
    result.iterations = it;
    if (it % 10 == 0 && it >= 200) {  // at least 200: a slow start must not look converged
      if (std::abs(lambda - lambda_before) <= tolerance * lambda) break;
      lambda_before = lambda;
    }
    const double norm = y.norm();
    if (!(norm > 0.0)) break;
    x = y / norm;
  }
  result.power_omega = std::sqrt(std::max(lambda, 0.0));
  // The plate adds k_w,i to node i's z-z entry of K where the node touches it: at most
  // max_i k_w,i / m_i to the largest eigenvalue (Weyl's inequality), which both bounds take.
  double plate_rate2 = 0.0;  // [1/s^2]
  for (std::size_t i = 0; i < model.plate_stiffness.size(); ++i)
    plate_rate2 = std::max(plate_rate2, model.plate_stiffness[i] / model.mass[i]);
  if (plate_rate2 > 0.0) {
    result.gershgorin_omega = std::sqrt(bound + plate_rate2);
    result.power_omega = std::sqrt(std::max(lambda, 0.0) + plate_rate2);
  }
  // The largest damping rate: power iteration on M^-1/2 C M^-1/2 (C = sum gamma e e^T blocks
  // for the spring dashpot; gamma I for node damping: max gamma / m_i).
  const ModelParameters& parameters = model.parameters();
  if (parameters.damping > 0.0 && parameters.damping_kind == DampingKind::node) {
    for (std::size_t i = 0; i < un; ++i)
      result.damping_rate = std::max(result.damping_rate, parameters.damping / model.mass[i]);
  } else if (parameters.damping > 0.0) {
    double rate = 0.0, rate_before = 0.0;
    for (std::int64_t it = 1; it <= max_iterations; ++it) {
      y.setZero();
      for (std::size_t s = 0; s < e; ++s) {
        const auto i = model.spring_i[s], j = model.spring_j[s];
        const Eigen::Vector3d u = direction.col(static_cast<Eigen::Index>(s));
        const double stretch = u.dot(x.col(j) * inv_sqrt_mass[j] - x.col(i) * inv_sqrt_mass[i]);
        const Eigen::Vector3d f = parameters.damping * stretch * u;
        y.col(i) -= f * inv_sqrt_mass[i];
        y.col(j) += f * inv_sqrt_mass[j];
      }
      rate = x.cwiseProduct(y).sum();
      if (it % 10 == 0 && it >= 200) {
        if (std::abs(rate - rate_before) <= tolerance * rate) break;
        rate_before = rate;
      }
      const double norm = y.norm();
      if (!(norm > 0.0)) break;
      x = y / norm;
    }
    result.damping_rate = std::max(rate, 0.0);
  }
  return result;
}

}  // namespace shellfrag::sim
