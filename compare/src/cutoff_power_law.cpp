#include "shellfrag/compare/cutoff_power_law.hpp"

#include <cmath>
#include <string>

#include "gsl_support.hpp"
#include "midpoint_rule.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "tail_ks.hpp"

namespace shellfrag {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

double gamma_inc(double s, double x) { return detail::upper_gamma(s, x); }

}  // namespace

double log_cutoff_integral(double tau, double lambda, double a) {
  if (lambda == 0.0) return tau > 1.0 ? (1.0 - tau) * std::log(a) - std::log(tau - 1.0) : inf;
  const double g = gamma_inc(1.0 - tau, lambda * a);
  if (!(g > 0.0)) return nan;
  return (tau - 1.0) * std::log(lambda) + std::log(g);
}

CutoffPowerLawFit fit_cutoff_power_law(std::span<const double> masses, const CutoffPowerLawOptions& options,
                                       std::string_view where) {
  const std::string at(where);
  const SortedMasses s = sort_masses(masses, options.kind, where);
  const double xmin = options.xmin;
  if (!(xmin > 0.0) || !std::isfinite(xmin)) {
    throw InputError(at + ": cut-off power law needs xmin > 0 (xmin = " + shortest_decimal(xmin) + ")");
  }
  const std::size_t i = s.index_at_or_above(xmin);
  if (i + 2 > s.distinct()) {
    throw InputError(at + ": too few distinct masses at or above xmin = " + shortest_decimal(xmin) +
                     " for a cut-off power law (at least 2 needed)");
  }
  const double n = static_cast<double>(s.at_or_above[i]);
  const double sum_ln = s.suffix_log_sum[i];
  long double sx = 0.0L;
  for (std::size_t k = i; k < s.distinct(); ++k) sx += static_cast<long double>(s.count(k)) * s.value[k];
  const double sum_m = static_cast<double>(sx);
  const double A = options.kind == MassKind::discrete ? xmin - 0.5 : xmin;
  // Per-mass negative log-likelihood; lambda = e^v / A.
  const auto nll = [&](double tau, double lambda) {
    const double lz = log_cutoff_integral(tau, lambda, A);
    return std::isfinite(lz) ? (tau * sum_ln + lambda * sum_m) / n + lz : inf;
  };
  const double pl_guess = 1.0 + n / std::fmax(sum_ln - n * std::log(A), 1e-300);
  const auto best_tau = [&](double lambda) {
    const double lo = lambda == 0.0 ? 1.0 + 1e-9 : -50.0;
    const double guess = std::fmin(std::fmax(pl_guess, lo + 0.1), 10.0);
    return detail::minimize_unimodal([&](double t) { return nll(t, lambda); }, guess, 0.1, lo, 50.0, 1e-7);
  };
  const auto profile = [&](double v) {
    const double lambda = std::exp(v) / A;
    const double t = best_tau(lambda);
    return std::isfinite(t) ? nll(t, lambda) : inf;
  };
  // Start near m0 ~ the mean tail mass.
  const double v0 = std::log(A * n / sum_m);
  const double v_lo = std::log(1e-14);
  const double v_hi = std::log(50.0);
  double v =
      detail::minimize_unimodal(profile, std::fmin(std::fmax(v0, v_lo + 1.0), v_hi - 0.5), 1.0, v_lo, v_hi, 1e-7);
  double lambda = 0.0;
  double tau = nan;
  if (std::isfinite(v)) {
    lambda = std::exp(v) / A;
    tau = best_tau(lambda);
  }
  // The boundary lambda = 0 (pure power law, tau > 1) when it is at least as likely.
  const double t0 = best_tau(0.0);
  if (std::isfinite(t0) && (!std::isfinite(tau) || nll(t0, 0.0) <= nll(tau, lambda))) tau = t0, lambda = 0.0;
  if (!std::isfinite(tau)) {
    throw NumericalError(at + ": cut-off power-law fit at xmin = " + shortest_decimal(xmin) +
                         " did not converge (xmin/m0 would exceed 50 or tau leave [-50, 50])");
  }
  if (options.kind == MassKind::discrete) {
    detail::check_midpoint_rule(tau, lambda, xmin, s.at_or_above[i], "cut-off power law", at);
  }
  CutoffPowerLawFit f;
  f.tau = tau;
  f.m0 = lambda > 0 ? 1.0 / lambda : inf;
  f.xmin = xmin;
  f.n = s.n;
  f.n_tail = s.at_or_above[i];
  f.log_likelihood = -n * nll(tau, lambda);
  // Observed information: Hessian of n * nll in (tau, lambda) by central differences.
  const double ht = 1e-4;
  const double hl = lambda > 0 ? 1e-4 * lambda : 0.0;
  const auto N = [&](double t, double l) { return n * nll(t, l); };
  const double f0 = N(tau, lambda);
  const double htt = (N(tau + ht, lambda) - 2 * f0 + N(tau - ht, lambda)) / (ht * ht);
  if (lambda > 0) {
    const double hll = (N(tau, lambda + hl) - 2 * f0 + N(tau, lambda - hl)) / (hl * hl);
    const double htl =
        (N(tau + ht, lambda + hl) - N(tau + ht, lambda - hl) - N(tau - ht, lambda + hl) + N(tau - ht, lambda - hl)) /
        (4 * ht * hl);
    const double det = htt * hll - htl * htl;
    f.tau_err = det > 0 && hll > 0 ? std::sqrt(hll / det) : nan;
    const double var_l = det > 0 && htt > 0 ? htt / det : nan;
    f.m0_err = std::sqrt(var_l) / (lambda * lambda);
  } else {
    f.tau_err = htt > 0 ? 1.0 / std::sqrt(htt) : nan;
    f.m0_err = nan;
  }
  const double lz = log_cutoff_integral(tau, lambda, A);
  const auto cdf = [&](double x) {
    if (x <= A) return 0.0;
    return 1.0 - std::exp(log_cutoff_integral(tau, lambda, x) - lz);
  };
  f.ks = detail::ks_tail(s, i, s.distinct(), options.kind, cdf);
  return f;
}

double cutoff_log_density(const CutoffPowerLawFit& fit, MassKind kind, double m) {
  const double lambda = std::isfinite(fit.m0) ? 1.0 / fit.m0 : 0.0;
  const double A = kind == MassKind::discrete ? fit.xmin - 0.5 : fit.xmin;
  return -fit.tau * std::log(m) - lambda * m - log_cutoff_integral(fit.tau, lambda, A);
}

}  // namespace shellfrag
