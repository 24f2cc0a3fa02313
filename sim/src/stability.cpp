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
  // The many-node terms, linearised at rest: each adds k g g^T, with g the gradient of its
  // angle over its nodes (a bending hinge: 4 nodes, k_h and grad phi; an angular corner: 3 nodes,
  // k_a / sin^2 theta0 and grad cos theta). The
  // bound takes their block row sums, k |g_i| sum_c |g_c| on node i.
  struct RankOne {
    std::array<std::int32_t, 4> nodes{};
    std::size_t count = 0;
    std::array<Eigen::Vector3d, 4> gradient{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero()};
    double stiffness = 0.0;
  };
  std::vector<RankOne> rank_one;
  const auto add = [&](const auto& nodes, const auto& gradient, double k) {
    RankOne term;
    term.count = nodes.size();
    term.stiffness = k;
    for (std::size_t c = 0; c < nodes.size(); ++c) {
      term.nodes[c] = nodes[c];
      term.gradient[c] = Eigen::Vector3d(gradient[c][0], gradient[c][1], gradient[c][2]);
    }
    rank_one.push_back(term);
  };
  const auto at = [&model](std::int32_t node) { return model.node_position(node); };
  for (const auto& hinge : model.hinges) {
    const auto& n = hinge.nodes;
    add(n, HingeBending::dihedral(at(n[0]), at(n[1]), at(n[2]), at(n[3])).gradient, hinge.stiffness);
  }
  for (const auto& corner : model.corners) {
    const auto& n = corner.nodes;
    add(n, CornerAngle::cosine(at(n[0]), at(n[1]), at(n[2])).gradient, corner.cosine_stiffness);
  }
  std::vector<double> rank_one_row(un, 0.0);
  for (const RankOne& term : rank_one) {
    double norm_sum = 0.0;
    for (std::size_t c = 0; c < term.count; ++c) norm_sum += term.gradient[c].norm();
    for (std::size_t c = 0; c < term.count; ++c) {
      rank_one_row[static_cast<std::size_t>(term.nodes[c])] += term.stiffness * term.gradient[c].norm() * norm_sum;
    }
  }
  double bound = 0.0;
  for (std::size_t i = 0; i < un; ++i) {
    bound = std::max(bound, (2.0 * stiffness_sum[i] + rank_one_row[i]) / model.mass[i]);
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
    for (const RankOne& term : rank_one) {  // + k g (g . x)
      double along = 0.0;
      for (std::size_t c = 0; c < term.count; ++c) {
        along += term.gradient[c].dot(x.col(term.nodes[c])) * inv_sqrt_mass[term.nodes[c]];
      }
      for (std::size_t c = 0; c < term.count; ++c) {
        y.col(term.nodes[c]) -= term.stiffness * along * term.gradient[c] * inv_sqrt_mass[term.nodes[c]];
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
