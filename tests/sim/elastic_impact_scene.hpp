#pragma once
// The scene of the runs that check conservation, stability and the run monitor: a small shell
// hit at 5 m/s, undamped, that never breaks (so that its energy stays in the springs).
#include <cstdint>
#include <string>
#include <utility>

#include "shellfrag/sim/scene.hpp"

namespace shellfrag::testing {

inline sim::Scene elastic_impact_scene(std::string integrator, std::int64_t nodes, std::uint64_t seed,
                                       double max_time) {
  sim::Scene s;
  s.nodes = nodes;
  s.seed = seed;
  s.integrator = std::move(integrator);
  s.loading = sim::Loading::impact;
  s.velocity = 5.0;
  s.damping = 0.0;
  s.breaking_strain = 1e6;  // nothing breaks
  s.max_time = max_time;
  s.quiet_time = 1.0;
  s.observe_every = 5;
  return s;
}

}  // namespace shellfrag::testing
