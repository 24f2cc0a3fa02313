#include "shellfrag/sweep/sweep_task.hpp"

#include <charconv>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::sweep {

std::string task_file_name(ControlParameter parameter, double control, std::uint64_t seed) {
  return std::string(parameter_name(parameter)) + "-" + shortest_decimal(control) + "_seed-" + std::to_string(seed) +
         ".h5";
}

std::vector<SweepTask> plan_tasks(const SweepSpec& spec) {
  std::vector<SweepTask> tasks;
  const std::string key(parameter_scene_key(spec.grid.parameter));
  for (double control : control_values(spec.grid)) {
    for (std::int64_t r = 0; r < spec.seed_count; ++r) {
      SweepTask t;
      t.index = tasks.size();
      t.control = control;
      t.seed = spec.first_seed + static_cast<std::uint64_t>(r);
      t.name = task_file_name(spec.grid.parameter, control, t.seed);
      // The same steps as `shellfrag simulate SCENE --set ... --seed N`.
      Config config = Config::from_file(spec.base_scene);
      for (const auto& a : spec.scene_set) config.set(a);
      if (spec.grid.parameter == ControlParameter::energy && config.contains("load.velocity")) {
        throw InputError(spec.spec_file.string() + ": an energy sweep needs a base scene with load.energy, but " +
                         spec.base_scene.string() + " sets load.velocity");
      }
      // The load kind first: a control key the base scene's kind does not read would otherwise
      // be reported as an unknown key.
      const sim::Loading loading = config.choose("load.kind", sim::loading_names, sim::Loading::pressure);
      if ((loading == sim::Loading::pressure) != (spec.grid.parameter == ControlParameter::pressure)) {
        throw InputError(spec.spec_file.string() + ": control.parameter = '" +
                         std::string(parameter_name(spec.grid.parameter)) + "' but the base scene " +
                         spec.base_scene.string() + " has load.kind = '" + std::string(sim::loading_name(loading)) +
                         "'");
      }
      config.set(key + "=" + shortest_decimal(control));
      config.set("seed=" + std::to_string(t.seed));
      t.scene = sim::read_scene(config);
      t.scene.threads = spec.threads > 0 ? spec.threads : 1;  // "auto": the runner decides at the start
      t.resolved_scene = config.resolved();
      t.scene_file = spec.base_scene.string();
      tasks.push_back(std::move(t));
    }
  }
  return tasks;
}

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  Shard s{0, 0};
  const auto bad = [&] {
    return UsageError("--shard " + std::string(text) + ": expected I/N with 1 <= I <= N (e.g. 2/8)");
  };
  if (slash == std::string_view::npos) throw bad();
  const auto a = std::from_chars(text.data(), text.data() + slash, s.index);
  const auto b = std::from_chars(text.data() + slash + 1, text.data() + text.size(), s.count);
  if (a.ec != std::errc{} || a.ptr != text.data() + slash || b.ec != std::errc{} ||
      b.ptr != text.data() + text.size() || s.count < 1 || s.index < 1 || s.index > s.count) {
    throw bad();
  }
  return s;
}

bool in_shard(const SweepTask& task, const Shard& shard) {
  return static_cast<std::int64_t>(task.index % static_cast<std::size_t>(shard.count)) == shard.index - 1;
}

}  // namespace shellfrag::sweep
