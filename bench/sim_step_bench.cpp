// Speed of the shell DEM step (plain main, prints figures): ns per spring update and
// node-steps per second, N = 21000 and 200000, 1 and 2 threads, intact and breaking shell, and
// with the optional angular springs (lambda = 0.3, the "corners" rows).
// One "spring update" = one spring's share of a full step (spring pass, gather, integrator);
// ns per spring update = wall time / (steps * springs of the mesh), broken ones included (so
// that dropping them from the loop shows as a gain); the fastest of five rounds (see run()).
//   build/bench/bench_sim_step [steps] [only: "21000-1" = N 21000, one thread, gear, intact;
//                                        "corners [N]" = the same with and without angular
//                                        springs, and the radial paper scene's terms
//                                        ("paper"), N = 21000 unless given]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/sphere_points.hpp"

using namespace shellfrag::sim;

namespace {

// The scene's terms: radial impact (springs alone), internal pressure, angular springs, or
// the radial paper scene's (data/scenes/impact-paper.toml: node damping at the breathing
// mode's damping ratio 0.3, gamma = 0.029 kg/s per node at N = 21000, and lambda = 0.1).
enum class Terms { impact, pressure, corners, paper };

void run(const ShellMesh& mesh, int threads, bool breaking, const char* integrator, int steps,
         Terms terms = Terms::impact) {
  ModelParameters p;  // paper's Table I, dashpot damping on (the paper's scenes)
  p.damping = 0.1;
  p.threads = threads;
  p.pressure = terms == Terms::pressure ? 4000.0 : 0.0;
  p.angular_stiffness = terms == Terms::corners ? 0.3 : 0.0;
  if (terms == Terms::paper) {
    p.damping_kind = DampingKind::node;
    p.damping = 0.029;
    p.angular_stiffness = 0.1;
  }
  ShellModel model(mesh, p);
  const std::size_t n = model.node_count();
  // Breaking: every spring at 2.9% strain (eps_c = 3%) moving apart at 30 m/s radially, so that
  // springs break throughout the measured steps.
  if (breaking) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) {
        const double x = model.position[3 * i + d];
        model.position[3 * i + d] = 1.029 * x;
        model.velocity[3 * i + d] = 30.0 * x * (1.0 + 0.3 * std::sin(17.0 * static_cast<double>(i)));
      }
    }
  }
  const double dt = 3e-7;
  auto stepper = find_integrator(integrator)->make();
  stepper->start(model, dt);
  for (int s = 0; s < 20; ++s) stepper->step(model, dt);  // warm-up
  const std::size_t broken_before = model.breaks().size();
  // Five rounds of steps / 5, timed one by one: the fastest round is the figure least inflated
  // by other processes on a shared machine (the mean over all rounds is printed as "mean").
  // Breaking runs differ from round to round (broken springs leave the loop): compare the mean.
  constexpr int kRounds = 5;
  const int per_round = std::max(1, steps / kRounds);
  double best_wall = 1e300, best_cpu = 1e300, total_wall = 0.0;
  for (int r = 0, s = 0; r < kRounds; ++r) {
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < per_round; ++k, ++s) {
      model.set_clock(s, s * dt);
      stepper->step(model, dt);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;  // all threads
    best_wall = std::min(best_wall, wall);
    best_cpu = std::min(best_cpu, cpu);
    total_wall += wall;
  }
  const double springs = static_cast<double>(model.spring_count());
  const double updates = per_round * springs;
  // cpu/thread: CPU seconds per thread, which time-sharing with other processes does not inflate.
  std::printf(
      "N=%-7zu %-6s %-8s %-8s threads=%d  %6.2f ns/spring-update (cpu/thread %6.2f, mean %6.2f)  %8.3g node-steps/s  "
      "%6.0f steps/s  broken %zu\n",
      n, integrator, breaking ? "breaking" : "intact",
      terms == Terms::pressure  ? "pressure"
      : terms == Terms::corners ? "corners"
      : terms == Terms::paper   ? "paper"
                                : "impact",
      threads, 1e9 * best_wall / updates, 1e9 * best_cpu / threads / updates, 1e9 * total_wall / (kRounds * updates),
      per_round * static_cast<double>(n) / best_wall, per_round / best_wall, model.breaks().size() - broken_before);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 400;
  if (argc > 2 && std::string(argv[2]) == "21000-1") {
    run(build_shell_mesh(uniform_sphere_points(21000, 1.0, 2005), 1.0), 1, false, "gear", steps);
    return 0;
  }
  if (argc > 2 && std::string(argv[2]) == "corners") {
    const std::size_t nodes = argc > 3 ? static_cast<std::size_t>(std::atol(argv[3])) : 21000;
    const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(nodes, 1.0, 2005), 1.0);
    for (const int threads : {1, 2}) {
      run(mesh, threads, false, "gear", steps);
      run(mesh, threads, false, "gear", steps, Terms::corners);
      run(mesh, threads, false, "gear", steps, Terms::paper);
    }
    return 0;
  }
  for (const std::size_t n : {std::size_t{21000}, std::size_t{200000}}) {
    const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(n, 1.0, 2005), 1.0);
    const int s = n > 100000 ? steps / 8 : steps;
    for (const bool breaking : {false, true}) {
      for (const int threads : {1, 2}) run(mesh, threads, breaking, "gear", s);
    }
    run(mesh, 1, false, "verlet", s);
    run(mesh, 1, false, "gear", s, Terms::pressure);
    run(mesh, 1, false, "gear", s, Terms::corners);
    run(mesh, 1, false, "gear", s, Terms::paper);
  }
  return 0;
}
