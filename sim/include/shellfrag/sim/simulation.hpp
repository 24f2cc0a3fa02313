#pragma once
// One simulation: scene in, result out (the library entry point behind `shellfrag simulate`).
//   mesh -> model -> stability check -> initial load -> steps until quiet or max time ->
//   fragments.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/sim/damping_law.hpp"
#include "shellfrag/sim/fragments.hpp"
#include "shellfrag/sim/scene.hpp"
#include "shellfrag/sim/shell_mesh.hpp"
#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/stability.hpp"

namespace shellfrag::sim {

// Time series sampled every `observe_every` steps (and at the last step). Energies [J].
struct Observables {
  std::vector<std::int64_t> step;
  std::vector<double> time;           // [s]
  std::vector<double> kinetic;        // E_kin = sum m v^2 / 2
  std::vector<double> elastic;        // E_el = sum over intact springs k (L - L0)^2 / 2
  std::vector<double> pressure_work;  // W = sum over steps of the pressure power sum F . v dt;
                                      // equals P0 (V - V0) while the surface is intact
  std::vector<double> dissipated;     // integral of the damping power, sum over steps P dt
  std::vector<double> broken;    // sum of k (L - L0)^2 / 2 of springs at their break (and of hinges and corners lost)
  std::vector<double> bending;   // sum k_h (phi - phi0)^2 / 2 of the bending hinges (with bending only)
  std::vector<double> angular;   // sum k_a (cos - cos0)^2 / (2 sin^2 theta0) of the corners (angular springs only)
  std::vector<double> plate;     // sum k_w d^2 / 2 held by the plate's contact (plate scenes only)
  std::vector<double> residual;  // E_kin + E_el + bending + angular + plate + dissipated + broken - W - E_kin(0)
  std::vector<double> volume;    // V [m^3]
  std::vector<double> dv;        // (V - V0) / V0
  std::vector<std::int64_t> intact;      // intact springs
  std::vector<double> largest_fragment;  // mass of the heaviest fragment [kg]
  std::vector<double> max_strain;        // largest strain (L - L0) / L0 of an intact spring
};

struct Snapshots {  // positions, only when the scene asks (output.snapshot_every > 0)
  std::vector<std::int64_t> step;
  std::vector<double> time;
  std::vector<double> position;  // frames x N x 3 [m], row-major
};

// How a run ended. A failed run (non-finite state, energy balance violated) keeps the last
// good state: everything in the result (observables, breaks, final_position, fragments) stops
// at the last observation that passed both checks (`steps`, `end_time`).
enum class RunStatus { completed, non_finite, energy_balance };
std::string_view status_name(RunStatus status);  // "completed", "non_finite", "energy_balance"

struct SimulationResult {
  ShellMesh mesh;                 // initial mesh (positions at rest)
  std::vector<double> node_mass;  // [kg]
  double total_mass = 0.0;        // M_tot [kg]
  double initial_velocity = 0.0;  // v0 [m/s] (impact)
  // E_el = C e^2 for a uniform expansion by 1 + e: C = (Y th / 2) sum_springs w L0 [J]
  // (= 4 pi R^2 Y th with the planar cell rule sum w L0 = 8 pi R^2), and the breathing mode
  // of the intact shell, omega^2 = 2 C / (M_tot R^2) [rad/s].
  double affine_c = 0.0;
  double breathing_omega = 0.0;
  ResolvedDamping damping;  // the coefficient used and its breathing-mode damping ratio
  StabilityEstimate stability;
  double stable_dt = 0.0;  // the largest dt the integrator accepts: kSafety (omega dt)_max / omega
  double dt = 0.0;         // used [s]
  std::int64_t steps = 0;
  double end_time = 0.0;  // [s]
  // "final" (time.stop = "final": quiet and no strain rising towards eps_c), "quiet" (no break
  // for quiet_time), "max_time", or status_name() of a failure.
  std::string stop_reason;
  // load.venting = "open_shell": when the shell came apart and the gas left it [s] (NaN: it
  // never did); empty in every other scene.
  std::optional<double> gas_escaped_time;
  double wall_seconds = 0.0;
  double stepping_seconds = 0.0;  // wall time of the time loop alone (no mesh, no stability estimate)
  RunStatus status = RunStatus::completed;
  // Failure, one line: "step 1234 (t = 0.00037 s): node 17 position is not finite" or
  // "step 800 (t = ...): energy balance residual 12 J exceeds the tolerance 2.5 J (...)"; empty
  // when completed. failed_step: the step where the check failed (-1 when completed).
  std::string failure;
  std::int64_t failed_step = -1;
  [[nodiscard]] bool completed() const { return status == RunStatus::completed; }
  Observables observables;
  Snapshots snapshots;
  std::vector<SpringBreak> breaks;
  std::vector<std::uint8_t> intact;    // final, per spring
  std::vector<double> stiffness;       // per spring [N/m]
  std::vector<double> final_position;  // N x 3 [m]
  Fragments fragments;
};

struct Progress {
  std::int64_t step = 0;
  double time = 0.0, max_time = 0.0;  // [s]
  std::size_t broken = 0;
  double wall_seconds = 0.0;
};

// Fraction of the integrator's stability limit below which dt must stay (margin for the
// power iteration converging from below, dashpot damping and pressure stiffening); "auto"
// takes the scene's auto_fraction of the allowed maximum (kAutoFraction, half, by default).
inline constexpr double kSafety = 0.9;

// The mesh of a scene (points by its point process and seed, then CGAL).
ShellMesh make_mesh(const Scene& scene);
// The model's parameters for a scene on its mesh (damping resolved by damping_law.hpp).
ModelParameters model_parameters(const Scene& scene, const ShellMesh& mesh);
ModelParameters model_parameters(const Scene& scene, const ResolvedDamping& damping);  // damping resolved

// What simulate() does when a run fails its checks: throw NumericalError (message =
// SimulationResult::failure), or return the result with its status and the last good state
// (sweeps that record failed tasks).
enum class OnFailure { throw_error, return_result };

// Runs the scene. Throws NumericalError before stepping if dt exceeds the stable limit (unless
// allow_unstable_dt). Checks every run:
//   - non-finite state after every step (folded into the integrator's update loops: free);
//   - energy balance at every observation (output.observe_every and the last step):
//     |residual| <= monitor.energy_tolerance * max(E_kin(0) + |W|, E_kin + E_el + dissipated +
//     broken) (Observables::residual; W = pressure work).
// A failed check stops the run (see OnFailure). `progress` (may be empty) is called about once
// per second of wall time.
SimulationResult simulate(const Scene& scene, const std::function<void(const Progress&)>& progress = {},
                          OnFailure on_failure = OnFailure::throw_error);

}  // namespace shellfrag::sim
