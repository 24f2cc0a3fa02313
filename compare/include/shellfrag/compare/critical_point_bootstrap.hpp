#pragma once
// Errors of the critical point and exponents by the bootstrap over realizations of disorder.
// Seed s is the same mesh at every control value (the seed places the points), so one
// realization's events are correlated across the grid: each replicate draws the sweep's S
// distinct seeds with replacement ONCE and takes those seeds' events at every control value
// (RealizationResampler); a control value that lacks one of the seeds (or holds one twice)
// draws its own events with replacement instead. The replicate is averaged and
// find_critical_point repeated with the bracket of the original fit held fixed (so that every
// replicate fits the same branch points). The error is the standard deviation over replicates,
// with the 68% percentile interval beside it. With fewer than 2 events at a control value the
// fit uses, every replicate is the data itself: the errors are NaN and `no_error_reason` says
// why (never an error of 0). Replicate r draws from Rng::stream(seed, r).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shellfrag/compare/critical_point.hpp"
#include "shellfrag/compare/random_masses.hpp"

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
  std::size_t failed = 0;       // replicates whose fit threw
  std::string no_error_reason;  // non-empty when the errors are NaN by construction
};

// The seeds of each group (control value) -> per replicate, the indices into each group.
class RealizationResampler {
 public:
  explicit RealizationResampler(const std::vector<std::vector<std::uint64_t>>& group_seeds);
  void draw(Rng& rng, std::vector<std::vector<std::size_t>>& picks) const;
  std::size_t seeds() const { return seeds_.size(); }

 private:
  std::vector<std::uint64_t> seeds_;             // distinct, ascending
  std::vector<std::vector<std::size_t>> index_;  // per group: position of seeds_[i]; empty: fall back
  std::vector<std::size_t> sizes_;
};

inline constexpr const char* kOneSeedReason = "no bootstrap error: 1 seed per control value";

BootstrapSpread spread(std::vector<double> values);

// The error of c: sqrt(bootstrap sd^2 + grid_resolution^2) (critical_point.hpp); NaN when the
// bootstrap has none and the fit no grid step to give.
double critical_error(const CriticalPoint& fit, const CriticalBootstrap& boot);

CriticalBootstrap bootstrap_critical_point(std::span<const EventObservables> events, const CriticalPoint& fit,
                                           const CriticalOptions& options, std::size_t replicates, std::uint64_t seed);

}  // namespace shellfrag
