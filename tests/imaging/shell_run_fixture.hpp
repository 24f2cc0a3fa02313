#pragma once
// A hand-made run file for the render-scan tests: an icosphere (icosahedron subdivided
// `levels` times, nodes on the unit sphere scaled to `radius`) with fragments assigned by a
// rule, written with the datasets render-scan reads (README "Run file layout"). Lets the
// imaging tests run without the simulator (imaging/ does not link sim/).
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "shellfrag/io/h5.hpp"

namespace shellfrag::testing {

struct Icosphere {
  std::vector<std::array<double, 3>> nodes;  // unit vectors
  std::vector<std::array<std::int64_t, 3>> triangles;
};

inline Icosphere icosphere(int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  Icosphere s;
  for (const auto& v : std::vector<std::array<double, 3>>{{-1, t, 0},
                                                          {1, t, 0},
                                                          {-1, -t, 0},
                                                          {1, -t, 0},
                                                          {0, -1, t},
                                                          {0, 1, t},
                                                          {0, -1, -t},
                                                          {0, 1, -t},
                                                          {t, 0, -1},
                                                          {t, 0, 1},
                                                          {-t, 0, -1},
                                                          {-t, 0, 1}}) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    s.nodes.push_back({v[0] / n, v[1] / n, v[2] / n});
  }
  s.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> mid;
    const auto midpoint = [&](std::int64_t a, std::int64_t b) {
      const auto key = std::minmax(a, b);
      if (const auto it = mid.find(key); it != mid.end()) return it->second;
      const auto& p = s.nodes[static_cast<std::size_t>(a)];
      const auto& q = s.nodes[static_cast<std::size_t>(b)];
      std::array<double, 3> m{p[0] + q[0], p[1] + q[1], p[2] + q[2]};
      const double n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      s.nodes.push_back({m[0] / n, m[1] / n, m[2] / n});
      return mid[key] = static_cast<std::int64_t>(s.nodes.size() - 1);
    };
    std::vector<std::array<std::int64_t, 3>> next;
    for (const auto& [a, b, c] : s.triangles) {
      const auto ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.triangles = std::move(next);
  }
  // Counter-clockwise seen from outside: the normal points away from the centre.
  for (auto& tri : s.triangles) {
    const auto& a = s.nodes[static_cast<std::size_t>(tri[0])];
    const auto& b = s.nodes[static_cast<std::size_t>(tri[1])];
    const auto& c = s.nodes[static_cast<std::size_t>(tri[2])];
    const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    if (n[0] * a[0] + n[1] * a[1] + n[2] * a[2] < 0) std::swap(tri[1], tri[2]);
  }
  return s;
}

// Writes the run file. `fragment_of(node direction)` gives each node's fragment id; node areas
// are 4 pi R^2 / N (equal shares: only sums are checked against them), mass = area * 0.065 kg/m^2.
inline void write_icosphere_run(const std::filesystem::path& path, int levels, double radius,
                                const std::function<std::int64_t(const std::array<double, 3>&)>& fragment_of) {
  const Icosphere s = icosphere(levels);
  const std::size_t n = s.nodes.size();
  std::vector<double> pos, area(n, 4 * std::numbers::pi * radius * radius / static_cast<double>(n)), mass(n);
  std::vector<std::int64_t> frag, tri;
  for (std::size_t i = 0; i < n; ++i) {
    for (const double c : s.nodes[i]) pos.push_back(c * radius);
    frag.push_back(fragment_of(s.nodes[i]));
    mass[i] = area[i] * 0.065;
  }
  for (const auto& t : s.triangles) tri.insert(tri.end(), t.begin(), t.end());
  h5::File f = h5::File::create(path);
  f.set_attribute("written_by", std::string_view("icosphere fixture"));
  h5::Group shell = f.create_group("particles/shell");
  shell.write("initial_position", std::span<const double>(pos), {n, 3});
  shell.write("fragment", std::span<const std::int64_t>(frag));
  shell.write("area", std::span<const double>(area));
  shell.write("mass", std::span<const double>(mass));
  h5::Group conn = f.create_group("connectivity");
  conn.write("triangles", std::span<const std::int64_t>(tri), {s.triangles.size(), 3});
  h5::Group parameters = f.create_group("parameters");
  parameters.set_attribute("seed", std::int64_t{7});
  f.close();
}

// Octants (sign of x, y, z) as fragments 0..7, except nodes with z > z_single, each its own.
inline std::function<std::int64_t(const std::array<double, 3>&)> octants_with_singles(double z_single) {
  auto next = std::make_shared<std::int64_t>(8);
  return [next, z_single](const std::array<double, 3>& u) -> std::int64_t {
    if (u[2] > z_single) return (*next)++;
    return (u[0] > 1e-12 ? 1 : 0) + (u[1] > 1e-12 ? 2 : 0) + (u[2] > 1e-12 ? 4 : 0);
  };
}

}  // namespace shellfrag::testing
