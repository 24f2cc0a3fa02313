#pragma once
// Fragments: connected components of nodes over intact springs (union-find); a single node
// is the smallest fragment (PRE 71, 016108: "fragments are sets of nodes connected by
// intact springs").
#include <cstdint>
#include <span>
#include <vector>

namespace shellfrag::sim {

struct Fragments {
  std::vector<std::int32_t> node_fragment;  // per node: fragment id, 0 = heaviest
  std::vector<double> mass;                 // per fragment [kg], decreasing (ties: lowest node first)
  std::vector<std::int64_t> node_count;     // per fragment
};

// Fragment ids are ordered by decreasing mass, ties by the lowest node index: deterministic.
Fragments find_fragments(std::span<const std::int32_t> spring_i, std::span<const std::int32_t> spring_j,
                         std::span<const std::uint8_t> intact, std::span<const double> node_mass);

}  // namespace shellfrag::sim
