#include "shellfrag/compare/mass_sample.hpp"

#include <cmath>
#include <limits>

#include "mass_check.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

std::string mass_problem(double mass) {
  if (!std::isfinite(mass)) return "is not a finite number";
  if (mass <= 0.0) return "is not a mass (masses must be > 0)";
  // No unit makes a fragment smaller than the smallest normal double; a subnormal value is the
  // bit pattern of something else (fuzzing found libhdf5 reading one from a corrupt header).
  if (mass < std::numeric_limits<double>::min()) return "is subnormal (below 2.2e-308): not a mass (a corrupt file?)";
  return {};
}

void require_masses(std::span<const double> masses, std::string_view where) {
  if (masses.empty()) throw InputError(std::string(where) + ": empty sample");
  for (std::size_t i = 0; i < masses.size(); ++i) {
    if (!std::isfinite(masses[i]) || masses[i] <= 0.0) {
      throw InputError(std::string(where) + ": mass[" + std::to_string(i) + "] = " + shortest_decimal(masses[i]) +
                       " is not a mass (masses must be finite and > 0)");
    }
  }
}

bool total_mass_covers(double total_mass, double sum) { return total_mass >= sum * (1.0 - 1e-9); }

double sum_of_masses(std::span<const double> masses) {
  // Neumaier's compensated sum.
  double sum = 0.0;
  double compensation = 0.0;
  for (const double m : masses) {
    const double t = sum + m;
    if (std::isinf(t)) return t;  // past the largest double: inf, not inf - inf = nan
    compensation += std::abs(sum) >= std::abs(m) ? (sum - t) + m : (m - t) + sum;
    sum = t;
  }
  return sum + compensation;
}

bool is_integer_valued(std::span<const double> masses) {
  for (const double m : masses) {
    if (m != std::floor(m)) return false;
  }
  return true;
}

void validate(const MassSample& sample, std::string_view where) {
  const std::string at(where);
  for (std::size_t i = 0; i < sample.masses.size(); ++i) {
    const std::string problem = mass_problem(sample.masses[i]);
    if (!problem.empty()) {
      throw InputError(at + ": mass[" + std::to_string(i) + "] = " + shortest_decimal(sample.masses[i]) + " " +
                       problem);
    }
  }
  const double sum = sum_of_masses(sample.masses);
  if (std::isinf(sum)) {
    throw InputError(at + ": the masses sum beyond the largest double (1.8e308); rescale them (another unit)");
  }
  if (!std::isfinite(sample.total_mass) || sample.total_mass < 0.0 ||
      (sample.total_mass > 0.0 && sample.total_mass < std::numeric_limits<double>::min())) {
    throw InputError(at + ": total_mass = " + shortest_decimal(sample.total_mass) +
                     " must be finite and >= 0, and not subnormal (a corrupt file?)");
  }
  if (!total_mass_covers(sample.total_mass, sum)) {
    throw InputError(at + ": total_mass = " + shortest_decimal(sample.total_mass) +
                     " is less than the sum of the fragment masses (" + shortest_decimal(sum) + ")");
  }
  if (!std::isfinite(sample.resolution_limit) || sample.resolution_limit < 0.0) {
    throw InputError(at + ": resolution_limit = " + shortest_decimal(sample.resolution_limit) +
                     " must be finite and >= 0");
  }
  if (sample.unit.find_first_of("\n\r") != std::string::npos) {
    throw InputError(at + ": unit '" + sample.unit + "' must be one line");
  }
  for (std::size_t i = 0; i < sample.provenance.size(); ++i) {
    const auto& [key, value] = sample.provenance[i];
    if (key.empty() || key.find_first_of("\n\r:/") != std::string::npos || key.front() == ' ' || key.back() == ' ') {
      throw InputError(at + ": provenance key '" + key +
                       "' must be non-empty, without ':', '/', line breaks or surrounding blanks");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (sample.provenance[j].first == key) throw InputError(at + ": provenance key '" + key + "' appears twice");
    }
    if (value.find_first_of("\n\r") != std::string::npos) {
      throw InputError(at + ": provenance value of '" + key + "' must be one line");
    }
  }
}

}  // namespace shellfrag
