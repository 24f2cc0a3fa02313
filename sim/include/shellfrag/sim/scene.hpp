#pragma once
// A scene: everything a user sets for one simulation, validated (ranges, choices, unknown
// keys) when read from TOML. Engine state lives elsewhere (shell_model.hpp). Defaults are the
// paper's Table I values (PRE 71, 016108): R = 1 m, th = 5e-5 m, rho = 1300 kg/m^3,
// Y = 1e9 Pa, eps_c = 0.03, gamma_d = 0.1 kg/s, N ~ 21000.
#include <cstdint>
#include <string>
#include <string_view>

#include "shellfrag/core/enum_names.hpp"

namespace shellfrag {
class Config;
}

namespace shellfrag::sim {

enum class PointProcess { uniform, hard_core };
enum class Loading { pressure, impact };
// load.kind: "pressure" / "impact" (what sweeps and matches read before the scene, too).
inline constexpr EnumNames<Loading, 2> loading_names{{{"pressure", Loading::pressure}, {"impact", Loading::impact}}};
// loading_names' name; the load's symbol "P0" / "E0" and its unit "Pa" / "J".
std::string_view loading_name(Loading loading);
std::string_view load_symbol(Loading loading);
std::string_view load_unit(Loading loading);
// Where the gas of a pressure load stops pushing (force_terms.hpp, TrianglePressure):
//   broken_edge: on every triangle with a broken edge (the gas escapes at the first crack);
//   open_crack:  on a triangle whose area exceeds (1 + 2 eps_c)^2 times its rest area (the
//                crack under it has opened wider than an intact triangle can stretch);
//   open_shell:  as open_crack until the shell has come apart (its intact springs no longer
//                hold every node in one piece: a crack has cut through), then everywhere
//                (the gas has left a shell that no longer encloses it).
enum class Venting { broken_edge, open_crack, open_shell };
// How an impact puts E0 = M_tot v0^2 / 2 into the shell (simulation.cpp, apply_impact):
//   radial: every node moves outwards at v0 (the breathing mode: a uniform load, like the
//           pressure);
//   plate:  the whole shell moves at v0 towards a rigid, frictionless plate z = z_min that its
//           lowest node touches at t = 0 (force_terms.hpp, PlateContact; the egg-drop of the
//           experiments).
enum class ImpactMotion { radial, plate };
enum class DampingKind { spring, node };
// How [damping] states its strength (damping_law.hpp): the coefficient itself, the damping
// ratio zeta of the breathing mode, or that mode's damping rate 2 zeta omega.
enum class DampingMeasure { gamma, ratio, rate };
// When a run ends before max_time (simulation.hpp):
//   final: no spring broke for quiet_time and the largest strain of an intact spring is not
//          rising towards eps_c (nothing would break before max_time at its present pace);
//   quiet: no spring broke for quiet_time (counted from t = 0), whatever the strains do.
enum class StopRule { final_state, quiet };

// The default share of the stable limit that time.dt = "auto" takes.
inline constexpr double kAutoFraction = 0.5;

struct Scene {
  // [mesh]
  std::int64_t nodes = 21000;
  double radius = 1.0;  // R [m]
  PointProcess points = PointProcess::uniform;
  double min_distance = 0.5;  // hard core: fraction of the mean spacing sqrt(4 pi R^2 / N)
  // [material]
  double youngs_modulus = 1e9;    // Y [Pa]
  double thickness = 5e-5;        // th [m]
  double density = 1300.0;        // rho [kg/m^3]
  double breaking_strain = 0.03;  // eps_c
  // D [J] of the bending hinges (force_terms.hpp, HingeBending); 0: none, the paper's springs
  // alone. The paper's shell as a plate would have Y th^3 / (12 (1 - 1/9)) = 1.17e-5 J.
  double bending_rigidity = 0.0;
  // lambda of the angular springs at the triangles' corners (force_terms.hpp, CornerAngle),
  // k_a = K_ij K_ik / (K_ij + K_ik), K = 2 lambda k L^2; 0: none, the paper's central springs alone.
  double angular_stiffness = 0.0;
  // [load]
  Loading loading = Loading::pressure;
  double pressure = 0.0;  // P0 [Pa] (pressure scenes)
  Venting venting = Venting::broken_edge;
  double velocity = 0.0;  // v0 [m/s] (impact scenes; from energy if given): outwards or towards the plate
  double energy = 0.0;    // E0 = M_tot v0^2 / 2 [J] when given instead of velocity, else 0
  ImpactMotion impact = ImpactMotion::radial;
  // Plate: node i's contact stiffness k_w,i = plate_stiffness * sum_j k_ij (its springs') [1].
  double plate_stiffness = 1.0;
  // [damping]
  // damping.gamma [kg/s] per spring or node, damping.ratio [1] or damping.rate [1/s] (one of
  // them; 0 = none), in the unit of damping_measure.
  double damping = 0.1;
  DampingMeasure damping_measure = DampingMeasure::gamma;
  DampingKind damping_kind = DampingKind::spring;
  // [time]
  std::string integrator = "gear";
  double dt = 0.0;  // [s]; 0 = "auto"
  // time.dt = "auto" takes this fraction of the integrator's stable limit (time.auto_fraction,
  // in (0, 1]; listed in the resolved scene only when the scene names it).
  double auto_fraction = kAutoFraction;
  bool allow_unstable_dt = false;
  double max_time = 0.05;    // [s]
  double quiet_time = 0.01;  // [s]: no spring broke for this long (see StopRule)
  StopRule stop_rule = StopRule::final_state;
  // [monitor] Energy balance: a run stops when |E_kin + E_el + dissipated + broken - W - E_kin(0)|
  // exceeds energy_tolerance times the energy scale max(E_kin(0) + |W|, E_kin + E_el +
  // dissipated + broken), checked at every observation (simulation.hpp). inf: never.
  double energy_tolerance = 0.05;
  // [output]
  std::int64_t observe_every = 100;  // steps between observables
  std::int64_t snapshot_every = 0;   // steps between position snapshots; 0 = none
  // top level
  std::uint64_t seed = 1;
  std::int64_t threads = 1;                // set by --threads, not stored in the scene file
  std::int64_t parallel_min_nodes = 5000;  // not in the scene file (see ModelParameters)
};

// Reads and validates a scene; calls config.finish() (unknown keys rejected). The caller
// applies --set and --seed to `config` before. Throws InputError naming key and range.
Scene read_scene(Config& config);

}  // namespace shellfrag::sim
