#pragma once
// The log-binned mass distribution F(m) and the unbinned complementary CDF.
//
// Bins have equal width in log10 m: `bins_per_decade` per decade, edges
// e_k = lower * 10^(k / bins_per_decade). F = count / (n * (e_{k+1} - e_k)), the density of
// the masses per unit mass normalised by the whole sample (n = all masses given, also those
// below `lower`), so F integrates to the fraction of masses binned. Error bar: Poisson,
// sqrt(count) / (n * width). Centre: geometric, sqrt(e_k e_{k+1}). Empty bins are left out.
//
// Integer masses (pixel or node counts): every edge is moved to a half-integer, floor(e) + 1/2
// (the lowest to the half-integer at or below it, so that the masses >= lower are all binned),
// and edges that coincide are merged, so a bin [a + 1/2, b + 1/2) holds
// exactly the b - a possible integers its width claims (narrow bins at small m would
// otherwise hold no integer at all, or one integer in a width < 1, and F would zigzag).
#include <cstddef>
#include <span>
#include <vector>

namespace shellfrag {

struct LogBinOptions {
  double bins_per_decade = 5.0;  // > 0
  double lower = 0.0;            // lowest edge; 0: the smallest mass (minus 1/2 for integers)
  double upper = 0.0;            // masses above are not binned; 0: the largest mass
  bool integer_edges = false;    // half-integer edges (set for discrete data)
};

struct LogBin {
  double lower = 0.0;  // edges [lower, upper)
  double upper = 0.0;
  double centre = 0.0;  // sqrt(lower * upper)
  std::size_t count = 0;
  double density = 0.0;  // F = count / (n * width)
  double error = 0.0;    // sqrt(count) / (n * width)
};

// Non-empty bins in ascending order. InputError for an empty sample, non-positive or
// non-finite masses, or options out of range.
std::vector<LogBin> log_binned_density(std::span<const double> masses, const LogBinOptions& options);

// The bin edges the options give for masses in [smallest, largest] (all bins, empty or not).
std::vector<double> log_bin_edges(double smallest, double largest, const LogBinOptions& options);

// Complementary CDF P(M >= m) at each distinct mass m, ascending: (m, fraction of masses >= m).
struct CcdfPoint {
  double mass = 0.0;
  double fraction = 0.0;
};
std::vector<CcdfPoint> complementary_cdf(std::span<const double> masses);

}  // namespace shellfrag
