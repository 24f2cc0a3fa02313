#include "shellfrag/compare/mass_range.hpp"

#include <algorithm>
#include <vector>

#include "shellfrag/compare/mass_sample.hpp"

namespace shellfrag {

MassRange mass_range(std::span<const double> masses) {
  std::vector<double> sorted(masses.begin(), masses.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return {sorted.front(), median, sorted.back(), sum_of_masses(masses)};
}

}  // namespace shellfrag
