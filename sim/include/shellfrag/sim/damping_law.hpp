#pragma once
// Damping stated in physical terms. The paper (PRE 71, 016108, Table I) gives gamma_d = 0.1 kg/s
// on the nodes of an N ~ 21000 shell; a coefficient per item means a different damping at every
// N (node damping: rate gamma / m ~ N; spring dashpot: ~ sqrt(N)). A scene may therefore give
// the damping ratio zeta of the breathing mode, or its damping rate 2 zeta omega, and the run
// resolves the coefficient for its mesh. The coefficient stays one value for every spring or
// node, as in the paper, so the node-to-node spread of gamma / m_i (the cells' masses) is the
// same at every N.
//
// Breathing mode (uniform expansion r_i = (1 + e) r_i0, all nodes at radius R):
//   kinetic M_tot R^2 e'^2 / 2, elastic C e^2 (C = (Y th / 2) sum_springs w L0),
//   omega^2 = 2 C / (M_tot R^2) [rad/s];
//   dissipation: node damping gamma sum_i |v_i|^2 = gamma N R^2 e'^2,
//                spring dashpot gamma sum_s (dL_s/dt)^2 = gamma sum_s L0_s^2 e'^2;
//   so 2 zeta omega = gamma N / M_tot (node) or gamma sum L0^2 / (M_tot R^2) (spring) [1/s].
#include <cstddef>

#include "shellfrag/sim/scene.hpp"
#include "shellfrag/sim/shell_mesh.hpp"

namespace shellfrag::sim {

// What a mesh contributes to the breathing mode and to the conversion gamma <-> zeta.
struct BreathingMode {
  double total_mass = 0.0;           // M_tot = rho th sum A_i [kg]
  double elastic_constant = 0.0;     // C [J]
  double omega = 0.0;                // [rad/s]
  double radius = 0.0;               // R [m]
  std::size_t nodes = 0;             // N
  double rest_length_squares = 0.0;  // sum_s L0_s^2 [m^2]
  // The breathing mode's damping rate 2 zeta omega [1/s] per unit of gamma [kg/s].
  [[nodiscard]] double rate_per_gamma(DampingKind kind) const;
};

BreathingMode breathing_mode(const ShellMesh& mesh, const Scene& scene);

// The coefficient gamma [kg/s] per spring or node that the scene's damping means on this mesh
// (damping.gamma as given; damping.ratio and damping.rate converted), and its damping ratio.
struct ResolvedDamping {
  double gamma = 0.0;  // [kg/s]
  double ratio = 0.0;  // zeta of the breathing mode
  double rate = 0.0;   // 2 zeta omega [1/s]
};
ResolvedDamping resolve_damping(const Scene& scene, const BreathingMode& mode);

}  // namespace shellfrag::sim
