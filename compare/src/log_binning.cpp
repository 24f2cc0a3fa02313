#include "shellfrag/compare/log_binning.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mass_check.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

std::vector<double> log_bin_edges(double smallest, double largest, const LogBinOptions& options) {
  if (!(options.bins_per_decade > 0.0) || !std::isfinite(options.bins_per_decade)) {
    throw InputError("log binning: bins_per_decade = " + shortest_decimal(options.bins_per_decade) +
                     " must be finite and > 0");
  }
  if (!(options.lower >= 0.0) || !(options.upper >= 0.0) || !std::isfinite(options.lower) ||
      !std::isfinite(options.upper)) {
    throw InputError("log binning: lower and upper must be finite and >= 0");
  }
  double lo = options.lower > 0 ? options.lower : (options.integer_edges ? smallest - 0.5 : smallest);
  const double hi = options.upper > 0 ? options.upper : largest;
  // The lowest edge goes to the half-integer at or below it, so that a mass equal to `lower`
  // is binned; the others to floor(e) + 1/2.
  if (options.integer_edges) lo = std::max(std::floor(lo - 0.5) + 0.5, 0.5);
  if (!(hi >= lo)) {
    throw InputError("log binning: upper = " + shortest_decimal(hi) + " is below lower = " + shortest_decimal(lo));
  }
  const double step = 1.0 / options.bins_per_decade;
  std::vector<double> edges{lo};
  for (std::size_t k = 1;; ++k) {
    double e = lo * std::pow(10.0, static_cast<double>(k) * step);
    if (options.integer_edges) e = std::floor(e) + 0.5;
    if (e <= edges.back()) continue;  // merged with the previous edge
    edges.push_back(e);
    if (e > hi) break;
    if (edges.size() > 100000) throw InputError("log binning: more than 100000 bins (bins_per_decade too large?)");
  }
  return edges;
}

std::vector<LogBin> log_binned_density(std::span<const double> masses, const LogBinOptions& options) {
  require_masses(masses, "log binning");
  const auto [mn, mx] = std::minmax_element(masses.begin(), masses.end());
  const std::vector<double> edges = log_bin_edges(*mn, *mx, options);
  std::vector<std::size_t> counts(edges.size() - 1, 0);
  for (const double m : masses) {
    if (m < edges.front() || m >= edges.back()) continue;
    if (options.upper > 0 && m > options.upper) continue;
    const auto k = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), m) - edges.begin()) - 1;
    ++counts[k];
  }
  const double n = static_cast<double>(masses.size());
  std::vector<LogBin> bins;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] == 0) continue;
    LogBin b;
    b.lower = edges[k];
    b.upper = edges[k + 1];
    b.centre = std::sqrt(b.lower * b.upper);
    b.count = counts[k];
    const double width = b.upper - b.lower;
    b.density = static_cast<double>(b.count) / (n * width);
    b.error = std::sqrt(static_cast<double>(b.count)) / (n * width);
    bins.push_back(b);
  }
  return bins;
}

std::vector<CcdfPoint> complementary_cdf(std::span<const double> masses) {
  require_masses(masses, "log binning");
  std::vector<double> sorted(masses.begin(), masses.end());
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  std::vector<CcdfPoint> out;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0 && sorted[i] == sorted[i - 1]) continue;
    out.push_back({sorted[i], static_cast<double>(sorted.size() - i) / n});
  }
  return out;
}

}  // namespace shellfrag
