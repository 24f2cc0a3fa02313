#pragma once
// Private: KS distance of the tail [i, end) of a SortedMasses against a model given by its
// continuous CDF G(x) = P(M <= x). For discrete data the model is the midpoint-rule
// discretisation P(M = k) = G(k + 1/2) - G(k - 1/2), compared at both ends of every stretch
// where the empirical CDF is flat (as for the exact discrete power law).
#include <algorithm>
#include <cmath>

#include "shellfrag/compare/power_law_fit.hpp"

namespace shellfrag::detail {

// The walk every KS distance of a tail makes: for each distinct value k in [i, end), of the `nt`
// masses of the tail, `distance(k, before, after)` compares the model with the empirical CDF just
// below value[k] (`before`) and at it (`after`); the largest distance is returned.
template <class Distance>
double max_over_empirical_steps(const SortedMasses& s, std::size_t i, std::size_t end, double nt, Distance&& distance) {
  double below = 0.0;
  double d = 0.0;
  for (std::size_t k = i; k < end; ++k) {
    const double before = below / nt;
    below += static_cast<double>(s.count(k));
    const double after = below / nt;
    d = std::max(d, distance(k, before, after));
  }
  return d;
}

template <class Cdf>
double ks_tail(const SortedMasses& s, std::size_t i, std::size_t end, MassKind kind, Cdf&& cdf) {
  const double nt = static_cast<double>(s.at_or_above[i] - (end < s.distinct() ? s.at_or_above[end] : 0));
  return max_over_empirical_steps(s, i, end, nt, [&](std::size_t k, double before, double after) {
    if (kind == MassKind::continuous) {
      const double f = cdf(s.value[k]);
      return std::max(f - before, after - f);
    }
    return std::max(std::fabs(cdf(s.value[k] - 0.5) - before), std::fabs(cdf(s.value[k] + 0.5) - after));
  });
}

// ln((e^y - 1) / y), accurate for all y (0 at y = 0).
inline double log_expm1_ratio(double y) {
  if (y == 0.0) return 0.0;
  if (y > 0.0) return y + std::log(-std::expm1(-y)) - std::log(y);
  return std::log(-std::expm1(y)) - std::log(-y);
}

}  // namespace shellfrag::detail
