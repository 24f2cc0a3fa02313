#pragma once
// Every estimator of tau on one fragment-mass sample, side by side: the table that
// `shellfrag fit` prints and the Python module's fit() returns (one implementation, so both
// give the same numbers for the same seed).
//   mle          maximum likelihood above xmin chosen by the KS distance, bootstrap interval
//                and goodness-of-fit p (power_law_fit, power_law_bootstrap);
//   mle_bounded  the power law truncated at xmax (bounded_power_law);
//   mle_cutoff   the power law with an exponential cut-off m0 (cutoff_power_law);
//   ls_logbin    the least-squares line through the log-binned F(m) (the papers' estimator);
// with the likelihood-ratio tests against other tails (vuong_test) and the paper's moments.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/log_binned_line.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/power_law_bootstrap.hpp"
#include "shellfrag/compare/power_law_fit.hpp"
#include "shellfrag/compare/vuong_test.hpp"

namespace shellfrag {

struct EstimatorOptions {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::optional<MassKind> kind;  // nullopt: discrete when every mass is a whole number
  double xmin = nan;             // NaN: scanned by the KS distance
  double xmax = nan;             // bounded fit's upper bound; NaN: the largest mass
  std::size_t min_tail = 10;     // fewest masses at or above a candidate xmin
  bool exhaustive_scan = false;  // KS distance at every candidate xmin (O(n^2))
  double bins_per_decade = 5.0;
  double ls_lower = nan, ls_upper = nan;  // bin centres of the least-squares line; NaN: xmin, inf
  std::size_t bootstrap = 200;            // replicates of the tau interval (0: none)
  std::size_t gof = 200;                  // replicates of the goodness-of-fit p (0: none)
  double confidence = 0.95;
  std::uint64_t seed = 1;     // of the bootstrap and goodness-of-fit replicates
  unsigned threads = 0;       // 0: all cores; results do not depend on it
  double significance = 0.1;  // level below which a likelihood-ratio test decides
};

// One row of the table, whatever the method; NaN where a method has no such number.
struct EstimatorRow {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::string method;  // "mle", "mle_bounded", "mle_cutoff", "ls_logbin"
  std::size_t n = 0;
  std::size_t n_tail = 0;
  double tau = nan;
  double tau_err = nan;
  double tau_low = nan;  // bootstrap interval (mle only)
  double tau_high = nan;
  double xmin = nan;
  double xmax = nan;  // NaN: unbounded
  double ks = nan;
  double p_value = nan;  // goodness of fit (mle only)
  double m0 = nan;
  double m0_err = nan;
  double log_likelihood = nan;
  std::string error = {};  // why a secondary method gave no result (the others still stand)
};

struct EstimatorTable {
  MassKind kind = MassKind::continuous;
  PowerLawFit mle;
  BootstrapInterval interval;      // replicates = 0 when not run
  GoodnessOfFit gof;               // replicates = 0 when not run
  std::vector<EstimatorRow> rows;  // mle first, then mle_bounded, mle_cutoff, ls_logbin
  std::vector<VuongResult> vuong;
  std::string vuong_error;             // empty unless the tests could not be run
  std::vector<LogBin> bins;            // F(m) in the sample's unit
  std::optional<LogBinnedLineFit> ls;  // the ls_logbin row's line (with its intercept, to draw it)
  EventMoments moments;                // of the masses as one event of mass total_mass

  // The row of `method` ("mle", "mle_bounded", "mle_cutoff", "ls_logbin"); nullptr if none.
  [[nodiscard]] const EstimatorRow* row(std::string_view method) const;
};

// Fits the masses (each finite and > 0; total_mass: the body's mass, >= their sum, for the
// moments). Throws InputError (prefixed by `where`) when the main maximum-likelihood fit is
// impossible or an option is out of range; a secondary method that fails says why in its row.
EstimatorTable fit_every_estimator(std::span<const double> masses, double total_mass, const EstimatorOptions& options,
                                   std::string_view where = "sample");

// How a caller names the options in its messages: the library's and Python's field names by
// default, the command passes its flags ("--xmin").
struct EstimatorOptionNames {
  std::string_view xmin = "xmin", xmax = "xmax", min_tail = "min_tail", confidence = "confidence",
                   bins_per_decade = "bins_per_decade", ls_range = "least-squares range", significance = "significance";
};

// The first option out of range as a one-line message naming it; empty when all are valid.
// fit_every_estimator refuses such options with this message.
std::string estimator_option_problem(const EstimatorOptions& options, const EstimatorOptionNames& names = {});

}  // namespace shellfrag
