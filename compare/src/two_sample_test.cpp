#include "shellfrag/compare/two_sample_test.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "shellfrag/compare/normal_quantile.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {
namespace {

// The pooled sample sorted, as distinct values with the number of pooled masses at each, and
// a label per pooled mass (true = sample a) in sorted order. Statistics then only need the
// labels, so a permutation is a shuffle of them.
struct Pooled {
  std::vector<std::size_t> ties;  // pooled count per distinct value
  std::vector<bool> label;        // per pooled mass, in sorted order
  std::size_t na = 0;
  std::size_t nb = 0;
};

Pooled pool(std::span<const double> a, std::span<const double> b) {
  std::vector<std::pair<double, bool>> all;
  for (const double x : a) all.emplace_back(x, true);
  for (const double x : b) all.emplace_back(x, false);
  std::sort(all.begin(), all.end());
  Pooled p;
  p.na = a.size();
  p.nb = b.size();
  for (std::size_t k = 0; k < all.size();) {
    std::size_t j = k;
    while (j < all.size() && all[j].first == all[k].first) ++j;
    p.ties.push_back(j - k);
    k = j;
  }
  for (const auto& e : all) p.label.push_back(e.second);
  return p;
}

double ks_of(const Pooled& p, const std::vector<bool>& label) {
  double ca = 0.0;
  double cb = 0.0;
  double d = 0.0;
  std::size_t pos = 0;
  for (const std::size_t t : p.ties) {
    for (std::size_t j = 0; j < t; ++j, ++pos) (label[pos] ? ca : cb) += 1.0;
    d = std::max(d, std::fabs(ca / static_cast<double>(p.na) - cb / static_cast<double>(p.nb)));
  }
  return d;
}

// Scholz and Stephens (1987) eq. 7, k = 2:
// A^2_akN = (N-1)/N^2 sum_i 1/n_i sum_j l_j (N M_aij - n_i B_aj)^2 / (B_aj (N - B_aj) - N l_j / 4)
double ad_of(const Pooled& p, const std::vector<bool>& label) {
  const double N = static_cast<double>(p.na + p.nb);
  const double n[2] = {static_cast<double>(p.na), static_cast<double>(p.nb)};
  double cum_all = 0.0;
  double cum[2] = {0.0, 0.0};
  double sum[2] = {0.0, 0.0};
  std::size_t pos = 0;
  for (const std::size_t t : p.ties) {
    double f[2] = {0.0, 0.0};
    for (std::size_t j = 0; j < t; ++j, ++pos) f[label[pos] ? 0 : 1] += 1.0;
    const double l = static_cast<double>(t);
    cum_all += l;
    const double ba = cum_all - l / 2.0;
    const double denom = ba * (N - ba) - N * l / 4.0;
    for (int i = 0; i < 2; ++i) {
      cum[i] += f[i];
      const double ma = cum[i] - f[i] / 2.0;
      if (denom > 0) sum[i] += l * (N * ma - n[i] * ba) * (N * ma - n[i] * ba) / denom;
    }
  }
  return (N - 1.0) / (N * N) * (sum[0] / n[0] + sum[1] / n[1]);
}

std::vector<double> normalised_above(const MassSample& s, double scale, double cut) {
  std::vector<double> out;
  for (const double m : s.masses) {
    if (m / scale >= cut) out.push_back(m / scale);
  }
  return out;
}

double scale_of(const MassSample& s, Normalisation by, const char* name) {
  if (s.masses.empty()) throw InputError(std::string("two-sample comparison: sample ") + name + " is empty");
  if (by == Normalisation::mean) return sum_of_masses(s.masses) / static_cast<double>(s.masses.size());
  if (!(s.total_mass > 0.0)) {
    throw InputError(std::string("two-sample comparison: sample ") + name +
                     " has no total mass to normalise by (give one, or normalise by the mean)");
  }
  return s.total_mass;
}

}  // namespace

double kolmogorov_tail(double lambda) {
  if (lambda < 0.2) return 1.0;
  double sum = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += (k % 2 ? 1.0 : -1.0) * term;
    if (term < 1e-17) break;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

double ks_two_sample(std::span<const double> a, std::span<const double> b) {
  const Pooled p = pool(a, b);
  return ks_of(p, p.label);
}

double ad_two_sample(std::span<const double> a, std::span<const double> b) {
  const Pooled p = pool(a, b);
  return ad_of(p, p.label);
}

TwoSampleComparison compare_samples(const MassSample& a, const MassSample& b, const TwoSampleOptions& options) {
  TwoSampleComparison c;
  c.scale_a = scale_of(a, options.by, "a");
  c.scale_b = scale_of(b, options.by, "b");
  const auto limit = [](const MassSample& s) {
    return s.resolution_limit > 0 ? s.resolution_limit : *std::min_element(s.masses.begin(), s.masses.end());
  };
  c.cut = std::max(limit(a) / c.scale_a, limit(b) / c.scale_b);
  const std::vector<double> xa = normalised_above(a, c.scale_a, c.cut);
  const std::vector<double> xb = normalised_above(b, c.scale_b, c.cut);
  c.n_a = xa.size();
  c.n_b = xb.size();
  if (xa.size() < 2 || xb.size() < 2) {
    throw InputError("two-sample comparison: fewer than 2 masses of " + std::string(xa.size() < 2 ? "a" : "b") +
                     " above the common cut " + shortest_decimal(c.cut) + " (normalised)");
  }
  const Pooled p = pool(xa, xb);
  c.ks = ks_of(p, p.label);
  c.ad = ad_of(p, p.label);
  const double ne = static_cast<double>(c.n_a) * static_cast<double>(c.n_b) / static_cast<double>(c.n_a + c.n_b);
  c.ks_p_asymptotic = kolmogorov_tail((std::sqrt(ne) + 0.12 + 0.11 / std::sqrt(ne)) * c.ks);
  c.permutations = options.permutations;
  std::size_t ks_ge = 0;
  std::size_t ad_ge = 0;
  std::vector<bool> label = p.label;
  Rng rng(options.seed);
  for (std::size_t r = 0; r < options.permutations; ++r) {
    // Fisher-Yates shuffle of the labels.
    for (std::size_t k = label.size(); k > 1; --k) {
      const std::size_t j = rng.below(k);
      const bool t = label[k - 1];
      label[k - 1] = label[j];
      label[j] = t;
    }
    // Tolerance: equal statistics up to rounding count as "at least as large".
    if (ks_of(p, label) >= c.ks * (1 - 1e-12)) ++ks_ge;
    if (ad_of(p, label) >= c.ad * (1 - 1e-12)) ++ad_ge;
  }
  const double R = static_cast<double>(options.permutations);
  c.ks_p = (1.0 + static_cast<double>(ks_ge)) / (1.0 + R);
  c.ad_p = (1.0 + static_cast<double>(ad_ge)) / (1.0 + R);

  PowerLawOptions fit = options.fit;
  fit.kind = MassKind::continuous;
  c.fit_a = fit_power_law(xa, fit, "sample a above the common cut");
  c.fit_b = fit_power_law(xb, fit, "sample b above the common cut");
  c.tau_difference = c.fit_a.tau - c.fit_b.tau;
  c.tau_difference_err = std::hypot(c.fit_a.tau_err, c.fit_b.tau_err);
  const double z = two_sided_normal_quantile(options.confidence);
  c.tau_difference_low = c.tau_difference - z * c.tau_difference_err;
  c.tau_difference_high = c.tau_difference + z * c.tau_difference_err;

  LogBinOptions bins;
  bins.bins_per_decade = options.bins_per_decade;
  bins.lower = c.cut;
  bins.upper = std::max(*std::max_element(xa.begin(), xa.end()), *std::max_element(xb.begin(), xb.end()));
  c.bins_a = log_binned_density(xa, bins);
  c.bins_b = log_binned_density(xb, bins);
  return c;
}

}  // namespace shellfrag
