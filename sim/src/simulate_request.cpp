#include "shellfrag/sim/simulate_request.hpp"

#include <filesystem>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"

namespace shellfrag::sim {

PreparedRun prepare_run(const SimulateRequest& r) {
  if (r.threads < 1 || r.threads > 1024) {
    throw UsageError("--threads " + std::to_string(r.threads) + ": must be in [1, 1024]");
  }
  Config config = Config::from_file(r.scene_file);
  for (const auto& assignment : r.set) config.set(assignment);
  if (r.seed) config.set("seed=" + std::to_string(*r.seed), "--seed " + std::to_string(*r.seed));
  PreparedRun run{read_scene(config), r.output, {}};
  run.scene.threads = r.threads;
  if (run.output.empty()) run.output = std::filesystem::path(r.scene_file).stem().string() + ".h5";
  require_run_file_name(run.output, "-o");
  refuse_overwriting_inputs({{"scene", r.scene_file}},
                            {{"-o", run.output}, {"-o (its XDMF sidecar)", xdmf_path(run.output)}});
  run.info = {config.resolved(), r.scene_file, r.command, run.scene.seed, r.threads};
  return run;
}

}  // namespace shellfrag::sim
