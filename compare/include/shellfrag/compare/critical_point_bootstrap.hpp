#pragma once
// Errors of the critical point and exponents by the bootstrap over realizations of disorder:
// each replicate draws, for every control value, as many events as it has with replacement
// from its own events (seeds), averages them and repeats find_critical_point with the bracket
// of the original fit held fixed (so that every replicate fits the same branch points). The
// error is the standard deviation over replicates, with the 68% percentile interval beside it.
// Replicate r draws from Rng::stream(seed, r): the same answer for any thread count.
#include <cstdint>
#include <span>

#include "shellfrag/compare/critical_point.hpp"

namespace shellfrag {

struct BootstrapSpread {
  double sd = std::numeric_limits<double>::quiet_NaN();
  double low = std::numeric_limits<double>::quiet_NaN();   // 16th percentile
  double high = std::numeric_limits<double>::quiet_NaN();  // 84th percentile
  std::size_t replicates = 0;                              // with a finite value
};

struct CriticalBootstrap {
  BootstrapSpread critical, alpha, beta, gamma, gamma_below;
  std::size_t replicates = 0;
  std::size_t failed = 0;  // replicates whose fit threw
};

BootstrapSpread spread(std::vector<double> values);

CriticalBootstrap bootstrap_critical_point(std::span<const EventObservables> events, const CriticalPoint& fit,
                                           const CriticalOptions& options, std::size_t replicates, std::uint64_t seed);

}  // namespace shellfrag
