#include "shellfrag/sim/stability.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/sphere_points.hpp"

namespace shellfrag::sim {
namespace {

// A many-node term linearised at rest: it adds k g g^T to K, with g the gradient of its angle
// over its nodes (a bending hinge: 4 nodes, k_h and grad phi; an angular corner: 3 nodes,
// k_a / sin^2 theta0 and grad cos theta).
struct RankOne {
  std::array<std::int32_t, 4> nodes{};
  std::size_t count = 0;
  std::array<Eigen::Vector3d, 4> gradient{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero()};
  double stiffness = 0.0;
};

// K at the rest state: the springs' unit directions and per-node stiffness sums, and the
// hinges' and corners' rank-one terms.
struct RestStiffness {
  Eigen::Matrix3Xd direction;         // unit vector from spring_i to spring_j, one column per spring
  std::vector<double> stiffness_sum;  // sum_j k_ij on node i [N/m]
  std::vector<RankOne> rank_one;
};

RestStiffness linearise_at_rest(const ShellModel& model) {
  const std::size_t e = model.spring_count();
  RestStiffness k;
  k.direction.resize(3, static_cast<Eigen::Index>(e));
  k.stiffness_sum.assign(model.node_count(), 0.0);
  for (std::size_t s = 0; s < e; ++s) {
    const auto i = static_cast<std::size_t>(model.spring_i[s]), j = static_cast<std::size_t>(model.spring_j[s]);
    Eigen::Vector3d d(model.position[3 * j] - model.position[3 * i],
                      model.position[3 * j + 1] - model.position[3 * i + 1],
                      model.position[3 * j + 2] - model.position[3 * i + 2]);
    k.direction.col(static_cast<Eigen::Index>(s)) = d.normalized();
    k.stiffness_sum[i] += model.stiffness[s];
    k.stiffness_sum[j] += model.stiffness[s];
  }
  const auto add = [&](const auto& nodes, const auto& gradient, double stiffness) {
    RankOne term;
    term.count = nodes.size();
    term.stiffness = stiffness;
    for (std::size_t c = 0; c < nodes.size(); ++c) {
      term.nodes[c] = nodes[c];
      term.gradient[c] = Eigen::Vector3d(gradient[c][0], gradient[c][1], gradient[c][2]);
    }
    k.rank_one.push_back(term);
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
  return k;
}

// The Gershgorin-type bound of omega_max^2: max_i (2 sum_j k_ij + the rank-one terms' block row
// sums k |g_i| sum_c |g_c|) / m_i [1/s^2].
double gershgorin_bound(const ShellModel& model, const RestStiffness& k) {
  const std::size_t un = model.node_count();
  std::vector<double> rank_one_row(un, 0.0);
  for (const RankOne& term : k.rank_one) {
    double norm_sum = 0.0;
    for (std::size_t c = 0; c < term.count; ++c) norm_sum += term.gradient[c].norm();
    for (std::size_t c = 0; c < term.count; ++c) {
      rank_one_row[static_cast<std::size_t>(term.nodes[c])] += term.stiffness * term.gradient[c].norm() * norm_sum;
    }
  }
  double bound = 0.0;
  for (std::size_t i = 0; i < un; ++i) {
    bound = std::max(bound, (2.0 * k.stiffness_sum[i] + rank_one_row[i]) / model.mass[i]);
  }
  return bound;
}

// Power iteration x <- S x / |S x| from x (|x| = 1; x ends at the last iterate), with
// apply(x, y) setting y = S x: the Rayleigh quotient x . S x once it changes by at most
// `tolerance` (relative) over 10 iterations, from 200 on, at most max_iterations.
template <class Apply>
double largest_eigenvalue(Apply&& apply, Eigen::Matrix3Xd& x, double tolerance, std::int64_t max_iterations,
                          std::int64_t& iterations) {
  Eigen::Matrix3Xd y(3, x.cols());
  double lambda = 0.0, lambda_before = 0.0;
  for (std::int64_t it = 1; it <= max_iterations; ++it) {
    apply(x, y);
    lambda = x.cwiseProduct(y).sum();  // Rayleigh quotient (|x| = 1)
    iterations = it;
    if (it % 10 == 0 && it >= 200) {  // at least 200: a slow start must not look converged
      if (std::abs(lambda - lambda_before) <= tolerance * lambda) break;
      lambda_before = lambda;
    }
    const double norm = y.norm();
    if (!(norm > 0.0)) break;
    x = y / norm;
  }
  return lambda;
}

}  // namespace

StabilityEstimate estimate_stability(const ShellModel& model, double tolerance, std::int64_t max_iterations) {
  const auto n = static_cast<Eigen::Index>(model.node_count());
  const std::size_t e = model.spring_count();
  const RestStiffness k = linearise_at_rest(model);
  StabilityEstimate result;
  const double bound = gershgorin_bound(model, k);
  result.gershgorin_omega = std::sqrt(bound);

  // Power iteration on S = M^-1/2 K M^-1/2 (symmetric, same eigenvalues as M^-1 K).
  Eigen::VectorXd inv_sqrt_mass(n);
  for (Eigen::Index i = 0; i < n; ++i) inv_sqrt_mass[i] = 1.0 / std::sqrt(model.mass[static_cast<std::size_t>(i)]);
  Eigen::Matrix3Xd x(3, n);
  std::mt19937_64 engine(20050116);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) x(d, i) = unit_uniform(engine) - 0.5;
  }
  x /= x.norm();
  // y = -M^-1/2 C_or_K M^-1/2 x over the springs, with the coefficient `per_spring(s)`.
  const auto springs = [&](const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& y, const auto& per_spring, double sign) {
    for (std::size_t s = 0; s < e; ++s) {
      const auto i = model.spring_i[s], j = model.spring_j[s];
      const Eigen::Vector3d u = k.direction.col(static_cast<Eigen::Index>(s));
      const double stretch = u.dot(v.col(j) * inv_sqrt_mass[j] - v.col(i) * inv_sqrt_mass[i]);
      const Eigen::Vector3d f = per_spring(s) * stretch * u;
      y.col(i) += sign * f * inv_sqrt_mass[i];
      y.col(j) -= sign * f * inv_sqrt_mass[j];
    }
  };
  const auto stiffness_operator = [&](const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& y) {
    y.setZero();
    springs(
        v, y, [&](std::size_t s) { return model.stiffness[s]; }, 1.0);
    for (const RankOne& term : k.rank_one) {  // + k g (g . x)
      double along = 0.0;
      for (std::size_t c = 0; c < term.count; ++c) {
        along += term.gradient[c].dot(v.col(term.nodes[c])) * inv_sqrt_mass[term.nodes[c]];
      }
      for (std::size_t c = 0; c < term.count; ++c) {
        y.col(term.nodes[c]) -= term.stiffness * along * term.gradient[c] * inv_sqrt_mass[term.nodes[c]];
      }
    }
    y = -y;  // S x = M^-1/2 K M^-1/2 x; the loop built -K
  };
  const double lambda = largest_eigenvalue(stiffness_operator, x, tolerance, max_iterations, result.iterations);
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
  // for the spring dashpot, from where the stiffness iteration ended; gamma I for node
  // damping: max gamma / m_i).
  const ModelParameters& parameters = model.parameters();
  if (model.damping_term() == DampingTerm::node) {
    for (std::size_t i = 0; i < model.node_count(); ++i)
      result.damping_rate = std::max(result.damping_rate, parameters.damping / model.mass[i]);
  } else if (model.damping_term() == DampingTerm::spring_dashpot) {
    const auto damping_operator = [&](const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& y) {
      y.setZero();
      springs(
          v, y, [&](std::size_t) { return parameters.damping; }, -1.0);
    };
    std::int64_t damping_iterations = 0;
    const double rate = largest_eigenvalue(damping_operator, x, tolerance, max_iterations, damping_iterations);
    result.damping_rate = std::max(rate, 0.0);
  }
  return result;
}

}  // namespace shellfrag::sim
