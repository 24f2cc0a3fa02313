#pragma once
// The paper's shell mesh (PRE 71, 016108, section "Simulations"): a Delaunay triangulation of
// points on a sphere (their convex hull) and its spherical Voronoi dual, which gives every
// node its area (mass = rho th A_i) and every spring its dual edge length (stiffness
// k = Y th w / L). Only shell_mesh.cpp sees CGAL.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "shellfrag/sim/sphere_points.hpp"

namespace shellfrag::sim {

struct ShellMesh {
  double radius = 0.0;                                 // R [m]
  std::vector<Vec3> positions;                         // N nodes on the sphere [m], renumbered along a
                                                       // space-filling curve (neighbours close in memory)
  std::vector<std::array<std::int32_t, 3>> triangles;  // 2N-4, counter-clockwise seen from
                                                       // outside: (b-a)x(c-a) points outwards
  std::vector<std::array<std::int32_t, 2>> springs;    // 3N-6 Delaunay edges, i < j, sorted
  std::vector<double> node_area;                       // A_i: spherical Voronoi cell area [m^2], sum 4 pi R^2
  std::vector<double> rest_length;                     // L_ij: chord |x_i - x_j| [m], per spring
  std::vector<double> dual_length;                     // w_ij: chord between the two Voronoi vertices
                                                       // (circumcentres of the adjacent triangles
                                                       // projected on the sphere) [m], per spring
};

// Builds the mesh of `points` (each at distance `radius` from 0, at least 4, not coplanar).
// Throws NumericalError if the hull is not a closed sphere-like triangulation (duplicate
// points, points not in convex position).
ShellMesh build_shell_mesh(std::span<const Vec3> points, double radius);

// Z-order (Morton) index of each point's cell in a 2^k grid over the bounding cube [-r, r]^3:
// sorting by it puts points that are close in space close in memory.
std::vector<std::uint64_t> morton_keys(std::span<const Vec3> points, double radius);

}  // namespace shellfrag::sim
