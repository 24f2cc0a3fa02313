#include "shellfrag/compare/realization_jumps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "shellfrag/compare/critical_point.hpp"

namespace shellfrag {

RealizationJumps realization_jumps(std::span<const EventObservables> events, double max_step) {
  std::map<std::uint64_t, std::vector<std::pair<double, double>>> by_seed;  // seed -> (control, Mmax/Mtot)
  for (const auto& e : events) by_seed[e.seed].emplace_back(e.control, e.largest_fraction);
  RealizationJumps r;
  r.seeds = by_seed.size();
  std::vector<double> drops;
  for (auto& [seed, points] : by_seed) {
    std::sort(points.begin(), points.end());
    std::vector<double> x, y;
    for (const auto& [control, largest] : points) {
      x.push_back(control);
      y.push_back(largest);
    }
    const WindowDrop window = largest_window_drop(x, y, max_step);
    if (std::isfinite(window.drop)) drops.push_back(window.drop);
  }
  r.drop = mean_with_error(drops);
  r.largest = drops.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(drops.begin(), drops.end());
  return r;
}

}  // namespace shellfrag
