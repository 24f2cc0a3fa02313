#pragma once
// What `shellfrag simulate` is asked for, checked and resolved before the run starts: the
// scene with its overrides, the run file's name, and what the run file records about both.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shellfrag/sim/run_file.hpp"
#include "shellfrag/sim/scene.hpp"

namespace shellfrag::sim {

struct SimulateRequest {
  std::string scene_file;
  std::string output;                // "": SCENE-NAME.h5 in the current folder
  std::vector<std::string> set;      // KEY=VALUE overrides of the scene
  std::optional<std::int64_t> seed;  // signed: "--seed -1" is refused by the scene, not wrapped
  int threads = 1;                   // [1, 1024]
  std::string command;               // the command line, stored in the run file
};

struct PreparedRun {
  Scene scene;
  std::string output;  // the run file to write
  RunInfo info;
};

// UsageError for --threads out of range, a run file name that is not .h5 or one that would
// overwrite the scene; InputError naming key and range for a bad scene.
PreparedRun prepare_run(const SimulateRequest& request);

}  // namespace shellfrag::sim
