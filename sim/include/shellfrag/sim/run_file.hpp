#pragma once
// The run file of a simulation: HDF5 following H5MD 1.1 plus the fragment-mass sample, and
// an XDMF sidecar (same name, .xdmf) so that ParaView opens the mesh with the fragment id
// per triangle. Both are written to temporary names and renamed. Layout: README.md,
// section "Simulation" ("Run file layout").
#include <filesystem>
#include <string>
#include <string_view>

#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::sim {

struct RunInfo {
  std::string resolved_scene;  // TOML text of every key with the value used
  std::string scene_file;      // where it came from
  std::string command;         // the command line, shell-quoted
  std::uint64_t seed = 0;
  int threads = 1;
};

// The fragment-mass sample of a run: masses [kg], total_mass = M_tot, resolution_limit =
// the smallest node mass (a single node is the smallest fragment there can be).
MassSample fragment_sample(const SimulationResult& result, const RunInfo& info);

// Writes `path` (the .h5) and its sidecar `path` with extension .xdmf.
void write_run_file(const std::filesystem::path& path, const SimulationResult& result, const RunInfo& info);

std::filesystem::path xdmf_path(const std::filesystem::path& run_file);

// UsageError naming the output unless it ends in .h5 or .hdf5 (the sidecar takes .xdmf), for
// every writer of run files (the command's -o, Python's output=).
void require_run_file_name(const std::filesystem::path& path, std::string_view named_as);

}  // namespace shellfrag::sim
