#include "shellfrag/sweep/sweep_spec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::sweep {
namespace {

// "a=1; b = 2" -> {"a=1", "b = 2"}; blank pieces dropped.
std::vector<std::string> split_assignments(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    std::string piece = text.substr(start, end - start);
    const auto first = piece.find_first_not_of(" \t");
    if (first != std::string::npos) {
      piece = piece.substr(first, piece.find_last_not_of(" \t") - first + 1);
      out.push_back(piece);
    }
    start = end + 1;
  }
  return out;
}

std::vector<double> spaced(double lo, double hi, std::int64_t n, Spacing spacing) {
  std::vector<double> v;
  if (n == 1) return {lo};
  for (std::int64_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    v.push_back(spacing == Spacing::linear ? lo + f * (hi - lo) : lo * std::pow(hi / lo, f));
  }
  v.back() = hi;  // exact end point
  return v;
}

}  // namespace

std::string_view parameter_name(ControlParameter parameter) { return name_in(control_parameter_names, parameter); }
std::string_view parameter_scene_key(ControlParameter parameter) {
  return parameter == ControlParameter::pressure ? "load.pressure" : "load.energy";
}

SweepSpec read_sweep_spec(Config& config, const std::filesystem::path& spec_file) {
  SweepSpec s;
  s.spec_file = spec_file;
  const std::string scene = config.text("scene.file", "");
  if (scene.empty()) throw InputError(config.source() + ": key 'scene.file' is required (the base scene TOML)");
  s.base_scene =
      std::filesystem::path(scene).is_absolute() ? std::filesystem::path(scene) : spec_file.parent_path() / scene;
  s.scene_set = split_assignments(config.text("scene.set", ""));

  auto& g = s.grid;
  g.parameter = config.choose("control.parameter", control_parameter_names, ControlParameter::energy);
  constexpr EnumNames<Spacing, 2> spacing_names{{{"linear", Spacing::linear}, {"log", Spacing::log}}};
  g.spacing = config.choose("control.spacing", spacing_names, Spacing::linear);
  const NumberRange range = g.spacing == Spacing::log ? NumberRange::positive() : NumberRange::non_negative();
  g.min = config.required_number("control.min", range);
  g.max = config.required_number("control.max", {g.min, NumberRange::inf, false, false});
  g.points = config.integer("control.points", 10, 1, 100000);
  if (g.points == 1 && g.max != g.min) {
    throw InputError(config.source() + ": control.points = 1 needs control.min == control.max (got " +
                     shortest_decimal(g.min) + " and " + shortest_decimal(g.max) + ")");
  }
  if (config.contains("refine.center") || config.contains("refine.points") || config.contains("refine.half_width")) {
    g.refine_center = config.required_number("refine.center", NumberRange::positive());
    g.refine_half_width = config.required_number("refine.half_width", {0.0, g.refine_center, true, false});
    g.refine_points = config.integer("refine.points", 5, 2, 100000);
  }
  s.seed_count = config.integer("seeds.count", 1, 1, 1'000'000);
  s.first_seed = static_cast<std::uint64_t>(
      config.integer("seeds.first", 1, 0, std::numeric_limits<std::int64_t>::max() - s.seed_count));
  // "auto" (the default): the runner gives each task the cores that the running tasks leave.
  if (!config.contains("run.threads") || config.is_text("run.threads")) {
    const std::array<std::string, 1> automatic{"auto"};
    config.choice("run.threads", "auto", automatic);
    s.threads = 0;
  } else {
    s.threads = config.integer("run.threads", 1, 1, 1024);
  }
  // Each piece is KEY=VALUE (trimmed by split_assignments), and not of a key that the sweep sets
  // for every task, the control value or the seed: that would be overridden without a word (the
  // tasks would not be what the file says).
  for (const auto& a : s.scene_set) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(config.source() + ": scene.set: '" + a + "' is not KEY=VALUE");
    }
    const std::string key = a.substr(0, a.find_last_not_of(" \t", eq - 1) + 1);
    if (key == parameter_scene_key(g.parameter) || key == "seed") {
      throw InputError(config.source() + ": scene.set: '" + a + "' sets what the sweep sets for every task (" +
                       (key == "seed" ? "use seeds.first and seeds.count" : "use control.min, control.max") + ")");
    }
  }
  config.finish();
  s.resolved = config.resolved();
  return s;
}

SweepSpec read_sweep_spec(const std::filesystem::path& spec_file) {
  Config config = Config::from_file(spec_file);
  return read_sweep_spec(config, spec_file);
}

std::vector<double> control_values(const ControlGrid& grid) {
  std::vector<double> v = spaced(grid.min, grid.max, grid.points, grid.spacing);
  if (grid.refine_points > 0) {
    const auto r = spaced(grid.refine_center - grid.refine_half_width, grid.refine_center + grid.refine_half_width,
                          grid.refine_points, Spacing::linear);
    v.insert(v.end(), r.begin(), r.end());
  }
  v.insert(v.end(), grid.added.begin(), grid.added.end());
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || std::abs(x - out.back()) > 1e-12 * std::max(std::abs(x), 1.0)) out.push_back(x);
  }
  return out;
}

}  // namespace shellfrag::sweep
