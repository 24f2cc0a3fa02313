#pragma once
// Where a sample's masses lie, for a description of the file (shellfrag info).
#include <span>

namespace shellfrag {

struct MassRange {
  double min = 0, median = 0, max = 0;
  double sum = 0;  // sum_of_masses
};

// The masses must not be empty; the median of an even count is the mean of the middle two.
MassRange mass_range(std::span<const double> masses);

}  // namespace shellfrag
