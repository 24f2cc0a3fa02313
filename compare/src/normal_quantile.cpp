#include "shellfrag/compare/normal_quantile.hpp"

#include <cmath>
#include <numbers>

namespace shellfrag {

// Bisection on erfc(z / sqrt 2) = 1 - confidence, not GSL's inverse: the same bits as the
// intervals written before this function was shared (GSL's differs in the last digit).
double two_sided_normal_quantile(double confidence) {
  double lo = 0.0;
  double hi = 10.0;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::numbers::sqrt2) > 1.0 - confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace shellfrag
