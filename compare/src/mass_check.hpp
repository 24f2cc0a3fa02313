#pragma once
// Private to compare/src: the per-mass check and number formatting shared by the readers.
#include <charconv>
#include <string>

namespace shellfrag {

// Empty when `mass` is a valid fragment mass (finite, > 0), else what is wrong with it,
// phrased to follow the value: "is not a finite number".
std::string mass_problem(double mass);

// Shortest text that reads back to exactly `value` (std::to_chars).
std::string format_mass(double value);

}  // namespace shellfrag
