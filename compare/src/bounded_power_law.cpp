#include "shellfrag/compare/bounded_power_law.hpp"

#include <cmath>
#include <string>

#include "gsl_support.hpp"
#include "midpoint_rule.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "tail_ks.hpp"

namespace shellfrag {

double log_power_integral(double tau, double a, double b) {
  const double b1 = 1.0 - tau;
  const double L = std::log(b / a);
  return b1 * std::log(a) + std::log(L) + detail::log_expm1_ratio(b1 * L);
}

BoundedPowerLawFit fit_bounded_power_law(std::span<const double> masses, const BoundedPowerLawOptions& options,
                                         std::string_view where) {
  const std::string at(where);
  const SortedMasses s = sort_masses(masses, options.kind, where);
  const double xmax = std::isnan(options.xmax) ? s.value.back() : options.xmax;
  const double xmin = options.xmin;
  if (!(xmin > 0.0) || !std::isfinite(xmin) || !(xmax > xmin) || !std::isfinite(xmax)) {
    throw InputError(at + ": bounded power law needs 0 < xmin < xmax (xmin = " + shortest_decimal(xmin) +
                     ", xmax = " + shortest_decimal(xmax) + ")");
  }
  const std::size_t i = s.index_at_or_above(xmin);
  const auto end = static_cast<std::size_t>(std::upper_bound(s.value.begin(), s.value.end(), xmax) - s.value.begin());
  if (i >= end || end - i < 2) {
    throw InputError(at + ": too few distinct masses in [" + shortest_decimal(xmin) + ", " + shortest_decimal(xmax) +
                     "] for a bounded power law (at least 2 needed)");
  }
  const std::size_t nt = s.at_or_above[i] - (end < s.distinct() ? s.at_or_above[end] : 0);
  const double sum_ln = s.suffix_log_sum[i] - s.suffix_log_sum[end];
  const double n = static_cast<double>(nt);
  const bool discrete = options.kind == MassKind::discrete;
  const double A = discrete ? xmin - 0.5 : xmin;
  const double B = discrete ? xmax + 0.5 : xmax;
  const auto log_z = [&](double tau) { return log_power_integral(tau, A, B); };
  const auto nll = [&](double tau) { return (tau * sum_ln + n * log_z(tau)) / n; };
  const double guess = 1.0 + n / std::fmax(sum_ln - n * std::log(A), 1e-300);
  const double tau = detail::minimize_unimodal(nll, std::fmin(std::fmax(guess, -5.0), 10.0), 0.1, -50.0, 50.0, 1e-7);
  if (!std::isfinite(tau)) {
    throw NumericalError(at + ": bounded power-law fit on [" + shortest_decimal(xmin) + ", " + shortest_decimal(xmax) +
                         "] did not converge (tau outside [-50, 50])");
  }
  if (discrete) detail::check_midpoint_rule(tau, 0.0, xmin, nt, "bounded power law", at);
  BoundedPowerLawFit f;
  f.tau = tau;
  f.xmin = xmin;
  f.xmax = xmax;
  f.n = s.n;
  f.n_tail = nt;
  f.log_likelihood = -(tau * sum_ln + n * log_z(tau));
  const double h = 1e-4;
  const double second = (log_z(tau + h) - 2.0 * log_z(tau) + log_z(tau - h)) / (h * h);
  f.tau_err = second > 0 ? 1.0 / std::sqrt(n * second) : std::numeric_limits<double>::quiet_NaN();
  const double lz = log_z(tau);
  f.ks = detail::ks_tail(s, i, end, options.kind, [&](double x) {
    if (x <= A) return 0.0;
    if (x >= B) return 1.0;
    return std::exp(log_power_integral(tau, A, x) - lz);
  });
  return f;
}

}  // namespace shellfrag
