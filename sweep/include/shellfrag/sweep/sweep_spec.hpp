#pragma once
// A sweep: one base scene, a grid of the control parameter (P0 or E0) times R seeds, each
// point one deterministic simulation (Wittel et al., PRE 71, 016108: the transition and its
// exponents come from sweeping the load over realizations of disorder). Read from TOML through
// core's Config (unknown keys rejected, ranges checked):
//
//   [scene]
//   file = "../scenes/impact-small.toml"   # relative to the sweep file
//   set = "mesh.nodes=1000; time.max_time=0.01"   # optional overrides, `;`-separated KEY=VALUE
//   [control]
//   parameter = "energy"    # "energy" (load.energy, E0 [J]) or "pressure" (load.pressure, P0 [Pa])
//   spacing = "linear"      # or "log"
//   min = 200.0
//   max = 3000.0
//   points = 15             # >= 1 (min == max when 1)
//   [refine]                # optional: denser near a critical point
//   center = 565.0
//   half_width = 150.0      # adds `points` linear values in [center - hw, center + hw]
//   points = 7
//   [seeds]
//   count = 5               # R realizations of disorder, seeds first .. first + R - 1
//   first = 1
//   [run]
//   threads = "auto"        # OpenMP threads per task, or "auto" (the default): the cores
//                           # the running tasks leave (results do not depend on it)
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shellfrag/core/enum_names.hpp"

namespace shellfrag {
class Config;
}

namespace shellfrag::sweep {

enum class ControlParameter { pressure, energy };
// control.parameter (and the sweep index's and match.json's): the scene key load.<name>.
inline constexpr EnumNames<ControlParameter, 2> control_parameter_names{
    {{"energy", ControlParameter::energy}, {"pressure", ControlParameter::pressure}}};
enum class Spacing { linear, log };

struct ControlGrid {
  ControlParameter parameter = ControlParameter::energy;
  Spacing spacing = Spacing::linear;
  double min = 0.0;  // [Pa] or [J]
  double max = 0.0;
  std::int64_t points = 1;
  // Densification near a critical point: `refine_points` linear values in
  // [refine_center - refine_half_width, refine_center + refine_half_width]; 0 = none.
  double refine_center = 0.0;
  double refine_half_width = 0.0;
  std::int64_t refine_points = 0;
  // Further values set by a program, not the TOML (the loads `shellfrag match` adds as it
  // narrows its search), so that they run as tasks of the same folder.
  std::vector<double> added;
};

struct SweepSpec {
  std::filesystem::path spec_file;     // the sweep TOML
  std::filesystem::path base_scene;    // resolved against the sweep file's folder
  std::vector<std::string> scene_set;  // KEY=VALUE overrides of the base scene, in order
  ControlGrid grid;
  std::int64_t seed_count = 1;  // R
  std::uint64_t first_seed = 1;
  std::int64_t threads = 0;  // per task; 0: "auto" (RunOptions)
  std::string resolved;      // TOML text of every sweep key with the value used
};

// Reads and validates (calls config.finish()). InputError naming the key and allowed range.
SweepSpec read_sweep_spec(Config& config, const std::filesystem::path& spec_file);
SweepSpec read_sweep_spec(const std::filesystem::path& spec_file);

// The control values of the grid, ascending, duplicates (relative 1e-12) merged.
std::vector<double> control_values(const ControlGrid& grid);

// "pressure" / "energy", and the scene key each sets ("load.pressure" / "load.energy").
std::string_view parameter_name(ControlParameter parameter);
std::string_view parameter_scene_key(ControlParameter parameter);

}  // namespace shellfrag::sweep
