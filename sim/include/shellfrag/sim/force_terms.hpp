#pragma once
// The force terms of the shell model (PRE 71, 016108, section "Simulations"), each a small
// value type with a pure evaluate. The loops over springs, triangles and nodes that apply
// them are written once, in shell_model.cpp; a scene composes only the terms it uses.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace shellfrag::sim {

// Three-vectors of the many-body terms below [m].
namespace vec3 {
using Vec = std::array<double, 3>;
inline Vec cross(const Vec& u, const Vec& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}
inline double dot(const Vec& u, const Vec& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
}  // namespace vec3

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

// Bending across an edge: a hinge of the two triangles (a, b, c) and (b, a, d) that share the
// edge ab, with the dihedral angle phi of the chain c-a-b-d (pi when flat, sign by the
// right-hand rule about b - a). Energy k_h (phi - phi0)^2 / 2 [J] about the rest angle phi0,
// force -k_h (phi - phi0) grad phi on each of the four nodes (they sum to zero, and so do their
// torques). k_h = 2 D L0^2 / (A1 + A2) [J] (shell_model.cpp): on a regular triangular net this
// is a plate of bending rigidity D with the net's own Poisson ratio 1/3. A uniform expansion
// keeps every angle, so the breathing mode feels nothing.
struct HingeBending {
  struct Dihedral {
    double angle = 0.0;                               // phi [rad], in (-pi, pi]
    std::array<std::array<double, 3>, 4> gradient{};  // d phi / d x of c, a, b, d [1/m]
    bool defined = false;                             // false where a triangle is degenerate
    std::array<double, 2> area2{};                    // (2 A)^2 of the triangles (c, a, b), (a, b, d) [m^4]
  };
  using Vec = vec3::Vec;
  [[nodiscard]] static Dihedral dihedral(const Vec& c, const Vec& a, const Vec& b, const Vec& d) {
    const Vec b1{a[0] - c[0], a[1] - c[1], a[2] - c[2]};
    const Vec b2{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const Vec b3{d[0] - b[0], d[1] - b[1], d[2] - b[2]};
    const Vec m = vec3::cross(b1, b2), n = vec3::cross(b2, b3);
    const double m2 = vec3::dot(m, m), n2 = vec3::dot(n, n), l2 = vec3::dot(b2, b2);
    Dihedral out;
    out.area2 = {m2, n2};
    // A triangle folded flat onto its edge has no normal: no angle, no force.
    if (!(m2 > 1e-24 * l2 * l2 && n2 > 1e-24 * l2 * l2)) return out;
    const double l = std::sqrt(l2);
    out.angle = std::atan2(l * vec3::dot(b1, n), vec3::dot(m, n));
    const double s1 = vec3::dot(b1, b2) / l2, s3 = vec3::dot(b3, b2) / l2;
    auto& [gc, ga, gb, gd] = out.gradient;
    for (int k = 0; k < 3; ++k) {
      gc[k] = -l / m2 * m[k];
      gd[k] = l / n2 * n[k];
      ga[k] = (-s1 - 1.0) * gc[k] + s3 * gd[k];
      gb[k] = (-s3 - 1.0) * gd[k] + s1 * gc[k];
    }
    out.defined = true;
    return out;
  }
  // phi - phi0 taken into (-pi, pi]: a hinge that folds through flat does not jump.
  [[nodiscard]] static double deviation(double angle, double rest) {
    double delta = angle - rest;
    if (delta > std::numbers::pi) delta -= 2.0 * std::numbers::pi;
    if (delta <= -std::numbers::pi) delta += 2.0 * std::numbers::pi;
    return delta;
  }
  [[nodiscard]] static double energy(double k, double delta) { return 0.5 * k * delta * delta; }
};

// Angular rigidity at a triangle's corner: the angle theta at node i between its springs to j
// and k, cos theta = u . v / (|u| |v|) with u = x_j - x_i, v = x_k - x_i; energy
// k_a (cos theta - cos theta0)^2 / (2 sin^2 theta0) [J], which is k_a (theta - theta0)^2 / 2 to
// second order about the rest angle and needs no inverse trigonometry (the angle pass is as
// cheap as the spring pass) nor any division by sin theta (no singular direction when the
// corner folds flat). Force -k_a (cos theta - cos theta0) / sin^2 theta0 grad cos theta with
// grad_j = (v/|v| - cos theta u/|u|) / |u|, grad_k likewise, grad_i = -(grad_j + grad_k). The
// in-plane bending of a beam net reduced to its corners: it keeps a diluted net rigid, and a
// uniform expansion keeps every angle. k_a = K_ij K_ik / (K_ij + K_ik) with K = 2 lambda k L^2
// of each arm, the two arms' rotational springs in series (lambda k L^2 for equal arms) [J]
// (shell_model.cpp).
struct CornerAngle {
  using Vec = vec3::Vec;
  struct Cosine {
    double cosine = 0.0;                              // cos theta
    std::array<std::array<double, 3>, 3> gradient{};  // d cos theta / d x of i, j, k [1/m]
    double cross2 = 0.0;                              // |u x v|^2 = (2 A)^2 of the triangle [m^4]
  };
  [[nodiscard]] static Cosine cosine(const Vec& i, const Vec& j, const Vec& k) {
    const Vec u{j[0] - i[0], j[1] - i[1], j[2] - i[2]};
    const Vec v{k[0] - i[0], k[1] - i[1], k[2] - i[2]};
    const double uu = vec3::dot(u, u), vv = vec3::dot(v, v), uv = vec3::dot(u, v);
    Cosine out;
    out.cross2 = std::max(0.0, uu * vv - uv * uv);  // Lagrange's identity
    if (!(uu > 0.0 && vv > 0.0)) return out;        // a spring of zero length: no angle
    const double inv = 1.0 / std::sqrt(uu * vv);
    out.cosine = uv * inv;
    const double cu = out.cosine / uu, cv = out.cosine / vv;
    auto& [gi, gj, gk] = out.gradient;
    for (int d = 0; d < 3; ++d) {
      gj[d] = v[d] * inv - cu * u[d];
      gk[d] = u[d] * inv - cv * v[d];
      gi[d] = -(gj[d] + gk[d]);
    }
    return out;
  }
  // k_a / sin^2 theta0 [J]: the coefficient of (cos theta - cos theta0)^2 / 2.
  [[nodiscard]] static double cosine_stiffness(double k, double rest_cosine) {
    return k / std::max(1e-12, 1.0 - rest_cosine * rest_cosine);
  }
  [[nodiscard]] static double energy(double cosine_stiffness, double cosine, double rest_cosine) {
    const double delta = cosine - rest_cosine;
    return 0.5 * cosine_stiffness * delta * delta;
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
