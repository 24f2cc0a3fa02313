#pragma once
// Helpers of the sweep tests: a tiny sweep spec and the deterministic content of a run folder.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "shellfrag/io/h5.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::testing {

// A sweep of tiny impact runs (N = 150, short times): 4 energies x 2 seeds, a few ms each.
inline std::string tiny_sweep_toml(const std::string& extra_set = "", int points = 4, int seeds = 2) {
  return "[scene]\nfile = '" + std::string(SHELLFRAG_SOURCE_DIR) +
         "/data/scenes/impact-small.toml'\n"
         "set = 'mesh.nodes=150; time.max_time=0.003; time.quiet_time=0.001; output.observe_every=20" +
         extra_set +
         "'\n[control]\nparameter = 'energy'\nmin = 200.0\nmax = 2000.0\npoints = " + std::to_string(points) +
         "\n[seeds]\ncount = " + std::to_string(seeds) + "\n";
}

// What must be equal between two runs of the same task, whatever ran them: the resolved scene,
// seed, fragment masses, broken springs in order and final positions (not wall times,
// thread counts or command lines).
struct RunContent {
  std::string scene;
  std::vector<std::int64_t> seed;
  std::vector<double> masses, final_position;
  std::vector<std::int64_t> breaks;
  friend bool operator==(const RunContent&, const RunContent&) = default;
};

inline std::map<std::string, RunContent> run_contents(const std::filesystem::path& dir) {
  std::map<std::string, RunContent> out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    // Run files only: not the temporaries a killed writer leaves (".tmp-<pid>-<n>-<name>").
    if (entry.path().extension() != ".h5" || entry.path().filename().string().rfind(".tmp-", 0) == 0) continue;
    const h5::File file = h5::File::open_read(entry.path());
    RunContent c;
    const auto parameters = file.open_group("parameters");
    c.scene = parameters.string_attribute("scene").value_or("");
    c.seed = parameters.int64_attribute_values("seed").value_or(std::vector<std::int64_t>{});
    c.masses = file.read_doubles("fragments/mass");
    c.final_position = file.read_doubles("particles/shell/final_position");
    c.breaks = file.read_int64("breaks/spring");
    out[entry.path().filename().string()] = std::move(c);
  }
  return out;
}

}  // namespace shellfrag::testing
