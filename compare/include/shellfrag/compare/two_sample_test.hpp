#pragma once
// Experiment against model: two mass samples compared on a common, normalised footing.
//
//  1. Masses are divided by a scale per sample: the body's total mass (default; F(m/Mtot) as
//     in Wittel et al.) or the sample's mean mass.
//  2. Only the range both resolve is compared: normalised masses >= cut, cut = the larger of
//     the two normalised lower resolution limits (a sample's resolution_limit, or its smallest
//     mass when it states none).
//  3. There: two-sample Kolmogorov-Smirnov D = sup |F_a - F_b| and the Anderson-Darling
//     statistic A^2_akN of Scholz and Stephens (JASA 82, 918, 1987, eq. 7, the midrank form
//     that handles ties, k = 2). p-values by a seeded permutation test (labels shuffled over
//     the pooled sample; p = (1 + #{stat* >= stat}) / (1 + permutations)), valid with ties and
//     small samples; the asymptotic KS p-value (Kolmogorov distribution with Stephens'
//     correction, conservative with ties) is given too.
//  4. tau of each restricted sample by maximum likelihood (power_law_fit.hpp, xmin scanned
//     above the cut) and the difference tau_a - tau_b with its normal interval from the two
//     analytic errors, sqrt(err_a^2 + err_b^2).
//  5. F(m) of both on common log bins from the cut up (log_binning.hpp).
#include <cstdint>
#include <vector>

#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/compare/power_law_fit.hpp"

namespace shellfrag {

enum class Normalisation { total_mass, mean };

struct TwoSampleOptions {
  Normalisation by = Normalisation::total_mass;
  std::size_t permutations = 999;
  std::uint64_t seed = 1;
  double confidence = 0.95;      // of the tau-difference interval
  double bins_per_decade = 5.0;  // of the common bins
  PowerLawOptions fit;           // kind is forced to continuous (normalised masses)
};

struct TwoSampleComparison {
  double scale_a = 0.0;  // what the masses were divided by
  double scale_b = 0.0;
  double cut = 0.0;     // normalised lower limit of the compared range
  std::size_t n_a = 0;  // masses >= cut
  std::size_t n_b = 0;
  double ks = 0.0;
  double ks_p = 0.0;             // permutation
  double ks_p_asymptotic = 0.0;  // Kolmogorov distribution
  double ad = 0.0;               // A^2_akN
  double ad_p = 0.0;             // permutation
  std::size_t permutations = 0;
  PowerLawFit fit_a;
  PowerLawFit fit_b;
  double tau_difference = 0.0;  // fit_a.tau - fit_b.tau
  double tau_difference_err = 0.0;
  double tau_difference_low = 0.0;
  double tau_difference_high = 0.0;
  std::vector<LogBin> bins_a;  // on common edges
  std::vector<LogBin> bins_b;
};

// InputError when a sample is empty, has no total mass (total_mass normalisation), or fewer
// than 2 masses of either sample lie above the cut; the power-law fits may throw as
// fit_power_law does.
TwoSampleComparison compare_samples(const MassSample& a, const MassSample& b, const TwoSampleOptions& options);

// The statistics alone, on two samples given as they are.
double ks_two_sample(std::span<const double> a, std::span<const double> b);
double ad_two_sample(std::span<const double> a, std::span<const double> b);
// Q_KS(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2), the Kolmogorov tail.
double kolmogorov_tail(double lambda);

}  // namespace shellfrag
