#include "shellfrag/sim/stop_rule.hpp"

#include <algorithm>
#include <cstddef>

namespace shellfrag::sim {

StrainTrend strain_trend(std::span<const double> time, std::span<const double> max_strain, double now,
                         double quiet_time) {
  StrainTrend trend;
  const double start = now - quiet_time, middle = now - 0.5 * quiet_time;
  bool first = false, second = false;
  for (std::size_t k = time.size(); k-- > 0 && time[k] >= start;) {
    if (time[k] > now) continue;
    if (time[k] < middle) {
      trend.first_half = first ? std::max(trend.first_half, max_strain[k]) : max_strain[k];
      first = true;
    } else {
      trend.second_half = second ? std::max(trend.second_half, max_strain[k]) : max_strain[k];
      second = true;
    }
  }
  trend.observed = first && second;
  return trend;
}

bool strains_settled(const StrainTrend& trend, double now, double quiet_time, double max_time, double breaking_strain) {
  if (!trend.observed) return false;
  const double rise = trend.second_half - trend.first_half;  // per half window
  if (rise <= 0.0) return true;
  const double halves_left = std::max(0.0, max_time - now) / (0.5 * quiet_time);
  return trend.second_half + rise * halves_left < breaking_strain;
}

}  // namespace shellfrag::sim
