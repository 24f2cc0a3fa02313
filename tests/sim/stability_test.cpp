#include "shellfrag/sim/stability.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/sphere_points.hpp"

namespace shellfrag::sim {
namespace {

// omega_max^2 = largest eigenvalue of M^-1 K, from a dense eigen-solve of the symmetric
// M^-1/2 K M^-1/2 on a small mesh: the power iteration must find it, the bound must cover it.
TEST(Stability, PowerIterationFindsTheLargestEigenvalueAndTheBoundCoversIt) {
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(80, 1.0, 4), 1.0);
  const ShellModel model(mesh, ModelParameters{});
  const auto n = static_cast<Eigen::Index>(model.node_count());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (std::size_t s = 0; s < model.spring_count(); ++s) {
    const auto i = model.spring_i[s], j = model.spring_j[s];
    Eigen::Vector3d e(model.position[3 * j] - model.position[3 * i],
                      model.position[3 * j + 1] - model.position[3 * i + 1],
                      model.position[3 * j + 2] - model.position[3 * i + 2]);
    e.normalize();
    const Eigen::Matrix3d block = model.stiffness[s] * e * e.transpose();
    k.block<3, 3>(3 * i, 3 * i) += block;
    k.block<3, 3>(3 * j, 3 * j) += block;
    k.block<3, 3>(3 * i, 3 * j) -= block;
    k.block<3, 3>(3 * j, 3 * i) -= block;
  }
  Eigen::VectorXd scale(3 * n);
  for (Eigen::Index a = 0; a < 3 * n; ++a) scale[a] = 1.0 / std::sqrt(model.mass[static_cast<std::size_t>(a / 3)]);
  const Eigen::MatrixXd s = scale.asDiagonal() * k * scale.asDiagonal();
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s).eigenvalues().maxCoeff();
  const StabilityEstimate estimate = estimate_stability(model);
  EXPECT_NEAR(estimate.power_omega, std::sqrt(lambda_max), 1e-4 * std::sqrt(lambda_max));
  EXPECT_GE(estimate.gershgorin_omega, std::sqrt(lambda_max));
  EXPECT_DOUBLE_EQ(estimate.limit_dt(), 2.0 / estimate.power_omega);
}

}  // namespace
}  // namespace shellfrag::sim
