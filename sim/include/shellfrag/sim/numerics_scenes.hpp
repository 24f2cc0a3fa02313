#pragma once
// The scenes of a work-precision study (shellfrag numerics), all read and validated before
// anything runs, so that a typo in the last file does not cost the studies of the others.
#include <string>
#include <vector>

#include "shellfrag/sim/scene.hpp"

namespace shellfrag::sim {

struct NamedScene {
  std::string file;      // as given
  std::string name;      // the file's stem: names its tables and figure
  std::string resolved;  // every key with the value used (TOML)
  Scene scene;
};

// Each file with the `set` assignments (KEY=VALUE) applied. InputError from reading a scene;
// UsageError when two files have the same stem (their tables would clash).
std::vector<NamedScene> read_numerics_scenes(const std::vector<std::string>& files,
                                             const std::vector<std::string>& set);

}  // namespace shellfrag::sim
