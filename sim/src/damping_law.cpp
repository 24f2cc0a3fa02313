#include "shellfrag/sim/damping_law.hpp"

#include <cmath>

namespace shellfrag::sim {

double BreathingMode::rate_per_gamma(DampingKind kind) const {
  return kind == DampingKind::node ? static_cast<double>(nodes) / total_mass
                                   : rest_length_squares / (total_mass * radius * radius);
}

BreathingMode breathing_mode(const ShellMesh& mesh, const Scene& scene) {
  BreathingMode mode;
  mode.nodes = mesh.positions.size();
  mode.radius = scene.radius;
  for (const double a : mesh.node_area) mode.total_mass += scene.density * scene.thickness * a;  // as ShellModel
  double wl = 0.0;
  for (std::size_t s = 0; s < mesh.springs.size(); ++s) {
    wl += mesh.dual_length[s] * mesh.rest_length[s];
    mode.rest_length_squares += mesh.rest_length[s] * mesh.rest_length[s];
  }
  mode.elastic_constant = 0.5 * scene.youngs_modulus * scene.thickness * wl;
  mode.omega = std::sqrt(2.0 * mode.elastic_constant / (mode.total_mass * scene.radius * scene.radius));
  return mode;
}

ResolvedDamping resolve_damping(const Scene& scene, const BreathingMode& mode) {
  const double per_gamma = mode.rate_per_gamma(scene.damping_kind);
  ResolvedDamping d;
  switch (scene.damping_measure) {
    case DampingMeasure::gamma:
      d.gamma = scene.damping;
      d.rate = d.gamma * per_gamma;
      break;
    case DampingMeasure::ratio:
      d.rate = 2.0 * scene.damping * mode.omega;
      d.gamma = d.rate / per_gamma;
      break;
    case DampingMeasure::rate:
      d.rate = scene.damping;
      d.gamma = d.rate / per_gamma;
      break;
  }
  d.ratio = d.rate / (2.0 * mode.omega);
  return d;
}

}  // namespace shellfrag::sim
