#pragma once
// Private to compare/src: the per-mass check shared by the readers and validate().
#include <string>

namespace shellfrag {

// Empty when `mass` is a valid fragment mass (finite, > 0), else what is wrong with it,
// phrased to follow the value: "is not a finite number".
std::string mass_problem(double mass);

}  // namespace shellfrag
