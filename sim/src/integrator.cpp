#include "shellfrag/sim/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace shellfrag::sim {

double damped_omega_dt_limit(const IntegratorEntry& entry, double zeta) {
  if (!(zeta > 0.0)) return entry.stable_omega_dt;  // undamped: the theory's limit
  auto stable = [&](double omega_dt) { return entry.oscillator_growth(omega_dt, zeta) <= 1.0 + 1e-3; };
  const double top = entry.stable_omega_dt;
  double lo = 0.0, hi = top;
  for (double w = 0.02; w <= top; w += 0.02) {
    if (!stable(w)) {
      hi = w;
      break;
    }
    lo = w;
  }
  if (lo >= top - 0.02 && stable(top)) return top;
  for (int k = 0; k < 12; ++k) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

const IntegratorEntry* find_integrator(std::string_view name) {
  for (const auto& entry : integrator_table) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace shellfrag::sim
