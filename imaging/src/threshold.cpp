#include "shellfrag/imaging/threshold.hpp"

#include <cstddef>

namespace shellfrag::imaging {

std::optional<int> otsu_threshold(std::span<const std::uint64_t> histogram) {
  const std::size_t levels = histogram.size();
  long double n = 0, sum = 0;
  std::size_t occupied = 0;
  for (std::size_t i = 0; i < levels; ++i) {
    if (histogram[i] == 0) continue;
    ++occupied;
    n += static_cast<long double>(histogram[i]);
    sum += static_cast<long double>(i) * static_cast<long double>(histogram[i]);
  }
  if (occupied < 2) return std::nullopt;
  // Between-class variance times n^2: (sum0 n - sum n0)^2 / (n0 (n - n0)), exact in long double
  // for 16-bit images of up to ~10^9 pixels.
  long double n0 = 0, sum0 = 0, best = -1;
  std::size_t first = 0, last = 0;
  bool in_run = false;  // the previous t belonged to the current run of maxima
  for (std::size_t t = 0; t + 1 < levels; ++t) {
    n0 += static_cast<long double>(histogram[t]);
    sum0 += static_cast<long double>(t) * static_cast<long double>(histogram[t]);
    if (n0 == 0 || n0 == n) continue;
    const long double d = sum0 * n - sum * n0;
    const long double between = d * d / (n0 * (n - n0));
    if (between > best * (1 + 1e-15L)) {
      best = between;
      first = last = t;
      in_run = true;
    } else if (in_run && between >= best * (1 - 1e-15L)) {
      last = t;
    } else {
      in_run = false;
    }
  }
  return static_cast<int>((first + last) / 2);
}

}  // namespace shellfrag::imaging
