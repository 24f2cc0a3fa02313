// shellfrag simulate SCENE.toml [-o run.h5] [--set key=value]... [--seed N] [--threads N]:
// runs the shell DEM of a scene and writes its run file (H5MD + fragments + XDMF sidecar).
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sim/run_file.hpp"
#include "shellfrag/sim/simulate_request.hpp"
#include "shellfrag/sim/simulation.hpp"
#include "terminal_progress.hpp"

namespace shellfrag::app {
namespace {

void run_simulate(sim::SimulateRequest request) {
  request.command = command_line();
  const sim::PreparedRun run = sim::prepare_run(request);
  const sim::Scene& scene = run.scene;
  const std::string& output = run.output;

  // On a terminal: how far towards max_time (a run that reaches its final state stops sooner,
  // so the time left is an upper bound), the simulated time and the springs broken so far.
  // (Off a terminal no callback at all: the loop does not even read the clock.)
  TerminalProgress line("simulate");
  const auto show = [&line](const sim::Progress& p) {
    line.update("stepping to max_time", p.max_time > 0 ? std::min(1.0, p.time / p.max_time) : 0.0,
                "t = " + significant(p.time, 4) + " s, " + std::to_string(p.broken) + " broken");
  };
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const sim::SimulationResult result =
      sim::simulate(scene, terminal ? std::function<void(const sim::Progress&)>(show) : nullptr);
  line.finish();

  sim::write_run_file(output, result, run.info);
  const auto& obs = result.observables;
  const auto g = [](double x) { return significant(x, 4); };
  const double largest = result.fragments.mass.front();
  std::cout << "wrote " << output << " and " << sim::xdmf_path(output).string() << "\n"
            << "mesh: " << result.mesh.positions.size() << " nodes, " << result.mesh.springs.size() << " springs, "
            << result.mesh.triangles.size() << " triangles, M_tot = " << g(result.total_mass) << " kg\n"
            << "elastic constant: C = " << g(result.affine_c)
            << " J (E_el = C e^2 for a uniform expansion), breathing omega = " << g(result.breathing_omega)
            << " rad/s\n"
            << "damping: "
            << (result.damping.gamma > 0.0 ? (scene.damping_kind == sim::DampingKind::node ? "node" : "spring")
                                           : "none")
            << ", gamma = " << g(result.damping.gamma)
            << " kg/s, breathing-mode damping ratio zeta = " << g(result.damping.ratio) << "\n"
            << "dt: " << g(result.dt) << " s (stable limit for " << scene.integrator << ": " << g(result.stable_dt)
            << " s, omega_max = " << g(result.stability.power_omega) << " rad/s)\n"
            << "steps: " << result.steps << " to t = " << g(result.end_time) << " s, stop: " << result.stop_reason
            << ", wall " << significant(result.wall_seconds, 3) << " s\n"
            << "broken springs: " << result.breaks.size() << " of " << result.mesh.springs.size() << "\n"
            << "fragments: " << result.fragments.mass.size() << ", largest " << g(largest) << " kg ("
            << significant(100.0 * largest / result.total_mass, 3) << "% of M_tot)\n"
            << "final: E_kin = " << g(obs.kinetic.back()) << " J, E_el = " << g(obs.elastic.back())
            << " J, dv = " << g(obs.dv.back()) << ", energy residual = " << g(obs.residual.back()) << " J\n";
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<sim::SimulateRequest>();
  CLI::App* sub = app.add_subcommand("simulate", "Run the shell DEM of a scene (TOML) into a run file (H5MD + XDMF)");
  sub->add_option("scene", options->scene_file, "Scene file (TOML; see data/scenes/)")->required();
  sub->add_option("-o,--output", options->output, "Run file to write (default: SCENE-NAME.h5)");
  sub->add_option("--set", options->set, "Override a scene key: KEY=VALUE (repeatable), e.g. load.pressure=2000");
  sub->add_option("--seed", options->seed, "Seed of the mesh (overrides the scene's seed)");
  sub->add_option("--threads", options->threads, "OpenMP threads (results do not depend on it)")->capture_default_str();
  sub->callback([options] { run_simulate(*options); });
}

}  // namespace shellfrag::app
