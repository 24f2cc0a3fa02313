#include "shellfrag/compare/power_law_fit.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gsl_support.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "tail_ks.hpp"

namespace shellfrag {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Discrete MLE: minimise tau * mean_ln + ln zeta(tau, xmin) over tau > 1 (convex).
double discrete_tau(double mean_ln, double xmin) {
  double guess = 1.0 + 1.0 / (mean_ln - std::log(xmin - 0.5));
  if (!std::isfinite(guess) || guess <= 1.0 || guess > 50.0) guess = 2.0;
  const auto f = [&](double a) { return a * mean_ln + log_hurwitz_zeta(a, xmin); };
  return detail::minimize_unimodal(f, guess, 0.05 * (guess - 1.0) + 1e-3, 1.0 + 1e-9, 200.0, 1e-7);
}

// KS distance of a discrete tail (distinct values from index i, integers >= xmin) against
// P(m) = m^-tau / zeta(tau, xmin): the supremum over every integer, i.e. at both ends of each
// stretch where the empirical CDF is flat.
double ks_discrete(const SortedMasses& s, std::size_t i, double xmin, double tau) {
  const std::size_t U = s.distinct();
  thread_local std::vector<double> z_above;  // zeta(tau, value[k] + 1)
  thread_local std::vector<double> z_at;     // zeta(tau, value[k])
  z_above.resize(U);
  z_at.resize(U);
  double z = detail::hurwitz_zeta(tau, s.value[U - 1] + 1.0);
  for (std::size_t k = U; k-- > i;) {
    z_above[k] = z;
    z += std::exp(-tau * s.log_value[k]);
    z_at[k] = z;
    if (k == i) break;
    // zeta(tau, value[k-1] + 1): from q = 50 on, the expansion costs one exp; below, add the
    // (fewer than 50) terms of the gap.
    if (s.value[k - 1] + 1.0 >= 50.0) {
      z = detail::hurwitz_zeta(tau, s.value[k - 1] + 1.0);
    } else {
      for (double j = s.value[k] - 1.0; j > s.value[k - 1]; j -= 1.0) z += std::pow(j, -tau);
    }
  }
  const double z0 = xmin == s.value[i] ? z_at[i] : detail::hurwitz_zeta(tau, xmin);
  const double nt = static_cast<double>(s.at_or_above[i]);
  return detail::max_over_empirical_steps(s, i, U, nt, [&](std::size_t k, double before, double after) {
    const double p_before = 1.0 - z_at[k] / z0;  // P(M <= value[k] - 1)
    const double p_at = 1.0 - z_above[k] / z0;   // P(M <= value[k])
    return std::max(std::fabs(p_before - before), std::fabs(p_at - after));
  });
}

TailFit fit_at(const SortedMasses& s, std::size_t i, double xmin, MassKind kind) {
  const double nt = static_cast<double>(s.at_or_above[i]);
  const double sum_ln = s.suffix_log_sum[i];
  TailFit fit;
  if (kind == MassKind::continuous) {
    const double t = sum_ln - nt * std::log(xmin);  // sum ln(m / xmin)
    fit.tau = 1.0 + nt / t;
    fit.log_likelihood = nt * std::log(fit.tau - 1.0) - nt * std::log(xmin) - fit.tau * t;
    const double a1 = fit.tau - 1.0;
    const double lx = std::log(xmin);
    // CDF 1 - exp(-(tau-1) ln(m/xmin)), from the stored logarithms (no pow per point).
    double below = 0.0;
    double d = 0.0;
    for (std::size_t k = i; k < s.distinct(); ++k) {
      const double f = -std::expm1(-a1 * (s.log_value[k] - lx));
      const double before = below / nt;
      below += static_cast<double>(s.count(k));
      const double after = below / nt;
      d = std::max(d, std::max(f - before, after - f));
    }
    fit.ks = d;
    return fit;
  }
  fit.tau = discrete_tau(sum_ln / nt, xmin);
  fit.log_likelihood = -fit.tau * sum_ln - nt * log_hurwitz_zeta(fit.tau, xmin);
  fit.ks = std::isfinite(fit.tau) ? ks_discrete(s, i, xmin, fit.tau) : nan;
  return fit;
}

double discrete_tau_error(double tau, double xmin, double nt) {
  const double h = 1e-3 * std::fmin(tau - 1.0, 1.0);
  const double f0 = log_hurwitz_zeta(tau, xmin);
  const double fp = log_hurwitz_zeta(tau + h, xmin);
  const double fm = log_hurwitz_zeta(tau - h, xmin);
  const double second = (fp - 2.0 * f0 + fm) / (h * h);
  return second > 0 ? 1.0 / std::sqrt(nt * second) : nan;
}

}  // namespace

std::string_view kind_name(MassKind kind) { return kind == MassKind::discrete ? "discrete" : "continuous"; }

double log_hurwitz_zeta(double tau, double xmin) {
  if (!(tau > 1.0)) return nan;
  return std::log(detail::hurwitz_zeta(tau, xmin));
}

std::size_t SortedMasses::index_at_or_above(double x) const {
  return static_cast<std::size_t>(std::lower_bound(value.begin(), value.end(), x) - value.begin());
}

SortedMasses sort_masses(std::span<const double> masses, MassKind kind, std::string_view where) {
  const std::string at(where);
  if (masses.empty()) throw InputError(at + ": empty sample (no masses to fit)");
  std::vector<double> sorted(masses.begin(), masses.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double m = sorted[i];
    if (!std::isfinite(m) || m <= 0.0) {
      throw InputError(at + ": mass[" + std::to_string(i) + "] = " + shortest_decimal(m) +
                       " is not a mass (masses must be finite and > 0)");
    }
    if (kind == MassKind::discrete && m != std::floor(m)) {
      throw InputError(at + ": mass[" + std::to_string(i) + "] = " + shortest_decimal(m) +
                       " is not an integer (a discrete fit needs integer masses; use --continuous)");
    }
  }
  std::sort(sorted.begin(), sorted.end());
  SortedMasses s;
  s.n = sorted.size();
  std::vector<std::size_t> counts;
  for (std::size_t k = 0; k < sorted.size();) {
    std::size_t j = k;
    while (j < sorted.size() && sorted[j] == sorted[k]) ++j;
    s.value.push_back(sorted[k]);
    counts.push_back(j - k);
    k = j;
  }
  const std::size_t U = s.value.size();
  s.at_or_above.resize(U);
  s.log_value.resize(U);
  s.suffix_log_sum.assign(U + 1, 0.0);
  std::size_t above = 0;
  long double sum = 0.0L;
  for (std::size_t k = U; k-- > 0;) {
    above += counts[k];
    s.at_or_above[k] = above;
    s.log_value[k] = std::log(s.value[k]);
    sum += static_cast<long double>(counts[k]) * static_cast<long double>(s.log_value[k]);
    s.suffix_log_sum[k] = static_cast<double>(sum);
  }
  return s;
}

TailFit fit_tail(const SortedMasses& sorted, std::size_t i, MassKind kind) {
  return fit_at(sorted, i, sorted.value[i], kind);
}

PowerLawFit fit_power_law(std::span<const double> masses, const PowerLawOptions& options, std::string_view where) {
  return fit_power_law(sort_masses(masses, options.kind, where), options, where);
}

namespace {

// The KS distance of the tail fit at each candidate xmin index, each evaluated once.
struct KsScan {
  const SortedMasses& s;
  MassKind kind;
  std::vector<double> ks;
  std::vector<TailFit> fits;
  std::size_t evaluations = 0;

  KsScan(const SortedMasses& sorted, MassKind k, std::size_t candidates)
      : s(sorted), kind(k), ks(candidates, nan), fits(candidates) {}

  double eval(std::size_t i) {
    if (std::isnan(ks[i])) {
      fits[i] = fit_at(s, i, s.value[i], kind);
      ks[i] = std::isfinite(fits[i].ks) ? fits[i].ks : std::numeric_limits<double>::infinity();
      ++evaluations;
    }
    return ks[i];
  }
  // Best of a set of indices: the smallest KS, the smallest xmin among equals.
  std::size_t best_of(const std::vector<std::size_t>& idx) {
    std::size_t b = idx.front();
    for (const std::size_t i : idx) {
      if (eval(i) < eval(b) || (eval(i) == eval(b) && i < b)) b = i;
    }
    return b;
  }
};

// The hierarchical scan: grid_points indices evenly spaced in index and in log tail size,
// then ever finer grids about the best until neighbours are at most 2 apart.
std::size_t grid_search(KsScan& scan, std::size_t imax, const PowerLawOptions& options) {
  const SortedMasses& s = scan.s;
  std::size_t best = 0;
  const std::size_t K = options.grid_points;
  std::vector<std::size_t> level;
  for (std::size_t j = 0; j < K; ++j) level.push_back((imax * j + (K - 1) / 2) / (K - 1));
  // Tail sizes evenly spaced in log, from the whole sample down to the smallest tail allowed.
  const double log_hi = std::log(static_cast<double>(s.at_or_above[0]));
  const double log_lo = std::log(static_cast<double>(s.at_or_above[imax]));
  for (std::size_t j = 0; j < K; ++j) {
    const double target = std::exp(log_hi + (log_lo - log_hi) * static_cast<double>(j) / static_cast<double>(K - 1));
    // Last index whose tail still holds >= target masses (at_or_above decreases with i).
    std::size_t lo = 0;
    std::size_t hi = imax;
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (static_cast<double>(s.at_or_above[mid]) >= target)
        lo = mid;
      else
        hi = mid - 1;
    }
    level.push_back(lo);
  }
  for (;;) {
    std::sort(level.begin(), level.end());
    level.erase(std::unique(level.begin(), level.end()), level.end());
    best = scan.best_of(level);
    const auto pos = static_cast<std::size_t>(std::find(level.begin(), level.end(), best) - level.begin());
    const std::size_t lo = pos > 0 ? level[pos - 1] : 0;
    const std::size_t hi = pos + 1 < level.size() ? level[pos + 1] : imax;
    if (hi - lo <= 2) {
      for (std::size_t i = lo; i <= hi; ++i) scan.eval(i);
      std::vector<std::size_t> near;
      for (std::size_t i = lo; i <= hi; ++i) near.push_back(i);
      best = scan.best_of(near);
      break;
    }
    level.clear();
    const std::size_t span = hi - lo;
    if (span + 1 <= K) {
      for (std::size_t i = lo; i <= hi; ++i) level.push_back(i);
      best = scan.best_of(level);
      break;
    }
    for (std::size_t j = 0; j < K; ++j) level.push_back(lo + (span * j + (K - 1) / 2) / (K - 1));
  }
  return best;
}

// Polish: every candidate within +-w of the best, w spending about exhaustive_work more
// (the KS curve is flat and noisy near its minimum, where the grid alone may settle on a
// neighbouring dip).
std::size_t polish(KsScan& scan, std::size_t best, std::size_t imax, const PowerLawOptions& options) {
  const std::size_t U = scan.s.distinct();
  const double per_candidate = static_cast<double>(U - best) * (options.kind == MassKind::discrete ? 3.0 : 1.0);
  const auto w = static_cast<std::size_t>(std::fmax(2.0, 0.2 * options.exhaustive_work / per_candidate));
  const std::size_t lo = best > w ? best - w : 0;
  const std::size_t hi = std::min(imax, best + w);
  std::vector<std::size_t> near;
  for (std::size_t i = lo; i <= hi; ++i) near.push_back(i);
  near.push_back(best);
  return scan.best_of(near);
}

}  // namespace

PowerLawFit fit_power_law(const SortedMasses& s, const PowerLawOptions& options, std::string_view where) {
  const std::string at(where);
  const std::size_t U = s.distinct();
  if (U == 0) throw InputError(at + ": empty sample (no masses to fit)");
  if (U == 1) {
    throw InputError(at + ": all " + std::to_string(s.n) + " masses equal " + shortest_decimal(s.value[0]) +
                     " (a power law needs at least two distinct masses)");
  }
  if (options.grid_points < 4)
    throw InputError(at + ": grid_points = " + std::to_string(options.grid_points) + " must be >= 4");
  PowerLawFit out;
  out.kind = options.kind;
  out.n = s.n;
  auto finish = [&](std::size_t i, double xmin, const TailFit& t) {
    out.xmin = xmin;
    out.tau = t.tau;
    out.ks = t.ks;
    out.log_likelihood = t.log_likelihood;
    out.n_tail = s.at_or_above[i];
    const double nt = static_cast<double>(out.n_tail);
    out.tau_err =
        options.kind == MassKind::continuous ? (t.tau - 1.0) / std::sqrt(nt) : discrete_tau_error(t.tau, xmin, nt);
    if (!std::isfinite(out.tau)) {
      throw NumericalError(at + ": the power-law fit at xmin = " + shortest_decimal(xmin) + " did not converge");
    }
    return out;
  };

  if (!std::isnan(options.xmin)) {
    const double xmin = options.xmin;
    if (!(xmin > 0.0) || !std::isfinite(xmin) || (options.kind == MassKind::discrete && xmin != std::floor(xmin))) {
      throw InputError(at + ": xmin = " + shortest_decimal(xmin) + " must be finite and > 0" +
                       (options.kind == MassKind::discrete ? " and an integer for discrete data" : ""));
    }
    const std::size_t i = s.index_at_or_above(xmin);
    if (i + 1 >= U || s.at_or_above[i] < std::max<std::size_t>(options.min_tail, 2)) {
      throw InputError(at + ": too few masses at or above xmin = " + shortest_decimal(xmin) + " (" +
                       std::to_string(i < U ? s.at_or_above[i] : 0) + ", at least " +
                       std::to_string(std::max<std::size_t>(options.min_tail, 2)) +
                       " with two distinct values needed)");
    }
    out.scan = {true, 1, 1};
    return finish(i, xmin, fit_at(s, i, xmin, options.kind));
  }

  // Candidates 0..imax: at least min_tail masses and two distinct values above.
  std::size_t imax = U - 2;
  while (imax > 0 && s.at_or_above[imax] < options.min_tail) --imax;
  if (s.at_or_above[imax] < std::max<std::size_t>(options.min_tail, 2)) {
    throw InputError(at + ": too few masses for a power-law fit (" + std::to_string(s.n) + ", at least " +
                     std::to_string(std::max<std::size_t>(options.min_tail, 2)) + " above xmin needed)");
  }
  const std::size_t candidates = imax + 1;
  KsScan scan(s, options.kind, candidates);
  double work = 0.0;
  for (std::size_t i = 0; i < candidates; ++i) work += static_cast<double>(U - i);
  if (options.kind == MassKind::discrete) work *= 3.0;
  const bool exhaustive = work <= options.exhaustive_work;
  std::size_t best = 0;
  if (exhaustive) {
    std::vector<std::size_t> all(candidates);
    for (std::size_t i = 0; i < candidates; ++i) all[i] = i;
    best = scan.best_of(all);
  } else {
    best = polish(scan, grid_search(scan, imax, options), imax, options);
  }
  out.scan = {exhaustive, candidates, scan.evaluations};
  return finish(best, s.value[best], scan.fits[best]);
}

}  // namespace shellfrag
