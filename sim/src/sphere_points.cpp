#include "shellfrag/sim/sphere_points.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace shellfrag::sim {
namespace {

// Uniform in [0, 1) from the top 53 bits; std::uniform_real_distribution is not specified
// exactly by the standard, so it could differ between library implementations.
double unit_uniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<Vec3> uniform_sphere_points(std::size_t count, double radius, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<Vec3> points(count);
  for (auto& p : points) {
    const double z = 2.0 * unit_uniform(engine) - 1.0;
    const double phi = 2.0 * std::numbers::pi * unit_uniform(engine);
    const double r_xy = std::sqrt(std::max(0.0, 1.0 - z * z));
    p = {radius * r_xy * std::cos(phi), radius * r_xy * std::sin(phi), radius * z};
  }
  return points;
}

}  // namespace shellfrag::sim
