// Our step against LAMMPS's on the same network (plain main, prints figures): the N = 21000 mesh
// of the paper scenes as LAMMPS harmonic bonds (one bond type per spring, K = k / 2, r0 = the
// rest length; per-atom masses (atom style hybrid bond sphere); units si), intact and undamped, every node
// given a radial velocity of 5 m/s (peak strain about 0.4%, far below eps_c, so that no spring
// breaks). Both step velocity Verlet (LAMMPS: fix nve) at dt = 3e-7 s on one core.
//   build/bench/bench_lammps_ratio [steps=4000] [nodes=21000]
// Prints ms per step of ours (the time loop alone) and of LAMMPS ("Loop time" of its log), the
// ratio LAMMPS / ours (the speed target: >= 5), and how far the final positions differ relative
// to the largest displacement (the same physics: round-off, about 1e-13). Without `lmp` on
// PATH only our figure is printed (Debian: apt-get install lammps).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "shellfrag/sim/integrator.hpp"
#include "shellfrag/sim/shell_model.hpp"
#include "shellfrag/sim/sphere_points.hpp"

using namespace shellfrag::sim;

namespace {

constexpr double kDt = 3e-7;          // [s], the paper scenes' step
constexpr double kRadialSpeed = 5.0;  // [m/s]

// The intact, undamped shell with every node moving outwards at kRadialSpeed.
ShellModel moving_shell(const ShellMesh& mesh) {
  ModelParameters p;  // Table I of the paper; no damping, no pressure: harmonic springs only
  ShellModel model(mesh, p);
  for (std::size_t i = 0; i < model.node_count(); ++i) {
    const double* x = &model.position[3 * i];
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (int d = 0; d < 3; ++d) model.velocity[3 * i + d] = kRadialSpeed * x[d] / r;
  }
  return model;
}

// The LAMMPS data file of the same network and state.
void write_lammps_data(const ShellModel& m, const std::filesystem::path& path) {
  std::ofstream out(path);
  out.precision(17);
  const std::size_t n = m.node_count(), e = m.spring_count();
  out << "shellfrag network\n\n"
      << n << " atoms\n"
      << e << " bonds\n1 atom types\n"
      << e << " bond types\n\n-3 3 xlo xhi\n-3 3 ylo yhi\n-3 3 zlo zhi\n";
  out << "\nBond Coeffs # harmonic: E = K (r - r0)^2, so K = k / 2\n\n";
  for (std::size_t s = 0; s < e; ++s) out << s + 1 << ' ' << m.stiffness[s] / 2 << ' ' << m.rest_length[s] << '\n';
  // Per-node masses as per-atom masses (style sphere: rmass = density * pi d^3 / 6 with d = 1),
  // one atom type: per-type masses would need N types, and LAMMPS keeps N^2 pair tables.
  const double unit_sphere_volume = std::acos(-1.0) / 6.0;
  out << "\nAtoms # hybrid bond sphere: id type x y z molecule diameter density\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    out << i + 1 << " 1 " << m.position[3 * i] << ' ' << m.position[3 * i + 1] << ' ' << m.position[3 * i + 2]
        << " 1 1 " << m.mass[i] / unit_sphere_volume << '\n';
  }
  out << "\nVelocities # id vx vy vz wx wy wz\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    out << i + 1 << ' ' << m.velocity[3 * i] << ' ' << m.velocity[3 * i + 1] << ' ' << m.velocity[3 * i + 2]
        << " 0 0 0\n";
  }
  out << "\nBonds\n\n";
  for (std::size_t s = 0; s < e; ++s)
    out << s + 1 << ' ' << s + 1 << ' ' << m.spring_i[s] + 1 << ' ' << m.spring_j[s] + 1 << '\n';
}

bool have_lammps() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

struct LammpsRun {
  double loop_seconds = 0;
  std::vector<double> position;  // N x 3, by atom id
};

LammpsRun run_lammps(const ShellModel& m, int steps, const std::filesystem::path& dir) {
  write_lammps_data(m, dir / "shell.data");
  {
    std::ofstream in(dir / "shell.in");
    in << "units si\natom_style hybrid bond sphere\nboundary f f f\natom_modify map array\n"
       << "bond_style harmonic\n"  // before read_data, which reads the Bond Coeffs
       << "read_data shell.data\n"
       << "pair_style zero 0.01\npair_coeff * *\n"  // no pair forces; LAMMPS needs a pair style for bonds
       // nsq: one all-pairs build at setup (outside the loop time); binning a 0.01 m cut-off
       // over the 6 m box would need 10^8 bins. Never rebuilt: bonds need no neighbour list.
       << "neighbor 0.001 nsq\nneigh_modify every 1000000000 delay 0 check no\n"
       << "timestep " << kDt << "\nfix 1 all nve\nthermo " << steps << "\n"
       << "run " << steps << "\n"
       << "write_dump all custom final.dump id x y z modify sort id format float %.17g\n";
  }
  const std::string command = "cd '" + dir.string() +
                              "' && OMP_NUM_THREADS=1 lmp -in shell.in -log log.lammps "
                              "-screen none >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "bench_lammps_ratio: lmp failed (see %s/log.lammps)\n", dir.c_str());
    std::exit(1);
  }
  LammpsRun out;
  std::ifstream log(dir / "log.lammps");
  for (std::string line; std::getline(log, line);) {
    if (line.rfind("Loop time of ", 0) == 0) out.loop_seconds = std::stod(line.substr(13));
  }
  std::ifstream dump(dir / "final.dump");
  out.position.assign(3 * m.node_count(), 0.0);
  std::string line;
  while (std::getline(dump, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  for (long id = 0; dump >> id;) {
    dump >> out.position[3 * (id - 1)] >> out.position[3 * (id - 1) + 1] >> out.position[3 * (id - 1) + 2];
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 4000;
  const std::size_t nodes = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 21000;
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(nodes, 1.0, 2005), 1.0);
  const ShellModel start = moving_shell(mesh);

  ShellModel ours = start;
  auto stepper = find_integrator("verlet")->make();
  stepper->start(ours, kDt);
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    ours.set_clock(s, s * kDt);
    stepper->step(ours, kDt);
  }
  const double our_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("network: N = %zu nodes, %zu springs; %d steps of velocity Verlet, dt = %g s, 1 core, broken %zu\n",
              ours.node_count(), ours.spring_count(), steps, kDt, ours.breaks().size());
  std::printf("shellfrag: %.3f ms/step (%.2f ns per spring update)\n", 1e3 * our_seconds / steps,
              1e9 * our_seconds / steps / static_cast<double>(ours.spring_count()));
  if (!have_lammps()) {
    std::printf("LAMMPS: lmp not on PATH, ratio skipped (apt-get install lammps)\n");
    return 0;
  }
  char dir_template[] = "/tmp/bench_lammps_XXXXXX";
  const std::filesystem::path dir = ::mkdtemp(dir_template);
  const LammpsRun lammps = run_lammps(start, steps, dir);
  double largest_move = 0, largest_gap = 0;
  for (std::size_t k = 0; k < ours.position.size(); ++k) {
    largest_move = std::max(largest_move, std::abs(ours.position[k] - start.position[k]));
    largest_gap = std::max(largest_gap, std::abs(ours.position[k] - lammps.position[k]));
  }
  std::printf("LAMMPS:    %.3f ms/step (Loop time %.3f s)\n", 1e3 * lammps.loop_seconds / steps, lammps.loop_seconds);
  std::printf("ratio LAMMPS / shellfrag = %.2f (target >= 5)\n", lammps.loop_seconds / our_seconds);
  std::printf("final positions: largest difference %.3g m = %.2g of the largest displacement %.3g m\n", largest_gap,
              largest_gap / largest_move, largest_move);
  std::filesystem::remove_all(dir);
  return 0;
}
