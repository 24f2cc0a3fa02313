#pragma once
// When is a run's state final? The old rule "no spring broke for quiet_time" also ends a run
// whose shell is still creeping towards eps_c (a strongly damped pressure load: nothing breaks
// in the first quiet_time seconds, then everything does). time.stop = "final" adds a look at
// the strains: over the quiet window [now - quiet_time, now], let s1 be the largest strain of
// an intact spring in its first half and s2 in its second half. The state is final when
//   s2 <= s1                                    (strains not rising: decaying or steady), or
//   s2 + (s2 - s1) (max_time - now) / (quiet_time / 2) < eps_c
//                                               (at the present pace nothing breaks before max_time).
// Rising strains that would reach eps_c before max_time keep the run going.
#include <span>

namespace shellfrag::sim {

struct StrainTrend {
  double first_half = 0.0;   // s1
  double second_half = 0.0;  // s2
  bool observed = false;     // both halves hold at least one observation
};

// s1 and s2 from the observations (time [s], largest intact strain) of the window ending at now.
StrainTrend strain_trend(std::span<const double> time, std::span<const double> max_strain, double now,
                         double quiet_time);

// The rule above; a window without samples in both halves is not final (simulate() samples
// the strains 16 times per quiet window).
bool strains_settled(const StrainTrend& trend, double now, double quiet_time, double max_time, double breaking_strain);

}  // namespace shellfrag::sim
