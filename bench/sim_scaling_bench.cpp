// Size and length limits of the shell DEM (plain main, prints figures; issue 7):
//   memory: for N = 100 .. 10^6 nodes, in a child process each (peak RSS is per process):
//     mesh (CGAL) + model + stability estimate + 20 Gear steps; prints peak RSS, bytes per
//     node and the time of each stage;
//   drift: energy drift of an undamped, unbroken shell over many steps (default 10^6 at
//     N = 200), Gear and Verlet at their "auto" step: max |E - E0| / E0 and its value at the
//     end, or the step where the run's monitor stopped it.
//   build/bench/bench_sim_scaling [memory [N...]] [drift [steps [N]]]   (default: both)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/simulation.hpp"
#include "shellfrag/sim/stability.hpp"

using namespace shellfrag::sim;

namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss in KiB on Linux
}

// Resident memory now (not the peak) [MiB], from /proc/self/statm.
double resident_mib() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void memory_child(std::int64_t n) {
  const double base = peak_rss_mib();
  const double resident_base = resident_mib();
  Scene s;
  s.nodes = n;
  s.seed = 2005;
  auto t0 = std::chrono::steady_clock::now();
  const ShellMesh mesh = make_mesh(s);
  const double t_mesh = seconds_since(t0);
  const double after_mesh = peak_rss_mib();
  ModelParameters p = model_parameters(s, mesh);
  p.damping = 0.1;
  t0 = std::chrono::steady_clock::now();
  ShellModel model(mesh, p);
  const StabilityEstimate e = estimate_stability(model, 1e-4, 400);
  const double t_stability = seconds_since(t0);
  auto gear = find_integrator("gear")->make();
  const double dt = 0.5 / e.power_omega;
  for (std::size_t k = 0; k < model.velocity.size(); ++k) model.velocity[k] = 50.0 * model.position[k];
  t0 = std::chrono::steady_clock::now();
  gear->start(model, dt);
  for (int k = 1; k <= 20; ++k) {
    model.set_clock(k, k * dt);
    (void)gear->step(model, dt);
  }
  const double t_step = seconds_since(t0) / 20.0;
  const double peak = peak_rss_mib();
  const double per_node = 1048576.0 / static_cast<double>(n);
  std::printf(
      "N=%-8lld peak RSS %8.1f MiB (%6.0f bytes/node; after the mesh %6.0f)  resident while stepping "
      "%6.0f bytes/node  mesh %.3g s, model+stability %.3g s, step %.3g ms\n",
      static_cast<long long>(n), peak, (peak - base) * per_node, (after_mesh - base) * per_node,
      (resident_mib() - resident_base) * per_node, t_mesh, t_stability, 1e3 * t_step);
  std::fflush(stdout);
}

void memory(const std::vector<std::int64_t>& sizes) {
  std::printf("memory (each N in its own process; bytes/node = (peak - RSS at start) / N):\n");
  std::fflush(stdout);
  for (const std::int64_t n : sizes) {
    const pid_t child = fork();
    if (child == 0) {
      memory_child(n);
      std::_Exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      std::printf("N=%lld: child failed\n", static_cast<long long>(n));
  }
}

void drift(std::int64_t steps, std::int64_t n) {
  std::printf("energy drift over %lld steps, N = %lld, undamped, unbroken, impact v0 = 5 m/s, dt = auto:\n",
              static_cast<long long>(steps), static_cast<long long>(n));
  for (const auto& entry : integrator_table) {
    Scene s;
    s.nodes = n;
    s.seed = 7;
    s.loading = Loading::impact;
    s.velocity = 5.0;
    s.damping = 0.0;
    s.breaking_strain = 1e300;
    s.integrator = std::string(entry.name);
    s.quiet_time = 1e300;
    s.observe_every = std::max<std::int64_t>(1, steps / 1000);
    Scene probe = s;
    probe.max_time = 1e-12;
    const double dt = simulate(probe).dt;
    s.max_time = static_cast<double>(steps) * dt;
    const auto t0 = std::chrono::steady_clock::now();
    const SimulationResult r = simulate(s, {}, OnFailure::return_result);
    const double wall = seconds_since(t0);
    const auto& o = r.observables;
    double worst = 0.0;
    for (const double res : o.residual) worst = std::max(worst, std::abs(res));
    const double e0 = o.kinetic.front();
    std::printf(
        "  %-7s dt = %.3g s (omega_max dt = %.3g): %s after %lld steps (%.3g s simulated, %.3g s wall); "
        "max |E - E0| / E0 = %.3g, at the end %.3g%s%s\n",
        std::string(entry.name).c_str(), dt, dt * r.stability.power_omega, std::string(status_name(r.status)).c_str(),
        static_cast<long long>(r.steps), r.end_time, wall, worst / e0, o.residual.back() / e0,
        r.completed() ? "" : "; ", r.failure.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const bool all = args.empty();
  if (all || args.front() == "memory") {
    std::vector<std::int64_t> sizes;
    for (std::size_t k = 1; !all && k < args.size() && args[k] != "drift"; ++k)
      sizes.push_back(std::atoll(args[k].c_str()));
    if (sizes.empty()) sizes = {100, 1000, 10000, 100000, 1000000};
    memory(sizes);
  }
  for (std::size_t k = 0; k < args.size() || all; ++k) {
    if (all || args[k] == "drift") {
      const std::int64_t steps = !all && k + 1 < args.size() ? std::atoll(args[k + 1].c_str()) : 1000000;
      const std::int64_t n = !all && k + 2 < args.size() ? std::atoll(args[k + 2].c_str()) : 200;
      drift(steps, n);
      break;
    }
  }
  return 0;
}
