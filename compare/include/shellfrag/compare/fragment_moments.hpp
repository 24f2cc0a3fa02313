#pragma once
// The moments of Wittel et al. (PRE 71, 016108, 2005) for one break-up event (one sample):
// M_k = sum_m m^k n(m) - Mmax^k, the moments without the largest fragment (removed once, also
// when two fragments share the largest mass); the average mass M2/M1; the largest and the
// second-largest fragment over the total mass of the body. Their averages over events come
// with standard errors sd / sqrt(events) (sd with n - 1).
#include <cstddef>
#include <span>

namespace shellfrag {

struct EventMoments {
  std::size_t fragments = 0;
  double total_mass = 0.0;
  double m0 = 0.0;                // number of fragments without the largest
  double m1 = 0.0;                // sum m - Mmax
  double m2 = 0.0;                // sum m^2 - Mmax^2
  double average_mass = 0.0;      // M2 / M1; NaN for a single fragment
  double largest = 0.0;           // Mmax
  double second_largest = 0.0;    // 0 for a single fragment
  double largest_fraction = 0.0;  // Mmax / Mtot
  double second_fraction = 0.0;   // M2nd / Mtot
};

// M_k = sum m^k - Mmax^k for any real k (compensated sums).
double event_moment(std::span<const double> masses, double k);

// InputError for an empty sample, bad masses or total_mass <= 0.
EventMoments event_moments(std::span<const double> masses, double total_mass);

struct MeanWithError {
  double mean = 0.0;
  double error = 0.0;     // standard error of the mean; NaN for fewer than 2 values
  std::size_t count = 0;  // events with a finite value
};

// Mean and standard error of the finite values (NaN values, e.g. the average mass of an
// unbroken body, are left out and not counted).
MeanWithError mean_with_error(std::span<const double> values);

struct MomentAverages {
  std::size_t events = 0;
  MeanWithError average_mass;
  MeanWithError largest_fraction;
  MeanWithError second_fraction;
  MeanWithError m1;
  MeanWithError m2;
};

MomentAverages average_moments(std::span<const EventMoments> events);

}  // namespace shellfrag
