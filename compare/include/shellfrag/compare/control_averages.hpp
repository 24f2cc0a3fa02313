#pragma once
// Per control value of a load sweep (P0 or E0), the averages over its events (seeds) of the
// observables Wittel et al. (PRE 71, 016108, 2005) follow across the transition: the largest
// and second-largest fragment over the total mass, the average mass M2/M1 (moments without the
// largest fragment, fragment_moments.hpp) and the fragment count, each with its standard error
// sd / sqrt(events).
#include <cstdint>
#include <span>
#include <vector>

#include "shellfrag/compare/fragment_moments.hpp"

namespace shellfrag {

// One break-up event of a sweep (one run file). Masses of the average are over the total mass.
struct EventObservables {
  double control = 0.0;  // P0 [Pa] or E0 [J]
  std::uint64_t seed = 0;
  double largest_fraction = 0.0;  // Mmax / Mtot
  double second_fraction = 0.0;   // M2nd / Mtot
  double average_mass = 0.0;      // (M2 / M1) / Mtot; NaN for an unbroken body (one fragment)
  double fragments = 0.0;         // count
};

// From the fragment masses of one event (InputError for bad masses, see event_moments).
EventObservables event_observables(double control, std::uint64_t seed, std::span<const double> masses,
                                   double total_mass);

struct ControlAverage {
  double control = 0.0;
  std::size_t events = 0;
  MeanWithError largest_fraction;
  MeanWithError second_fraction;
  MeanWithError average_mass;  // over the events that broke (finite M2/M1)
  MeanWithError fragments;
};

// Groups events by control value (exactly equal values), ascending.
std::vector<ControlAverage> control_averages(std::span<const EventObservables> events);

}  // namespace shellfrag
