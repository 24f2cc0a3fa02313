#pragma once
// The fragment-mass sample: what imaging/ and sim/ produce and compare/ analyses.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shellfrag {

// Ordered key/value pairs saying where a sample came from (source file, scene, seed, ...).
using Provenance = std::vector<std::pair<std::string, std::string>>;

struct MassSample {
  std::vector<double> masses;     // one entry per fragment, in `unit`; each finite and > 0
  std::string unit;               // "px", "mm2", "kg", ...; empty when the source did not say
  double total_mass = 0.0;        // mass of the whole body, dust included, in `unit`; >= sum(masses)
  double resolution_limit = 0.0;  // smallest mass the source resolves (dust cut-off, one
                                  // node's mass) in `unit`; 0 when none is stated
  Provenance provenance;

  friend bool operator==(const MassSample&, const MassSample&) = default;
};

// Throws InputError (prefixed by `where`, e.g. the file name) unless every mass is finite and
// > 0, total_mass is finite and not below the sum of the masses (relative slack 1e-9 for
// rounding), resolution_limit is finite and >= 0, the unit and provenance values are one
// line each, and provenance keys are unique, non-empty, without ':', '/' or surrounding
// blanks (so that every format, HDF5 attribute names included, can store them).
void validate(const MassSample& sample, std::string_view where);

// A body is at least as heavy as its fragments: total_mass >= sum, with a relative slack of
// 1e-9 for the rounding of a total computed elsewhere.
bool total_mass_covers(double total_mass, double sum);

// Sum of the masses (compensated summation, so 10^6 masses lose no digits).
double sum_of_masses(std::span<const double> masses);

// True when every mass is a whole number (pixel counts, node counts): discrete data.
bool is_integer_valued(std::span<const double> masses);

}  // namespace shellfrag
