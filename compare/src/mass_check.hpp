#pragma once
// Private to compare/src: the per-mass check shared by the readers and validate().
#include <span>
#include <string>
#include <string_view>

namespace shellfrag {

// Empty when `mass` is a valid fragment mass (finite, > 0, not subnormal), else what is wrong with it,
// phrased to follow the value: "is not a finite number".
std::string mass_problem(double mass);

// For the statistics: InputError "WHERE: empty sample" or "WHERE: mass[i] = x is not a mass
// (masses must be finite and > 0)" at the first bad mass.
void require_masses(std::span<const double> masses, std::string_view where);

}  // namespace shellfrag
