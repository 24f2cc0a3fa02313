#pragma once
// Seeded random points on a sphere: the nodes of the paper's shell mesh (PRE 71, 016108,
// section "Simulations": N points independent and uniform on the sphere of radius R).
#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace shellfrag::sim {

using Vec3 = std::array<double, 3>;  // Cartesian position [m]

// A uniform double in [0, 1) from the top 53 bits of one draw: the same on every platform
// (std::uniform_real_distribution's algorithm is not fixed by the standard).
double unit_uniform(std::mt19937_64& engine);

// N points independent and uniform on the sphere of radius `radius` [m] centred at 0.
// Uses z = uniform(-1, 1), phi = uniform(0, 2 pi) (Archimedes: uniform z gives uniform area)
// with draws from std::mt19937_64, whose sequence the C++ standard fixes: the same seed gives
// the same points with any compiler and standard library.
std::vector<Vec3> uniform_sphere_points(std::size_t count, double radius, std::uint64_t seed);

// A hard-core point process: random sequential addition of uniform points, each rejected
// when closer than `min_distance` [m] (chord) to one already placed, until `count` points
// exist. Random sequential addition jams at an area fraction of about 0.547 of disks of
// diameter min_distance, i.e. min_distance <~ 0.83 sqrt(4 pi R^2 / count); throws
// InputError when 200 * count draws do not give `count` points.
std::vector<Vec3> hard_core_sphere_points(std::size_t count, double radius, double min_distance, std::uint64_t seed);

}  // namespace shellfrag::sim
