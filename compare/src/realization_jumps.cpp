#include "shellfrag/compare/realization_jumps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace shellfrag {

RealizationJumps realization_jumps(std::span<const EventObservables> events, double max_step) {
  std::map<std::uint64_t, std::vector<std::pair<double, double>>> by_seed;  // seed -> (control, Mmax/Mtot)
  for (const auto& e : events) by_seed[e.seed].emplace_back(e.control, e.largest_fraction);
  RealizationJumps r;
  r.seeds = by_seed.size();
  std::vector<double> drops;
  for (auto& [seed, points] : by_seed) {
    std::sort(points.begin(), points.end());
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t k = i + 1; k < points.size(); ++k) {
        const double mid = 0.5 * (points[i].first + points[k].first);
        if (points[k].first - points[i].first > max_step * std::abs(mid)) break;
        best = std::max(best, points[i].second - points[k].second);
      }
    }
    if (std::isfinite(best)) drops.push_back(best);
  }
  r.drop = mean_with_error(drops);
  r.largest = drops.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(drops.begin(), drops.end());
  return r;
}

}  // namespace shellfrag
