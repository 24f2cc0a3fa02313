#pragma once
// The numbers the report shows for its samples, computed once and shared by the sections: per
// sample compare/'s estimator table, the one `shellfrag fit` prints, with the same options and
// defaults (maximum-likelihood tau with xmin by KS, bootstrap interval and goodness-of-fit p;
// the bounded and cut-off power laws; the least-squares line through the log-binned F(m); the
// likelihood-ratio tests), then F(m/M_tot) on log bins common to all samples and the paper's
// per-event moments; per experiment-model pair the two-sample tests and the difference of tau
// (two_sample_test.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shellfrag/compare/estimator_table.hpp"
#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/compare/power_law_fit.hpp"
#include "shellfrag/compare/two_sample_test.hpp"

namespace shellfrag::report {

// The estimators' options and defaults are compare's (EstimatorOptions), so a report and
// `shellfrag fit` give one sample the same numbers; the pairs add their permutations.
struct FitOptions : EstimatorOptions {
  std::size_t permutations = 999;  // of the two-sample p-values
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
  EstimatorTable table;         // every estimator, F(m) in the sample's unit (table.bins)
  std::vector<LogBin> bins;     // F(x) of x = m / total_mass on the common edges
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
