#include "shellfrag/report/sample_fits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "shellfrag/compare/normal_quantile.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag::report {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One sample's estimator table, its F(m) on the common bins and its per-event moments; a
// failed ML fit goes to out.failed instead.
void fit_one_sample(const LabelledSample& s, std::size_t index, double lower, const FitOptions& o, FitResults& out) {
  const auto t0 = std::chrono::steady_clock::now();
  SampleFit f;
  f.input = index;
  f.label = s.label;
  f.role = s.role;
  f.synthetic = s.synthetic;
  f.unit = s.sample.unit;
  f.n = s.sample.masses.size();
  f.total_mass = s.sample.total_mass;
  f.events = std::max<std::size_t>(1, s.events);
  f.event_mass = f.total_mass / static_cast<double>(f.events);
  f.resolution_limit = s.sample.resolution_limit;
  const auto& m = s.sample.masses;
  try {
    f.table = fit_every_estimator(m, f.total_mass, o, s.source.empty() ? s.label : s.source);
  } catch (const Error& e) {
    out.failed.push_back({s.label, s.role, e.what(), index});
    return;
  }
  std::vector<double> x(m.size());
  std::transform(m.begin(), m.end(), x.begin(), [&](double v) { return v / f.event_mass; });
  LogBinOptions common;
  common.bins_per_decade = o.bins_per_decade;
  common.lower = lower;
  f.bins = log_binned_density(x, common);
  if (!s.per_event.empty()) {
    std::vector<EventMoments> events;
    try {
      for (const auto& [masses, total] : s.per_event) {
        if (!masses.empty() && total > 0) events.push_back(event_moments(masses, total));
      }
      if (!events.empty()) f.moments = average_moments(events);
    } catch (const Error&) {
      f.moments.reset();  // an event with bad masses: no moments rather than wrong ones
    }
  }
  f.seconds = seconds_since(t0);
  out.samples.push_back(std::move(f));
}

// One experiment-against-model (or any) pair: the two-sample tests, and tau of both from the
// larger of their two xmin.
PairComparison compare_pair(const LabelledSample& first, const LabelledSample& second, const TwoSampleOptions& to,
                            const FitOptions& o) {
  PairComparison c{first.label, second.label, std::nullopt, {}, {}};
  // Normalised by one event's mass (compare divides by total_mass).
  MassSample a = first.sample, b = second.sample;
  a.total_mass /= static_cast<double>(std::max<std::size_t>(1, first.events));
  b.total_mass /= static_cast<double>(std::max<std::size_t>(1, second.events));
  try {
    c.result = compare_samples(a, b, to);
  } catch (const Error& e) {
    c.error = e.what();
  }
  if (c.result) {
    CommonRangeTau& t = c.common;
    const auto& r = *c.result;
    t.xmin = std::max(r.fit_a.xmin, r.fit_b.xmin);
    const auto scaled = [&](const MassSample& s) {
      std::vector<double> x;
      for (const double m : s.masses) x.push_back(m / s.total_mass);
      return x;
    };
    PowerLawOptions fixed;
    fixed.xmin = t.xmin;
    try {
      t.a = fit_power_law(scaled(a), fixed, first.label);
      t.b = fit_power_law(scaled(b), fixed, second.label);
      t.difference = t.a.tau - t.b.tau;
      t.error = std::hypot(t.a.tau_err, t.b.tau_err);
      const double z = two_sided_normal_quantile(o.confidence);
      t.low = t.difference - z * t.error;
      t.high = t.difference + z * t.error;
    } catch (const Error& e) {
      t.error_text = e.what();
    }
  }
  return c;
}

}  // namespace

FitResults fit_samples(const std::vector<LabelledSample>& samples, const FitOptions& o) {
  // An option out of range is the caller's mistake, not a sample that cannot be fitted.
  if (const std::string problem = estimator_option_problem(o); !problem.empty()) throw UsageError(problem);
  FitResults out;
  out.options = o;
  const auto t_fit = std::chrono::steady_clock::now();
  double lower = std::numeric_limits<double>::infinity();
  for (const auto& s : samples) {
    for (const double m : s.sample.masses)
      lower = std::min(lower, m * static_cast<double>(s.events) / s.sample.total_mass);
  }
  out.common_lower = lower;
  out.inputs = samples.size();
  for (std::size_t index = 0; index < samples.size(); ++index) fit_one_sample(samples[index], index, lower, o, out);
  out.fit_seconds = seconds_since(t_fit);

  const auto t_cmp = std::chrono::steady_clock::now();
  const bool both = std::any_of(samples.begin(), samples.end(), [](const auto& s) { return s.role == "experiment"; }) &&
                    std::any_of(samples.begin(), samples.end(), [](const auto& s) { return s.role == "model"; });
  TwoSampleOptions to;
  to.permutations = o.permutations;
  to.seed = o.seed;
  to.confidence = o.confidence;
  to.bins_per_decade = o.bins_per_decade;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (std::size_t j = both ? 0 : i + 1; j < samples.size(); ++j) {
      if (both && (samples[i].role != "experiment" || samples[j].role != "model")) continue;
      const auto failed = [&](std::size_t k) {
        return std::any_of(out.failed.begin(), out.failed.end(), [&](const FailedFit& f) { return f.input == k; });
      };
      if (failed(i) || failed(j)) continue;
      out.comparisons.push_back(compare_pair(samples[i], samples[j], to, o));
    }
  }
  out.comparison_seconds = seconds_since(t_cmp);
  return out;
}

}  // namespace shellfrag::report
