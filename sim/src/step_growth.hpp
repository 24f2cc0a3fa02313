#pragma once
// The growth per step of an integrator's state on the test oscillator x'' = -x - 2 zeta x'
// (integrator.hpp, oscillator_growth): a power iteration on its linear one-step map. The state
// is normalised after every step; the mean log of the norms over the last kCounted of kSteps
// steps, past the transient, gives the map's spectral radius.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace shellfrag::sim {

// `step` advances `state` by one step in place; the norm is taken over its first `normed`
// values (the independent ones) and divides all of them. Infinity once the state leaves the
// finite numbers.
template <std::size_t K, typename Step>
double step_growth(std::array<double, K> state, std::size_t normed, Step step) {
  constexpr int kSteps = 4000, kCounted = 3000;
  double log_growth = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    step(state);
    double norm2 = 0.0;
    for (std::size_t i = 0; i < normed; ++i) norm2 += state[i] * state[i];
    const double norm = std::sqrt(norm2);
    if (!(norm > 0.0) || !std::isfinite(norm)) return std::numeric_limits<double>::infinity();
    if (k >= kSteps - kCounted) log_growth += std::log(norm);
    for (double& value : state) value /= norm;
  }
  return std::exp(log_growth / kCounted);
}

}  // namespace shellfrag::sim
