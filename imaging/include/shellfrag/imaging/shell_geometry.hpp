#pragma once
// The broken shell of a simulation run, as render-scan needs it: the nodes at their initial
// positions on the sphere, the triangles of the mesh (whose circumcentres are the Voronoi
// vertices, sim/shell_mesh.hpp), and the final fragment of every node. Read from a run file
// (README "Run file layout") through compare's h5.hpp; imaging/ never includes sim/.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shellfrag::imaging {

struct ShellGeometry {
  std::vector<std::array<double, 3>> positions;        // (N, 3) initial node positions [m], on a sphere about 0
  std::vector<std::array<std::int64_t, 3>> triangles;  // (F, 3) node ids, counter-clockwise seen from outside
  std::vector<std::int64_t> fragment;                  // (N) fragment id per node, 0..K-1 (0 = heaviest)
  std::vector<double> node_area;                       // (N) spherical Voronoi area [m^2] (sum 4 pi R^2)
  std::vector<double> node_mass;                       // (N) node mass [kg]
  double radius = 0;                                   // R [m]: mean |position|
  std::string source;                                  // the file it came from
  std::string written_by;                              // the version that wrote the run
  std::int64_t seed = 0;                               // the run's seed (/parameters/@seed)
  std::string run_command;                             // the command that made the run (/parameters/@command)
  std::string scene;                                   // its resolved scene TOML (/parameters/@scene)

  [[nodiscard]] std::int64_t fragment_count() const;  // K = max id + 1
};

// Reads /particles/shell/{initial_position, fragment, area, mass} and /connectivity/triangles.
// InputError naming the file and dataset when one is missing, of the wrong shape, a node id or
// fragment id is out of range, or the nodes do not lie on one sphere (relative spread 1e-6).
ShellGeometry read_shell_geometry(const std::filesystem::path& run_file);

}  // namespace shellfrag::imaging
