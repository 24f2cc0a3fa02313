#pragma once
// How abruptly each realization of disorder breaks: for every seed of a sweep, the largest
// drop of its own Mmax/Mtot between two of its control values at most max_step apart
// (relative to their midpoint, as the transition criterion of critical_point.hpp). Averaged
// over seeds it is about 1 when every shell jumps from whole to shattered (abrupt), whatever
// the seed-to-seed spread of where it jumps, and small when each shell comes apart gradually
// (continuous). The seed average <Mmax/Mtot> cannot tell the two apart near a jump that
// moves from seed to seed: its drop is rounded over the spread (finite size).
#include <cstddef>
#include <span>

#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/compare/fragment_moments.hpp"

namespace shellfrag {

struct RealizationJumps {
  MeanWithError drop;     // over the seeds with two control values within max_step (count = those seeds)
  double largest = 0.0;   // the largest single drop of any seed
  std::size_t seeds = 0;  // distinct seeds in the events
};

RealizationJumps realization_jumps(std::span<const EventObservables> events, double max_step);

}  // namespace shellfrag
