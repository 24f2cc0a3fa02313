#pragma once
// The bounded (truncated) power law p(m) = m^-tau / Z on xmin <= m <= xmax, for finite bodies
// whose largest pieces are limited by the body's size. Z = int_xmin^xmax m^-tau dm
// = xmin^(1-tau) (r^(1-tau) - 1) / (1 - tau), r = xmax/xmin (ln r at tau = 1), evaluated with
// expm1 so tau near 1 loses nothing. Normalisable for every real tau: tau <= 1 is allowed.
//
// Maximum likelihood in tau for given xmin and xmax (the MLE of xmax is the largest mass
// in the tail, the default). The negative log-likelihood tau S + n ln Z(tau) is convex in tau,
// so Brent's method finds its one minimum; the analytic error is
// 1 / sqrt(n d^2 ln Z / dtau^2) (observed information).
//
// Discrete data use the midpoint rule: P(m = k) ~ k^-tau with the normalisation integrated
// over [xmin - 1/2, xmax + 1/2], which approximates the exact sum with a relative error
// ~ tau (tau + 1) / (24 xmin^2) (below 2e-3 for xmin >= 10 at tau <= 2); stated, not hidden.
// Where that bends the fit measurably (n_tail eps^2 > 0.1, src/midpoint_rule.hpp; e.g. xmin = 2
// with thousands of masses) the fit refuses with an InputError naming the xmin that would do.
#include <limits>
#include <span>
#include <string_view>

#include "shellfrag/compare/power_law_fit.hpp"

namespace shellfrag {

struct BoundedPowerLawOptions {
  MassKind kind = MassKind::continuous;
  double xmin = 0.0;                                       // > 0, required
  double xmax = std::numeric_limits<double>::quiet_NaN();  // NaN: the largest mass
};

struct BoundedPowerLawFit {
  double tau = 0.0;
  double tau_err = 0.0;
  double xmin = 0.0;
  double xmax = 0.0;
  std::size_t n = 0;
  std::size_t n_tail = 0;  // masses in [xmin, xmax]
  double ks = 0.0;
  double log_likelihood = 0.0;
};

// InputError for bad masses, xmin <= 0 or >= xmax, or fewer than 2 distinct masses in range.
BoundedPowerLawFit fit_bounded_power_law(std::span<const double> masses, const BoundedPowerLawOptions& options,
                                         std::string_view where = "sample");

// ln int_a^b m^-tau dm for 0 < a < b, any real tau.
double log_power_integral(double tau, double a, double b);

}  // namespace shellfrag
