#include "shellfrag/sim/sphere_points.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <unordered_map>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::sim {

double unit_uniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

namespace {

Vec3 draw(std::mt19937_64& engine, double radius) {
  const double z = 2.0 * unit_uniform(engine) - 1.0;
  const double phi = 2.0 * std::numbers::pi * unit_uniform(engine);
  const double r_xy = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {radius * r_xy * std::cos(phi), radius * r_xy * std::sin(phi), radius * z};
}

}  // namespace

std::vector<Vec3> uniform_sphere_points(std::size_t count, double radius, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<Vec3> points(count);
  for (auto& p : points) p = draw(engine, radius);
  return points;
}

std::vector<Vec3> hard_core_sphere_points(std::size_t count, double radius, double min_distance, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<Vec3> points;
  points.reserve(count);
  // Cubic cells of side >= min_distance: a conflict can only be in the 27 cells around.
  const double cell = std::max(min_distance, 2.0 * radius / 1024.0);
  auto cell_of = [&](double c) { return static_cast<std::int64_t>(std::floor((c + radius) / cell)); };
  auto key = [](std::int64_t a, std::int64_t b, std::int64_t c) { return (a * 2048 + b) * 2048 + c; };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  const double d2 = min_distance * min_distance;
  for (std::size_t tries = 0; points.size() < count; ++tries) {
    if (tries >= 200 * count) {
      throw InputError("hard-core points: only " + std::to_string(points.size()) + " of " + std::to_string(count) +
                       " fit at minimum distance " + shortest_decimal(min_distance) + " m on radius " +
                       shortest_decimal(radius) + " m (lower mesh.min_distance)");
    }
    const Vec3 p = draw(engine, radius);
    const std::int64_t cx = cell_of(p[0]), cy = cell_of(p[1]), cz = cell_of(p[2]);
    bool free = true;
    for (std::int64_t a = cx - 1; a <= cx + 1 && free; ++a) {
      for (std::int64_t b = cy - 1; b <= cy + 1 && free; ++b) {
        for (std::int64_t c = cz - 1; c <= cz + 1 && free; ++c) {
          const auto it = grid.find(key(a, b, c));
          if (it == grid.end()) continue;
          for (const std::size_t q : it->second) {
            const Vec3& o = points[q];
            const double dx = p[0] - o[0], dy = p[1] - o[1], dz = p[2] - o[2];
            if (dx * dx + dy * dy + dz * dz < d2) {
              free = false;
              break;
            }
          }
        }
      }
    }
    if (!free) continue;
    grid[key(cx, cy, cz)].push_back(points.size());
    points.push_back(p);
  }
  return points;
}

}  // namespace shellfrag::sim
