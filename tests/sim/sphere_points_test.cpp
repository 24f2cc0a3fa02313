#include "shellfrag/sim/sphere_points.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace shellfrag::sim {
namespace {

TEST(UniformSpherePoints, AllOnTheSphere) {
  const double radius = 2.5;
  for (const auto& p : uniform_sphere_points(10'000, radius, 7)) {
    EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), radius, 1e-12 * radius);
  }
}

TEST(UniformSpherePoints, SameSeedSamePointsOtherSeedOtherPoints) {
  EXPECT_EQ(uniform_sphere_points(100, 1.0, 42), uniform_sphere_points(100, 1.0, 42));
  EXPECT_NE(uniform_sphere_points(100, 1.0, 42), uniform_sphere_points(100, 1.0, 43));
}

// Uniform on the sphere: each coordinate has mean 0 and variance R^2/3, and the points fall
// evenly into the 8 octants. Tolerances are 5 standard errors (false alarm ~ 1e-6 each).
TEST(UniformSpherePoints, MomentsAndOctantsMatchTheUniformDistribution) {
  const std::size_t n = 200'000;
  const auto points = uniform_sphere_points(n, 1.0, 2005);
  std::array<double, 3> mean{};
  std::array<double, 3> second{};
  std::array<std::size_t, 8> octant{};
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      mean[k] += p[k] / n;
      second[k] += p[k] * p[k] / n;
    }
    octant[(p[0] > 0) + 2 * (p[1] > 0) + 4 * (p[2] > 0)]++;
  }
  const double mean_error = std::sqrt(1.0 / 3.0 / n);
  // Var(x^2) for uniform on the unit sphere: E[x^4] - E[x^2]^2 = 1/5 - 1/9 = 4/45.
  const double second_error = std::sqrt(4.0 / 45.0 / n);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(mean[k], 0.0, 5 * mean_error) << "axis " << k;
    EXPECT_NEAR(second[k], 1.0 / 3.0, 5 * second_error) << "axis " << k;
  }
  const double expected = n / 8.0;
  const double count_error = std::sqrt(n * (1.0 / 8.0) * (7.0 / 8.0));
  for (const auto count : octant) EXPECT_NEAR(static_cast<double>(count), expected, 5 * count_error);
}

}  // namespace
}  // namespace shellfrag::sim
