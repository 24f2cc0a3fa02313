#include "shellfrag/sim/fragments.hpp"

#include <algorithm>
#include <numeric>

namespace shellfrag::sim {
namespace {

std::int32_t find_root(std::vector<std::int32_t>& parent, std::int32_t a) {
  while (parent[static_cast<std::size_t>(a)] != a) {
    auto& p = parent[static_cast<std::size_t>(a)];
    p = parent[static_cast<std::size_t>(p)];  // path halving
    a = p;
  }
  return a;
}

}  // namespace

Fragments find_fragments(std::span<const std::int32_t> spring_i, std::span<const std::int32_t> spring_j,
                         std::span<const std::uint8_t> intact, std::span<const double> node_mass) {
  const std::size_t n = node_mass.size();
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t s = 0; s < spring_i.size(); ++s) {
    if (intact[s] == 0) continue;
    const std::int32_t a = find_root(parent, spring_i[s]), b = find_root(parent, spring_j[s]);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);  // root = lowest node
  }
  // Components in order of their lowest node, then sorted by decreasing mass (stable).
  std::vector<std::int32_t> component(n, -1);
  std::vector<double> mass;
  std::vector<std::int64_t> count;
  for (std::size_t i = 0; i < n; ++i) {
    const auto root = static_cast<std::size_t>(find_root(parent, static_cast<std::int32_t>(i)));
    if (component[root] < 0) {
      component[root] = static_cast<std::int32_t>(mass.size());
      mass.push_back(0.0);
      count.push_back(0);
    }
    component[i] = component[root];
    mass[static_cast<std::size_t>(component[i])] += node_mass[i];
    ++count[static_cast<std::size_t>(component[i])];
  }
  std::vector<std::int32_t> order(mass.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return mass[static_cast<std::size_t>(a)] > mass[static_cast<std::size_t>(b)];
  });
  std::vector<std::int32_t> rank(mass.size());
  Fragments result;
  for (std::size_t r = 0; r < order.size(); ++r) {
    rank[static_cast<std::size_t>(order[r])] = static_cast<std::int32_t>(r);
    result.mass.push_back(mass[static_cast<std::size_t>(order[r])]);
    result.node_count.push_back(count[static_cast<std::size_t>(order[r])]);
  }
  result.node_fragment.resize(n);
  for (std::size_t i = 0; i < n; ++i) result.node_fragment[i] = rank[static_cast<std::size_t>(component[i])];
  return result;
}

}  // namespace shellfrag::sim
