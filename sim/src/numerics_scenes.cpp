#include "shellfrag/sim/numerics_scenes.hpp"

#include <filesystem>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag::sim {

std::vector<NamedScene> read_numerics_scenes(const std::vector<std::string>& files,
                                             const std::vector<std::string>& set) {
  std::vector<NamedScene> scenes;
  for (const auto& file : files) {
    Config config = Config::from_file(file);
    for (const auto& assignment : set) config.set(assignment);
    Scene scene = read_scene(config);
    scenes.push_back({file, std::filesystem::path(file).stem().string(), config.resolved(), std::move(scene)});
  }
  for (std::size_t a = 0; a < scenes.size(); ++a) {
    for (std::size_t b = a + 1; b < scenes.size(); ++b) {
      if (scenes[a].name == scenes[b].name) {
        throw UsageError("two scenes named '" + scenes[a].name + "' (their tables would clash)");
      }
    }
  }
  return scenes;
}

}  // namespace shellfrag::sim
