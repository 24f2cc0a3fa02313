#include "shellfrag/imaging/shell_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::imaging {

std::int64_t ShellGeometry::fragment_count() const {
  return fragment.empty() ? 0 : *std::max_element(fragment.begin(), fragment.end()) + 1;
}

ShellGeometry read_shell_geometry(const std::filesystem::path& run_file) {
  const std::string name = run_file.string();
  const h5::File file = h5::File::open_read(run_file);
  for (const char* path : {"particles/shell/initial_position", "particles/shell/fragment", "particles/shell/area",
                           "particles/shell/mass", "connectivity/triangles"}) {
    if (!file.has(path)) throw InputError(name + ": no /" + std::string(path) + " (not a shellfrag run file?)");
  }
  ShellGeometry g;
  g.source = name;
  g.written_by = file.string_attribute("written_by").value_or("");
  if (file.has("parameters")) {
    const h5::Group parameters = file.open_group("parameters");
    const auto seed = parameters.int64_attribute_values("seed");
    if (seed && seed->size() == 1) g.seed = seed->front();
    g.run_command = parameters.string_attribute("command").value_or("");
    g.scene = parameters.string_attribute("scene").value_or("");
  }
  const auto pos_shape = file.shape("particles/shell/initial_position");
  if (pos_shape.size() != 2 || pos_shape[1] != 3 || pos_shape[0] < 4) {
    throw InputError(name + ": /particles/shell/initial_position must have shape (N, 3) with N >= 4");
  }
  const std::size_t n = pos_shape[0];
  const auto pos = file.read_doubles("particles/shell/initial_position");
  g.positions.resize(n);
  double sum_r = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) g.positions[i][static_cast<std::size_t>(d)] = pos[3 * i + static_cast<std::size_t>(d)];
    const auto& p = g.positions[i];
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (!std::isfinite(r)) throw InputError(name + ": /particles/shell/initial_position: non-finite position");
    sum_r += r;
  }
  g.radius = sum_r / static_cast<double>(n);
  for (const auto& p : g.positions) {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (!(g.radius > 0) || std::abs(r - g.radius) > 1e-6 * g.radius) {
      throw InputError(name + ": /particles/shell/initial_position: nodes do not lie on one sphere (|r| = " +
                       shortest_decimal(r) + " m, mean " + shortest_decimal(g.radius) + " m)");
    }
  }
  g.fragment = file.read_int64("particles/shell/fragment");
  g.node_area = file.read_doubles("particles/shell/area");
  g.node_mass = file.read_doubles("particles/shell/mass");
  if (g.fragment.size() != n || g.node_area.size() != n || g.node_mass.size() != n) {
    throw InputError(name + ": /particles/shell/{fragment,area,mass} must have one entry per node (" +
                     std::to_string(n) + ")");
  }
  for (const auto f : g.fragment) {
    if (f < 0 || f >= static_cast<std::int64_t>(n)) {
      throw InputError(name + ": /particles/shell/fragment: id " + std::to_string(f) + " out of range [0, " +
                       std::to_string(n - 1) + "]");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(g.node_area[i] > 0) || !std::isfinite(g.node_area[i])) {
      throw InputError(name + ": /particles/shell/area: entry " + std::to_string(i) + " is not a positive area");
    }
    if (!(g.node_mass[i] > 0) || !std::isfinite(g.node_mass[i])) {  // it goes into the truth file
      throw InputError(name + ": /particles/shell/mass: entry " + std::to_string(i) + " is not a positive mass");
    }
  }
  const auto tri_shape = file.shape("connectivity/triangles");
  if (tri_shape.size() != 2 || tri_shape[1] != 3 || tri_shape[0] == 0) {
    throw InputError(name + ": /connectivity/triangles must have shape (F, 3)");
  }
  const auto tri = file.read_int64("connectivity/triangles");
  g.triangles.resize(tri_shape[0]);
  for (std::size_t t = 0; t < g.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::int64_t id = tri[3 * t + k];
      if (id < 0 || id >= static_cast<std::int64_t>(n)) {
        throw InputError(name + ": /connectivity/triangles: node id " + std::to_string(id) + " out of range [0, " +
                         std::to_string(n - 1) + "]");
      }
      g.triangles[t][k] = id;
    }
  }
  return g;
}

}  // namespace shellfrag::imaging
