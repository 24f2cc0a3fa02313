#pragma once
// Power law with exponential cut-off, the scaling form F(m) ~ m^-tau f(m/m0) of Wittel et al.
// (PRE 71, 016108, 2005) with f = exp: p(m) = m^-tau exp(-m/m0) / Z for m >= xmin, where
// Z = int_xmin^inf m^-tau e^{-m/m0} dm = m0^(1-tau) Gamma(1-tau, xmin/m0) (upper incomplete
// gamma for every real 1 - tau: tau >= 1 and tau < 1 alike, Gamma(0, x) = E1(x) at tau = 1;
// for 1 - tau <= 0 by downward recurrence from GSL's values at positive arguments, since
// gsl_sf_gamma_inc itself is wrong there for small xmin/m0, see gsl_support.hpp).
//
// Maximum likelihood in (tau, lambda = 1/m0). This is an exponential family in (tau, lambda)
// with sufficient statistics sum ln m and sum m, so the negative log-likelihood is jointly
// convex: the profile over lambda (inner Brent in tau, outer Brent in ln lambda) finds the one
// minimum. lambda -> 0 (no cut-off seen, m0 -> inf) is the pure power law, allowed only for
// tau > 1; then m0 = inf (null in JSON). The search keeps xmin/m0 <= 50.
// Errors: observed information (numerical Hessian of the log-likelihood in tau, lambda).
//
// Discrete data: midpoint rule, as for the bounded power law (Z integrated from xmin - 1/2),
// refused with an InputError where it is too coarse (n_tail eps^2 > 0.1, src/midpoint_rule.hpp).
#include <limits>
#include <span>
#include <string_view>

#include "shellfrag/compare/power_law_fit.hpp"

namespace shellfrag {

struct CutoffPowerLawOptions {
  MassKind kind = MassKind::continuous;
  double xmin = 0.0;  // > 0, required
};

struct CutoffPowerLawFit {
  double tau = 0.0;
  double tau_err = 0.0;
  double m0 = 0.0;      // cut-off mass; infinity when the fit finds none
  double m0_err = 0.0;  // NaN when m0 is infinite
  double xmin = 0.0;
  std::size_t n = 0;
  std::size_t n_tail = 0;
  double ks = 0.0;
  double log_likelihood = 0.0;
};

CutoffPowerLawFit fit_cutoff_power_law(std::span<const double> masses, const CutoffPowerLawOptions& options,
                                       std::string_view where = "sample");

// ln of p(m) for the fitted model (continuous density, or the midpoint pmf for discrete data):
// used by the likelihood-ratio tests.
double cutoff_log_density(const CutoffPowerLawFit& fit, MassKind kind, double m);

// ln int_a^inf m^-tau e^{-lambda m} dm (lambda > 0; lambda = 0 requires tau > 1).
double log_cutoff_integral(double tau, double lambda, double a);

}  // namespace shellfrag
