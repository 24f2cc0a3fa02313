#include "shellfrag/sim/shell_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "shellfrag/sim/sphere_points.hpp"

namespace shellfrag::sim {
namespace {

double distance(const Vec3& a, const Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

class MeshInvariants : public ::testing::TestWithParam<std::size_t> {};

TEST_P(MeshInvariants, EulerCountsAreasOrientationAndSorting) {
  const std::size_t n = GetParam();
  const double radius = 1.7;
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(n, radius, 11), radius);
  ASSERT_EQ(mesh.positions.size(), n);
  EXPECT_EQ(mesh.triangles.size(), 2 * n - 4);
  EXPECT_EQ(mesh.springs.size(), 3 * n - 6);
  double area = 0.0;
  for (const double a : mesh.node_area) {
    EXPECT_GT(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, 4.0 * std::numbers::pi * radius * radius, 1e-9 * area);
  for (const auto& [a, b, c] : mesh.triangles) {  // (b - a) x (c - a) points outwards
    const Vec3 &pa = mesh.positions[a], &pb = mesh.positions[b], &pc = mesh.positions[c];
    const Vec3 u{pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]}, v{pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]};
    const Vec3 nrm{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    EXPECT_GT(nrm[0] * pa[0] + nrm[1] * pa[1] + nrm[2] * pa[2], 0.0);
  }
  std::set<std::pair<int, int>> unique;
  for (std::size_t s = 0; s < mesh.springs.size(); ++s) {
    const auto [i, j] = mesh.springs[s];
    EXPECT_LT(i, j);
    if (s > 0) {
      EXPECT_LT(mesh.springs[s - 1], mesh.springs[s]);
    }
    unique.insert({i, j});
    EXPECT_DOUBLE_EQ(mesh.rest_length[s], distance(mesh.positions[i], mesh.positions[j]));
    EXPECT_GT(mesh.dual_length[s], 0.0);
  }
  EXPECT_EQ(unique.size(), mesh.springs.size());
}

INSTANTIATE_TEST_SUITE_P(Sizes, MeshInvariants, ::testing::Values(std::size_t{20}, std::size_t{50}, std::size_t{1500}));

// Planar reading of a Voronoi cell: A_i ~ sum_j L_ij w_ij / 4, so sum_springs L w ~ 2 * 4 pi R^2
// (each spring's rhombus L w / 2 is shared by its two nodes). On the sphere this holds up to
// curvature corrections of order the mesh spacing squared over R^2.
TEST(ShellMesh, SpringRhombiCoverTwiceTheSphere) {
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(4000, 1.0, 5), 1.0);
  double sum = 0.0;
  for (std::size_t s = 0; s < mesh.springs.size(); ++s) sum += mesh.rest_length[s] * mesh.dual_length[s];
  EXPECT_NEAR(sum / (8.0 * std::numbers::pi), 1.0, 2e-3);
}

// A regular octahedron: six equal cells of area 4 pi / 6; each dual edge joins the normals of
// two adjacent faces, e.g. (1,1,1)/sqrt3 and (1,1,-1)/sqrt3: chord 2/sqrt3; springs sqrt2.
TEST(ShellMesh, OctahedronHasSixEqualCells) {
  const std::vector<Vec3> points{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const ShellMesh mesh = build_shell_mesh(points, 1.0);
  for (const double a : mesh.node_area) EXPECT_NEAR(a, 4.0 * std::numbers::pi / 6.0, 1e-12);
  for (const double w : mesh.dual_length) EXPECT_NEAR(w, 2.0 / std::sqrt(3.0), 1e-12);
  for (const double l : mesh.rest_length) EXPECT_NEAR(l, std::sqrt(2.0), 1e-15);
}

TEST(HardCorePoints, RespectTheMinimumDistanceAndAreSeeded) {
  const double spacing = std::sqrt(4.0 * std::numbers::pi / 800.0);
  const auto points = hard_core_sphere_points(800, 1.0, 0.6 * spacing, 3);
  ASSERT_EQ(points.size(), 800u);
  double closest = 10.0;
  for (std::size_t a = 0; a < points.size(); ++a) {
    for (std::size_t b = a + 1; b < points.size(); ++b) closest = std::min(closest, distance(points[a], points[b]));
  }
  EXPECT_GE(closest, 0.6 * spacing);
  EXPECT_EQ(points, hard_core_sphere_points(800, 1.0, 0.6 * spacing, 3));
  const auto uniform = uniform_sphere_points(800, 1.0, 3);
  double uniform_closest = 10.0;
  for (std::size_t a = 0; a < uniform.size(); ++a) {
    for (std::size_t b = a + 1; b < uniform.size(); ++b)
      uniform_closest = std::min(uniform_closest, distance(uniform[a], uniform[b]));
  }
  EXPECT_LT(uniform_closest, 0.6 * spacing);  // independent points come much closer
  EXPECT_THROW(hard_core_sphere_points(800, 1.0, 1.5 * spacing, 3), std::exception);
}

}  // namespace
}  // namespace shellfrag::sim
