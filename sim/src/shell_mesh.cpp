#include "shellfrag/sim/shell_mesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::sim {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 scaled(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

// Signed area of the spherical triangle with unit vectors a, b, c (Van Oosterom & Strackee
// 1983): tan(E/2) = a.(b x c) / (1 + a.b + b.c + c.a); positive when a, b, c run
// counter-clockwise seen from outside.
double spherical_triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double triple = dot(a, cross(b, c));
  const double denominator = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
  return 2.0 * std::atan2(triple, denominator);
}

std::uint64_t spread_bits(std::uint64_t v) {  // 21 bits -> every third bit
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<std::uint64_t> morton_keys(std::span<const Vec3> points, double radius) {
  std::vector<std::uint64_t> keys(points.size());
  const double cells = static_cast<double>(1 << 21) - 1.0;
  for (std::size_t n = 0; n < points.size(); ++n) {
    std::uint64_t key = 0;
    for (int d = 0; d < 3; ++d) {
      const double u = std::clamp((points[n][d] / radius + 1.0) * 0.5, 0.0, 1.0);
      key |= spread_bits(static_cast<std::uint64_t>(u * cells)) << d;
    }
    keys[n] = key;
  }
  return keys;
}

ShellMesh build_shell_mesh(std::span<const Vec3> input, double radius) {
  const std::size_t n = input.size();
  if (n < 4) throw NumericalError("shell mesh: needs at least 4 points, got " + std::to_string(n));
  // Renumber along the Z-order curve (ties by index: deterministic).
  const auto keys = morton_keys(input, radius);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });

  ShellMesh mesh;
  mesh.radius = radius;
  mesh.positions.resize(n);
  for (std::size_t i = 0; i < n; ++i) mesh.positions[i] = input[order[i]];

  // Delaunay triangulation on the sphere = convex hull of the points.
  std::vector<Point> points;
  points.reserve(n);
  for (const auto& p : mesh.positions) points.emplace_back(p[0], p[1], p[2]);
  std::map<Point, std::int32_t> index_of;  // CGAL's hull vertices carry points, not indices
  for (std::size_t i = 0; i < n; ++i) index_of.emplace(points[i], static_cast<std::int32_t>(i));
  if (index_of.size() != n) throw NumericalError("shell mesh: duplicate points");
  Surface hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  if (hull.number_of_vertices() != n) {
    throw NumericalError("shell mesh: " + std::to_string(n - hull.number_of_vertices()) +
                         " points are not on the convex hull (not on the sphere?)");
  }
  for (const auto face : hull.faces()) {
    std::array<std::int32_t, 3> t{};
    int c = 0;
    for (const auto v : CGAL::vertices_around_face(hull.halfedge(face), hull)) t[c++] = index_of.at(hull.point(v));
    if (c != 3) throw NumericalError("shell mesh: hull face with " + std::to_string(c) + " vertices");
    // Rotate so that the smallest index comes first (keeps orientation): sorted triangles.
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
    mesh.triangles.push_back(t);
  }
  std::sort(mesh.triangles.begin(), mesh.triangles.end());
  if (mesh.triangles.size() != 2 * n - 4) throw NumericalError("shell mesh: hull is not a closed triangulation");

  // Voronoi vertices: circumcentre of each triangle projected on the sphere = the unit normal
  // of its plane (the circumcentre lies on the line through 0 along the plane's normal).
  const std::size_t f = mesh.triangles.size();
  std::vector<Vec3> voronoi(f);
  for (std::size_t t = 0; t < f; ++t) {
    const auto& [a, b, c] = mesh.triangles[t];
    const Vec3 normal = cross(sub(mesh.positions[b], mesh.positions[a]), sub(mesh.positions[c], mesh.positions[a]));
    const double length = norm(normal);
    if (!(length > 0.0) || dot(normal, mesh.positions[a]) <= 0.0) {
      throw NumericalError("shell mesh: degenerate or inward triangle " + std::to_string(t));
    }
    voronoi[t] = scaled(normal, 1.0 / length);  // unit vector
  }

  // Node areas: the Voronoi cell of a is bounded by the arcs o_t o_t' between the Voronoi
  // vertices of neighbouring triangles t, t' across each edge ab; that arc lies on the
  // bisector of a and b, which passes through the projected edge midpoint m_ab. So the cell
  // is the sum over its triangles t = (a, b, p) of the two spherical triangles
  // (a, m_ab, o_t) and (a, o_t, m_pa), with signs: for an obtuse triangle o_t lies outside
  // it and one part is negative. The cells tile the sphere exactly (sum 4 pi R^2).
  mesh.node_area.assign(n, 0.0);
  const double r2 = radius * radius;
  std::vector<Vec3> unit(n);
  for (std::size_t i = 0; i < n; ++i) unit[i] = scaled(mesh.positions[i], 1.0 / norm(mesh.positions[i]));
  auto midpoint = [&](std::int32_t a, std::int32_t b) {
    const Vec3 m{unit[a][0] + unit[b][0], unit[a][1] + unit[b][1], unit[a][2] + unit[b][2]};
    return scaled(m, 1.0 / norm(m));
  };
  for (std::size_t t = 0; t < f; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int c = 0; c < 3; ++c) {
      const std::int32_t a = tri[c], b = tri[(c + 1) % 3], p = tri[(c + 2) % 3];
      const Vec3 m_ab = midpoint(a, b), m_pa = midpoint(p, a);
      mesh.node_area[a] += r2 * (spherical_triangle_area(unit[a], m_ab, voronoi[t]) +
                                 spherical_triangle_area(unit[a], voronoi[t], m_pa));
    }
  }

  // Springs: each undirected edge once, with the two triangles beside it.
  std::map<std::pair<std::int32_t, std::int32_t>, std::array<std::size_t, 2>> edges;
  for (std::size_t t = 0; t < f; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int c = 0; c < 3; ++c) {
      const auto key = std::minmax(tri[c], tri[(c + 1) % 3]);
      auto [it, fresh] = edges.try_emplace({key.first, key.second}, std::array<std::size_t, 2>{t, f});
      if (!fresh) it->second[1] = t;
    }
  }
  if (edges.size() != 3 * n - 6) throw NumericalError("shell mesh: hull has the wrong number of edges");
  for (const auto& [edge, faces] : edges) {
    if (faces[1] == f) throw NumericalError("shell mesh: open edge");
    mesh.springs.push_back({edge.first, edge.second});
    mesh.rest_length.push_back(norm(sub(mesh.positions[edge.first], mesh.positions[edge.second])));
    mesh.dual_length.push_back(radius * norm(sub(voronoi[faces[0]], voronoi[faces[1]])));
  }
  return mesh;
}

}  // namespace shellfrag::sim
