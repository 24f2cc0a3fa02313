#include "shellfrag/sim/integrator.hpp"

namespace shellfrag::sim {

const IntegratorEntry* find_integrator(std::string_view name) {
  for (const auto& entry : integrator_table) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace shellfrag::sim
