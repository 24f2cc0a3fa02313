#pragma once
// The numbers the report shows for its samples, computed once by compare/'s estimators and
// shared by the sections: per sample the maximum-likelihood tau (xmin by KS, bootstrap
// interval, goodness-of-fit p), the least-squares line through the log-binned F(m) (the
// papers' estimator, from xmin up, as `shellfrag fit`'s ls_logbin), F(m/M_tot) on log bins
// common to all samples, and the paper's moments; per experiment-model pair the two-sample
// tests and the difference of tau (two_sample_test.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/log_binned_line.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/compare/power_law_bootstrap.hpp"
#include "shellfrag/compare/power_law_fit.hpp"
#include "shellfrag/compare/two_sample_test.hpp"

namespace shellfrag::report {

struct FitOptions {
  std::size_t bootstrap = 200;  // replicates of the tau interval (0: none)
  std::size_t gof = 100;        // replicates of the goodness-of-fit p (0: none)
  std::size_t permutations = 999;
  double confidence = 0.95;
  double bins_per_decade = 5;
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: all cores (results do not depend on it)
};

struct LabelledSample {
  std::string label;  // legend name
  std::string role;   // "experiment" or "model"
  MassSample sample;
  // Break-up events pooled in the sample: the images (eggs) of an experiment file, 1 for a
  // run. Masses are compared as fractions of one event's mass, total_mass / events (the
  // paper's F(m / M_tot) of one egg, averaged over eggs).
  std::size_t events = 1;
  bool synthetic = false;  // every image says in its file that it is synthetic (render-scan)
  std::string source;      // the file it came from, for messages
  // The break-up events one by one (masses, total mass), for the paper's per-event moments:
  // an experiment's images (/images/NAME/area_px, @total_px), a run's one sample. Empty:
  // moments are left out (a pooled sample of several events has no per-event Mmax).
  std::vector<std::pair<std::vector<double>, double>> per_event;
};

struct SampleFit {
  std::string label, role, unit;
  bool synthetic = false;  // LabelledSample::synthetic
  MassKind kind = MassKind::continuous;
  std::size_t n = 0;
  double total_mass = 0;
  std::size_t events = 1;
  double event_mass = 0;        // total_mass / events: what masses are divided by in F(m / M_tot)
  double resolution_limit = 0;  // in the sample's unit (dust cut-off, one node's mass)
  PowerLawFit mle;
  BootstrapInterval interval;  // replicates = 0 when not run
  GoodnessOfFit gof;           // replicates = 0 when not run
  std::optional<LogBinnedLineFit> ls;
  std::string ls_error;          // why there is no least-squares line
  std::vector<LogBin> own_bins;  // F(m) in the sample's unit
  std::vector<LogBin> bins;      // F(x) of x = m / total_mass on the common edges
  // Per-event moments (M2/M1, Mmax/Mtot, M2nd/Mtot of each event) averaged over the events
  // with standard errors (compare's average_moments); nullopt without per-event tables.
  std::optional<MomentAverages> moments;
  std::size_t input = 0;  // index of its LabelledSample
  double seconds = 0;     // time the fits took
};

// tau of both samples above one common xmin (of m / event mass): the larger of the two xmins
// their own KS scans chose in the compared range. Like for like: the ML tau of a mass
// distribution that is not one power law depends on where the fit starts.
struct CommonRangeTau {
  double xmin = 0;  // of m / event mass
  PowerLawFit a, b;
  double difference = 0, error = 0, low = 0, high = 0;  // tau_a - tau_b, sqrt(err_a^2 + err_b^2), interval
  std::string error_text;                               // why it could not be fitted
};

struct PairComparison {
  std::string a, b;  // labels (a: experiment, b: model)
  std::optional<TwoSampleComparison> result;
  std::string error;  // why it could not be run
  CommonRangeTau common;
  // tau agree: the interval of tau_a - tau_b above the common xmin holds 0.
  [[nodiscard]] bool tau_agree() const {
    return result && common.error_text.empty() && common.low <= 0 && 0 <= common.high;
  }
};

// A sample that could not be fitted (too few masses, ...): shown as a "no fit" row and left
// out of the figures and comparisons, instead of aborting the report.
struct FailedFit {
  std::string label, role, error;  // error names the file
  std::size_t input = 0;
};

struct FitResults {
  std::vector<SampleFit> samples;  // the fitted ones, in input order
  std::vector<FailedFit> failed;
  std::size_t inputs = 0;  // LabelledSamples given
  std::vector<PairComparison> comparisons;
  double common_lower = 0;  // lowest common edge of x = m / event_mass
  FitOptions options;
  double fit_seconds = 0, comparison_seconds = 0;
};

// Fits every sample (InputError from the estimators names the sample's label) and compares
// every experiment with every model; with only one role present, every pair of samples.
FitResults fit_samples(const std::vector<LabelledSample>& samples, const FitOptions& options);

}  // namespace shellfrag::report
