#pragma once
// Maximum-likelihood power law p(m) ~ m^-tau for m >= xmin, with xmin chosen by the smallest
// Kolmogorov-Smirnov distance (Clauset, Shalizi and Newman, SIAM Review 51, 661, 2009; CSN).
//
//  continuous  p(m) = (tau-1)/xmin (m/xmin)^-tau;  tau_hat = 1 + n / sum ln(m_i/xmin)   (CSN 3.1)
//              analytic error (tau_hat - 1)/sqrt(n)                                    (CSN 3.2)
//  discrete    P(m) = m^-tau / zeta(tau, xmin) (Hurwitz zeta, GSL);  tau_hat maximises
//              L = -tau sum ln m_i - n ln zeta(tau, xmin) exactly (Brent; L is concave in tau)
//              analytic error 1/sqrt(n d^2/dtau^2 ln zeta(tau, xmin))                    (CSN 3.6)
//
// A pure power law on [xmin, inf) is normalisable only for tau > 1; both estimators always
// return tau > 1 (an exponent tau <= 1 in the data shows up as tau close to 1 with a large KS
// distance; fit the bounded or cut-off model then). Nothing here assumes tau > 2: no moment
// of the distribution is used.
//
// KS distance of the tail (n_tail masses >= xmin) against the fitted model: the supremum of
// |S(m) - P(m)| over all m, both sides of every jump of the empirical CDF S (continuous), or
// over every integer (discrete: both CDFs are step functions; CSN's plfit does the same).
//
// The xmin scan. Candidates are the distinct masses with at least `min_tail` masses at or
// above them, the largest distinct mass excluded. Per candidate the MLE is O(1) from suffix
// sums of ln m over the sorted distinct values (continuous; discrete adds ~20 zeta calls), but
// the KS distance is O(distinct values in the tail). Scanning every candidate is therefore
// O(U^2) for U distinct values (10^12 for 10^6 continuous masses), so:
//   - exhaustive when the work, the sum over candidates of their tail's distinct values (x3
//     for discrete data, whose KS needs three exp/log per value instead of one), is at most
//     exhaustive_work (2e6: about 10 ms; samples up to ~2000 distinct masses);
//   - otherwise a hierarchical grid: a coarse level of `grid_points` candidates evenly spaced
//     in rank plus `grid_points` with tail sizes evenly spaced in log; then repeatedly
//     `grid_points` candidates evenly spaced in rank between the neighbours of the best one,
//     until neighbours are adjacent (about 6 levels, ~140 KS distances for 10^6 masses); then
//     a polish: every candidate within +-w of the best, w spending about 0.2 exhaustive_work
//     (+-68 candidates for 10^4 masses, +-2 for 10^6). The KS curve is flat and noisy near
//     its minimum: the default finds the exhaustive xmin in 7-9 of 10 samples of 10^4
//     masses, tau within 0.6 of its standard error otherwise (bench/power_law_fit_bench.cpp).
//     ScanStats says which way was taken and how many KS distances were computed.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace shellfrag {

enum class MassKind { continuous, discrete };
std::string_view kind_name(MassKind kind);  // "continuous", "discrete"

// A sample prepared once: distinct values ascending with their counts and suffix sums.
struct SortedMasses {
  std::vector<double> value;             // distinct masses, ascending
  std::vector<std::size_t> at_or_above;  // number of masses >= value[i]; size U
  std::vector<double> log_value;         // ln value[i]
  std::vector<double> suffix_log_sum;    // sum of ln m over masses >= value[i]; size U + 1 (0 at U)
  std::size_t n = 0;

  [[nodiscard]] std::size_t distinct() const { return value.size(); }
  [[nodiscard]] std::size_t count(std::size_t i) const {
    return at_or_above[i] - (i + 1 < value.size() ? at_or_above[i + 1] : 0);
  }
  // Index of the first distinct value >= x (distinct() if none).
  [[nodiscard]] std::size_t index_at_or_above(double x) const;
};

// Throws InputError ("where: ...") for an empty sample or a mass that is not finite and > 0,
// and for non-integer masses when kind is discrete.
SortedMasses sort_masses(std::span<const double> masses, MassKind kind, std::string_view where = "sample");

struct PowerLawOptions {
  MassKind kind = MassKind::continuous;
  double xmin = std::numeric_limits<double>::quiet_NaN();  // fixed xmin; NaN: scan by KS
  std::size_t min_tail = 10;                               // fewest masses >= xmin a candidate may leave
  double exhaustive_work = 2e6;                            // see the scan above; infinity: always exhaustive
  std::size_t grid_points = 24;                            // per level of the hierarchical scan, >= 4
};

struct ScanStats {
  bool exhaustive = true;
  std::size_t candidates = 0;      // candidates allowed
  std::size_t ks_evaluations = 0;  // KS distances computed
};

struct PowerLawFit {
  MassKind kind = MassKind::continuous;
  double tau = 0.0;
  double tau_err = 0.0;  // analytic standard error (CSN 3.2 / 3.6)
  double xmin = 0.0;
  std::size_t n = 0;            // whole sample
  std::size_t n_tail = 0;       // masses >= xmin
  double ks = 0.0;              // KS distance of the tail to the fit
  double log_likelihood = 0.0;  // of the tail at tau
  ScanStats scan;
};

// Fits the tail of `masses`. InputError ("where: ...") for bad masses, a fixed xmin above all
// but fewer than 2 distinct masses, fewer than `min_tail` masses at or above any candidate, or
// all masses equal.
PowerLawFit fit_power_law(std::span<const double> masses, const PowerLawOptions& options,
                          std::string_view where = "sample");
PowerLawFit fit_power_law(const SortedMasses& sorted, const PowerLawOptions& options,
                          std::string_view where = "sample");

// The MLE of tau for the tail at or above distinct value index i, its log-likelihood and KS
// distance: one candidate of the scan.
struct TailFit {
  double tau = 0.0;
  double log_likelihood = 0.0;
  double ks = 0.0;
};
TailFit fit_tail(const SortedMasses& sorted, std::size_t i, MassKind kind);

// ln zeta(tau, xmin) (Hurwitz zeta), the log-normalisation of the discrete power law; NaN
// unless tau > 1.
double log_hurwitz_zeta(double tau, double xmin);

}  // namespace shellfrag
