#pragma once
// Keyword settings from Python as our configuration's "key=value" overrides (the package turns
// keyword arguments and nested dicts into them), so that a Python call is checked by the same
// rules and gives the same messages as the command line's --set.
#include <string>
#include <vector>

#include "shellfrag/core/config.hpp"

namespace shellfrag::python {

// Applies each "key=value" (value in TOML syntax) to `config`; messages name "key=value".
inline void apply_assignments(Config& config, const std::vector<std::string>& assignments) {
  for (const auto& assignment : assignments) config.set(assignment, assignment);
}

}  // namespace shellfrag::python
