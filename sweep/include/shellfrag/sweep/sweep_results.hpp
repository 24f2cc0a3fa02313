#pragma once
// The results of a sweep folder for the criticality analysis: the run files of the tasks the
// folder's index sweep.json lists, WHATEVER status it gives them (the index is its last
// writer's view: shards running at once list each other's tasks as pending), each counted when
// complete (the run file and its XDMF sidecar exist) and its scene has the listed control value
// and seed; listed tasks without a complete file are counted as missing; other run files in the
// folder (e.g. from an earlier grid) are counted and left out. Without an index, every run file
// (*.h5 with a /parameters group); per file its control value read from the scene stored in the file
// (load.pressure, or load.energy; E0 = M_tot v0^2 / 2 when the scene gave a velocity) and its
// /fragments sample. Files of other kinds are skipped and counted; run files that do not share
// the load kind and mesh size of the first one are an error (one sweep per analysis).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shellfrag/sim/scene.hpp"

namespace shellfrag::sweep {

struct SweepEvent {
  std::filesystem::path file;
  double control = 0.0;  // P0 [Pa] or E0 [J]
  std::uint64_t seed = 0;
  std::vector<double> masses;  // [kg]
  double total_mass = 0.0;     // [kg]
  double resolution_limit = 0.0;
};

struct SweepResults {
  sim::Loading loading = sim::Loading::pressure;
  std::int64_t nodes = 0;
  std::vector<SweepEvent> events;    // sorted by control, then seed
  std::size_t skipped_files = 0;     // .h5 files that are not run files, or not in the index
  bool from_index = false;           // the file list came from sweep.json
  std::size_t missing_tasks = 0;     // listed tasks without a complete run file (still running, failed)
  std::size_t mismatched_files = 0;  // listed names whose scene has another control value or seed
};

// InputError when the folder is missing or holds no run file, or for mixed sweeps.
SweepResults read_sweep_results(const std::filesystem::path& dir);

}  // namespace shellfrag::sweep
