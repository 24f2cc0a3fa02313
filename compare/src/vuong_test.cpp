#include "shellfrag/compare/vuong_test.hpp"

#include <gsl/gsl_sf_erf.h>

#include <cmath>
#include <numbers>

#include "gsl_support.hpp"
#include "midpoint_rule.hpp"
#include "shellfrag/compare/cutoff_power_law.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// ln P(X >= A) for the untruncated log-normal: ln(erfc(z / sqrt 2) / 2), z = (ln A - mu)/sigma.
double log_lognormal_tail(double mu, double sigma, double log_a) {
  detail::gsl_quiet();
  return gsl_sf_log_erfc((log_a - mu) / (sigma * std::numbers::sqrt2)) - std::numbers::ln2;
}

VuongResult compare(const std::string& name, bool nested, const std::vector<double>& diff, double significance) {
  VuongResult r;
  r.alternative = name;
  r.nested = nested;
  const double n = static_cast<double>(diff.size());
  double sum = 0.0;
  for (const double d : diff) sum += d;
  const double mean = sum / n;
  double ss = 0.0;
  for (const double d : diff) ss += (d - mean) * (d - mean);
  const double sigma = std::sqrt(ss / n);
  r.log_likelihood_ratio = sum;
  r.normalised_ratio = sigma > 0 ? sum / (std::sqrt(n) * sigma) : 0.0;
  if (nested) {
    r.p_value_chi2 = std::erfc(std::sqrt(std::fabs(sum)));
    r.p_value = 0.5 * r.p_value_chi2;
    r.favoured = r.p_value < significance ? name : "power_law";
  } else {
    r.p_value = sigma > 0 ? std::erfc(std::fabs(sum) / (std::sqrt(2.0 * n) * sigma)) : 1.0;
    r.favoured = r.p_value < significance ? (sum > 0 ? "power_law" : name) : "neither";
  }
  return r;
}

}  // namespace

std::vector<VuongResult> vuong_tests(std::span<const double> masses, const VuongOptions& options,
                                     std::string_view where) {
  const std::string at(where);
  if (!(options.xmin > 0.0) || !std::isfinite(options.xmin)) {
    throw InputError(at + ": likelihood-ratio tests need xmin > 0 (xmin = " + shortest_decimal(options.xmin) + ")");
  }
  // Validates the masses (and integrality for discrete data).
  const SortedMasses s = sort_masses(masses, options.kind, where);
  const std::size_t i0 = s.index_at_or_above(options.xmin);
  if (i0 + 2 > s.distinct()) {
    throw InputError(at + ": too few distinct masses at or above xmin = " + shortest_decimal(options.xmin) +
                     " for likelihood-ratio tests (at least 2 needed)");
  }
  std::vector<double> tail;
  for (const double m : masses) {
    if (m >= options.xmin) tail.push_back(m);
  }
  const double n = static_cast<double>(tail.size());
  const double A = options.kind == MassKind::discrete ? options.xmin - 0.5 : options.xmin;
  const double log_a = std::log(A);
  double s1 = 0.0;
  double s2 = 0.0;
  double sm = 0.0;
  for (const double m : tail) {
    const double l = std::log(m);
    s1 += l, s2 += l * l, sm += m;
  }
  // Power law (midpoint family).
  const double tau = 1.0 + n / (s1 - n * log_a);
  if (options.kind == MassKind::discrete) {
    detail::check_midpoint_rule(tau, 0.0, options.xmin, tail.size(), "likelihood-ratio tests", at);
  }
  std::vector<double> pl(tail.size());
  for (std::size_t k = 0; k < tail.size(); ++k) pl[k] = std::log((tau - 1.0) / A) - tau * (std::log(tail[k]) - log_a);

  std::vector<VuongResult> out;
  std::vector<double> diff(tail.size());
  // Log-normal truncated to [A, inf): minimise the per-mass negative log-likelihood over
  // (mu, ln sigma) from the untruncated estimates.
  {
    const double mean = s1 / n;
    const double var = std::fmax(s2 / n - mean * mean, 1e-12);
    const auto nll = [&](double mu, double log_sigma) {
      const double sigma = std::exp(log_sigma);
      if (!std::isfinite(sigma) || sigma <= 0) return inf;
      const double q = (s2 / n - 2.0 * mu * mean + mu * mu) / (2.0 * sigma * sigma);
      return mean + log_sigma + 0.5 * std::log(2.0 * std::numbers::pi) + q + log_lognormal_tail(mu, sigma, log_a);
    };
    double fmin = 0.0;
    const detail::Point2 p = detail::minimize_2d(nll, {mean, 0.5 * std::log(var)}, {0.5, 0.3}, &fmin, 1e-10);
    const double mu = p.x;
    const double sigma = std::exp(p.y);
    const double lt = log_lognormal_tail(mu, sigma, log_a);
    for (std::size_t k = 0; k < tail.size(); ++k) {
      const double l = std::log(tail[k]);
      const double z = (l - mu) / sigma;
      const double lp = -l - std::log(sigma) - 0.5 * std::log(2.0 * std::numbers::pi) - 0.5 * z * z - lt;
      diff[k] = pl[k] - lp;
    }
    VuongResult r = compare("lognormal", false, diff, options.significance);
    r.parameter1 = mu;
    r.parameter2 = sigma;
    out.push_back(r);
  }
  {
    const double lambda = 1.0 / (sm / n - A);
    for (std::size_t k = 0; k < tail.size(); ++k) diff[k] = pl[k] - (std::log(lambda) - lambda * (tail[k] - A));
    VuongResult r = compare("exponential", false, diff, options.significance);
    r.parameter1 = lambda;
    r.parameter2 = std::numeric_limits<double>::quiet_NaN();
    out.push_back(r);
  }
  {
    const CutoffPowerLawFit c =
        options.cutoff != nullptr ? *options.cutoff : fit_cutoff_power_law(masses, {options.kind, options.xmin}, where);
    for (std::size_t k = 0; k < tail.size(); ++k) diff[k] = pl[k] - cutoff_log_density(c, options.kind, tail[k]);
    VuongResult r = compare("cutoff_power_law", true, diff, options.significance);
    // Nested: the cut-off model can only gain; rounding in its optimiser aside, R <= 0.
    r.parameter1 = c.tau;
    r.parameter2 = c.m0;
    out.push_back(r);
  }
  return out;
}

}  // namespace shellfrag
