#pragma once
// Resampling around the power-law fit (power_law_fit.hpp), both re-running the whole estimator
// (the xmin scan included) on every replicate, so that the uncertainty of xmin is part of the
// result (Clauset, Shalizi and Newman, SIAM Review 51, 661, 2009, sections 3.4 and 4.1):
//
//  interval  nonparametric bootstrap: n masses drawn with replacement from the sample, refit;
//            the percentile interval of tau at `confidence`, and the standard deviation of the
//            replicate taus;
//  p-value   semi-parametric bootstrap: each synthetic sample of n masses takes, with
//            probability n_tail / n, a draw from the fitted power law above xmin (discrete
//            draws for discrete fits), otherwise a uniform pick among the observed masses
//            below xmin; refit with xmin re-estimated; p = fraction of replicates whose KS
//            distance is >= the observed one. p < 0.1 rules the power law out (CSN 4.1).
//            Its resolution is 1/replicates (CSN use 2500 for +-0.01).
//
// Replicate r draws from Rng::stream(seed, r) and results are stored by r, so the answer is the
// same for any thread count. A replicate whose fit fails (too few distinct masses) is counted
// in `failed` and left out.
#include <cstdint>
#include <span>

#include "shellfrag/compare/power_law_fit.hpp"

namespace shellfrag {

struct BootstrapOptions {
  std::size_t replicates = 200;  // >= 1
  double confidence = 0.95;      // in (0, 1)
  std::uint64_t seed = 1;
  unsigned threads = 1;  // 0: std::thread::hardware_concurrency()
};

struct BootstrapInterval {
  double tau_low = 0.0;  // percentile interval of the replicate taus
  double tau_high = 0.0;
  double tau_sd = 0.0;   // standard deviation of the replicate taus
  double xmin_sd = 0.0;  // standard deviation of the replicate xmins
  std::size_t replicates = 0;
  std::size_t failed = 0;
};

// `options` are those of the fit being bootstrapped (a fixed xmin stays fixed).
BootstrapInterval bootstrap_tau(std::span<const double> masses, const PowerLawOptions& options,
                                const BootstrapOptions& bootstrap);

struct GoodnessOfFit {
  double p_value = 0.0;
  double ks = 0.0;  // the observed KS distance
  std::size_t replicates = 0;
  std::size_t failed = 0;
};

// `fit` is fit_power_law(masses, options).
GoodnessOfFit goodness_of_fit(std::span<const double> masses, const PowerLawFit& fit, const PowerLawOptions& options,
                              const BootstrapOptions& bootstrap);

}  // namespace shellfrag
