#pragma once
// The force terms of the shell model (PRE 71, 016108, section "Simulations"), each a small
// value type with a pure evaluate. The loops over springs, triangles and nodes that apply
// them are written once, in shell_model.cpp; a scene composes only the terms it uses.
#include <array>
#include <cmath>

namespace shellfrag::sim {

// Linear elastic spring (the paper's beam reduced to its axial part):
// tension T = k (L - L0) [N], energy k (L - L0)^2 / 2 [J], strain (L - L0) / L0.
struct LinearSpring {
  [[nodiscard]] static double tension(double k, double rest, double length) { return k * (length - rest); }
  [[nodiscard]] static double energy(double k, double rest, double length) {
    const double stretch = length - rest;
    return 0.5 * k * stretch * stretch;
  }
};

// Dashpot along an intact spring: tension gamma * dL/dt [N] with dL/dt = (v_j - v_i) . e_ij
// the rate of elongation; dissipated power gamma (dL/dt)^2 [W]. Damps relative motion only,
// so the free flight of a fragment is not damped (README, "Reproducing the paper": the damping law).
struct SpringDashpot {
  double gamma = 0.0;  // [kg/s]
  [[nodiscard]] double tension(double elongation_rate) const { return gamma * elongation_rate; }
  [[nodiscard]] double power(double elongation_rate) const { return gamma * elongation_rate * elongation_rate; }
};
// The absent dashpot: nothing stored, nothing computed (the loop is compiled without it).
struct NoDashpot {
  [[nodiscard]] static constexpr double tension(double) { return 0.0; }
  [[nodiscard]] static constexpr double power(double) { return 0.0; }
};

// Node damping F_i = -gamma v_i [N] (option), dissipated power gamma |v_i|^2 [W].
struct NodeDamping {
  double gamma = 0.0;  // [kg/s]
  [[nodiscard]] double force(double velocity) const { return -gamma * velocity; }
};

// A rigid, frictionless plate z = height below the shell (impact on a plate, scene.hpp):
// a node that sinks below it by d = height - z > 0 is pushed up by F_z = k_w d [N] and stores
// k_w d^2 / 2 [J] (a penalty contact: elastic, so the plate takes no energy for good; k_w per
// node, shell_model.hpp). Above the plate nothing acts.
struct PlateContact {
  double height = 0.0;  // [m]
  [[nodiscard]] double depth(double z) const { return height > z ? height - z : 0.0; }
  [[nodiscard]] double force(double k, double z) const { return k * depth(z); }
  [[nodiscard]] double energy(double k, double z) const {
    const double d = depth(z);
    return 0.5 * k * d * d;
  }
};

// Internal pressure on a triangle (a, b, c), counter-clockwise seen from outside:
// F = P0 A n with the current area A and outward normal n, i.e. P0 (b - a) x (c - a) / 2,
// shared equally by the three nodes: each gets P0 (b - a) x (c - a) / 6 [N]. A triangle over
// a crack carries none (scene.hpp, Venting: at its first broken edge, or once its area exceeds
// (1 + 2 eps_c)^2 its rest area); the pressure pass decides which.
struct TrianglePressure {
  double pressure = 0.0;  // P0 [Pa]
  [[nodiscard]] std::array<double, 3> force_per_node(const std::array<double, 3>& ab,
                                                     const std::array<double, 3>& ac) const {
    const double s = pressure / 6.0;
    return {s * (ab[1] * ac[2] - ab[2] * ac[1]), s * (ab[2] * ac[0] - ab[0] * ac[2]),
            s * (ab[0] * ac[1] - ab[1] * ac[0])};
  }
};

}  // namespace shellfrag::sim
