#pragma once
// The task list of a sweep: control values x seeds, each one scene resolved exactly as
// `shellfrag simulate` resolves it (base scene, overrides, control value, seed), and a file
// name made from the parameters and the seed, e.g. "energy-400_seed-3.h5" (shortest
// round-trip decimal of the value, so that names are unique and reproducible).
#include <cstdint>
#include <string>
#include <vector>

#include "shellfrag/sim/scene.hpp"
#include "shellfrag/sweep/sweep_spec.hpp"

namespace shellfrag::sweep {

struct SweepTask {
  std::size_t index = 0;  // position in the full list (control ascending, then seed)
  double control = 0.0;   // P0 [Pa] or E0 [J]
  std::uint64_t seed = 0;
  std::string name;            // run file name, "<parameter>-<value>_seed-<seed>.h5"
  std::string resolved_scene;  // TOML stored in the run file's /parameters@scene
  std::string scene_file;      // the base scene (stored as /parameters@scene_file)
  sim::Scene scene;
};

std::string task_file_name(ControlParameter parameter, double control, std::uint64_t seed);

// All tasks of the spec. InputError when the base scene cannot be read, its load kind does not
// match the control parameter, or an override or control value is out of range.
std::vector<SweepTask> plan_tasks(const SweepSpec& spec);

// Shard `i` of `n` (1-based, i in [1, n]): tasks whose index is i - 1 modulo n (round robin,
// so that every shard gets low and high loads alike).
struct Shard {
  std::int64_t index = 1;
  std::int64_t count = 1;
};
// Parses "i/n"; UsageError unless 1 <= i <= n.
Shard parse_shard(std::string_view text);
bool in_shard(const SweepTask& task, const Shard& shard);

}  // namespace shellfrag::sweep
