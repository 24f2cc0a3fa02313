#pragma once
// Private: when the midpoint rule for discrete data is too coarse to be used.
//
// The bounded, cut-off and likelihood-ratio models treat integer masses by the midpoint rule,
// P(m) = f(m) / int_{xmin-1/2} f, for a continuous density f. Against the exact discrete law
// f(m) / sum_{k>=xmin} f(k) this is off by the relative amount f''(m) / (24 f(m)), for
// f = m^-tau e^{-lambda m}: (tau (tau + 1) / m^2 + 2 tau lambda / m + lambda^2) / 24. The part
// that varies across the tail, eps = (|tau (tau + 1)| / xmin^2 + 2 |tau| lambda / xmin) / 24,
// bends the model's shape, and over n_tail masses the log-likelihood of the bent model differs
// from the exact one by about n_tail eps^2: a log-normal or cut-off alternative absorbs the bend
// and "wins". Measured on Clauset's discrete example (an exact discrete power law, tau ~ 2.58)
// at fixed xmin = 2, 3, 4, 6: log-normal ratio R = -54, -6.7, -2.5, -0.2 against
// n_tail eps^2 = 51, 4.5, 0.85, 0.09; at xmin = 2 the tests "favoured" the log-normal
// (p = 1e-6) and the cut-off (p = 5e-7). So these models refuse discrete data with
// n_tail eps^2 > 0.1 (a bias in R well below its spread), naming the xmin that would do.
#include <cmath>
#include <cstdio>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::detail {

inline constexpr double midpoint_rule_limit = 0.1;  // largest n_tail eps^2 accepted

// InputError "where: what on discrete data ..." when n_tail eps^2 > midpoint_rule_limit.
inline void check_midpoint_rule(double tau, double lambda, double xmin, std::size_t n_tail, const std::string& what,
                                const std::string& where) {
  const double curvature = std::fabs(tau * (tau + 1.0));
  const double eps = (curvature / (xmin * xmin) + 2.0 * std::fabs(tau) * lambda / xmin) / 24.0;
  const double n = static_cast<double>(n_tail);
  const double bias = n * eps * eps;
  if (!(bias > midpoint_rule_limit)) return;
  // The xmin at which n eps^2 (power-law part, same n: conservative) reaches the limit.
  const auto two_digits = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2g", x);
    return std::string(text);
  };
  const double needed = std::ceil(std::sqrt(curvature / (24.0 * std::sqrt(midpoint_rule_limit / n))));
  throw InputError(where + ": " + what + " not computed: on discrete data at xmin = " + shortest_decimal(xmin) +
                   " their continuous (midpoint-rule) approximation is off by " + two_digits(100.0 * eps) +
                   "% across the tail (n_tail eps^2 = " + two_digits(bias) + " > " +
                   shortest_decimal(midpoint_rule_limit) + "); fix xmin at about " + shortest_decimal(needed) +
                   " or more");
}

}  // namespace shellfrag::detail
