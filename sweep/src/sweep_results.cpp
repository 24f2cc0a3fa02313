#include "shellfrag/sweep/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>

#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/io/h5.hpp"
#include "shellfrag/sim/run_file.hpp"

namespace shellfrag::sweep {

SweepResults read_sweep_results(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": not a folder");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".h5" && name.rfind(".tmp-", 0) != 0) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  SweepResults out;
  std::map<std::string, std::pair<double, std::uint64_t>> expected;  // listed file -> control, seed
  const auto index_path = dir / "sweep.json";
  if (std::filesystem::exists(index_path)) {
    std::ifstream in(index_path, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const JsonValue index = parse_json(text, index_path.string());
    // Every listed task whatever its status there: the index is its last writer's view, and
    // shards running at once each list the others' tasks as pending. A listed file counts
    // when it is complete (run file and its XDMF sidecar, renamed last) and its scene has the
    // listed control value and seed (checked below).
    std::vector<std::filesystem::path> listed;
    try {
      for (const auto& task : index["tasks"].array()) {
        const auto path = dir / task["name"].string();
        if (std::filesystem::exists(path) && std::filesystem::exists(sim::xdmf_path(path))) {
          listed.push_back(path);
          expected[path.string()] = {task["control"].number(), static_cast<std::uint64_t>(task["seed"].number())};
        } else {
          ++out.missing_tasks;
        }
      }
    } catch (const InputError& e) {  // valid JSON of another layout: name the file
      throw InputError(index_path.string() + ": not a sweep index (" + e.what() +
                       "); rerun shellfrag sweep to rewrite it, or remove it to analyse every run file");
    }
    std::sort(listed.begin(), listed.end());
    out.skipped_files =
        files.size() - static_cast<std::size_t>(std::count_if(files.begin(), files.end(), [&](const auto& f) {
          return std::binary_search(listed.begin(), listed.end(), f);
        }));
    files = std::move(listed);
    out.from_index = true;
  }
  std::string first;
  for (const auto& path : files) {
    const h5::File file = h5::File::open_read(path);
    if (!file.has("parameters") || !file.has("fragments")) {
      ++out.skipped_files;
      continue;
    }
    const auto scene_text = file.open_group("parameters").string_attribute("scene");
    if (!scene_text) throw InputError(path.string() + ": /parameters has no 'scene' attribute");
    Config config = Config::from_string(*scene_text, path.string() + ":/parameters@scene");
    const sim::Scene scene = sim::read_scene(config);
    SweepEvent e;
    e.file = path;
    e.seed = scene.seed;
    const MassSample sample = read_mass_sample(file.open_group("fragments"));
    e.masses = sample.masses;
    e.total_mass = sample.total_mass;
    e.resolution_limit = sample.resolution_limit;
    if (scene.loading == sim::Loading::pressure) {
      e.control = scene.pressure;
    } else {
      e.control = scene.energy > 0 ? scene.energy : 0.5 * e.total_mass * scene.velocity * scene.velocity;
    }
    if (const auto it = expected.find(path.string());
        it != expected.end() &&
        (std::abs(it->second.first - e.control) > 1e-12 * std::abs(e.control) || it->second.second != e.seed)) {
      ++out.mismatched_files;  // another task's file under this name (e.g. an earlier grid)
      continue;
    }
    if (out.events.empty()) {
      out.loading = scene.loading;
      out.nodes = scene.nodes;
      first = path.string();
    } else if (scene.loading != out.loading || scene.nodes != out.nodes) {
      throw InputError(path.string() + ": load kind or mesh.nodes differ from " + first +
                       " (one sweep per criticality analysis)");
    }
    out.events.push_back(std::move(e));
  }
  if (out.events.empty()) throw InputError(dir.string() + ": no run files (*.h5 with /parameters and /fragments)");
  std::sort(out.events.begin(), out.events.end(), [](const SweepEvent& a, const SweepEvent& b) {
    return a.control != b.control ? a.control < b.control : a.seed < b.seed;
  });
  return out;
}

}  // namespace shellfrag::sweep
