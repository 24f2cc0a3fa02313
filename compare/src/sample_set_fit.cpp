#include "shellfrag/compare/sample_set_fit.hpp"

#include <algorithm>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

FittedSample fit_sample_file(const std::string& path, const SampleSetOptions& o) {
  FittedSample r;
  r.name = path;
  r.sample = read_mass_sample(path, o.read).sample;
  // The readers set total_mass (the sum of the masses when the file states none).
  r.table = fit_every_estimator(r.sample.masses, r.sample.total_mass, o.fit, path);
  return r;
}

std::vector<UnitAverage> average_per_unit(const std::vector<FittedSample>& samples) {
  std::vector<UnitAverage> averages;
  std::vector<std::string> units;
  for (const auto& r : samples) {
    if (std::find(units.begin(), units.end(), r.sample.unit) == units.end()) units.push_back(r.sample.unit);
  }
  for (const auto& unit : units) {
    std::vector<EventMoments> events;
    for (const auto& r : samples) {
      if (r.sample.unit == unit) events.push_back(r.table.moments);
    }
    if (events.size() > 1) averages.push_back({unit, average_moments(events)});
  }
  return averages;
}

std::vector<SamplePair> compare_every_pair(const std::vector<FittedSample>& samples, const SampleSetOptions& o) {
  TwoSampleOptions t;
  t.by = o.normalisation;
  t.permutations = o.permutations;
  t.seed = o.fit.seed;
  t.confidence = o.fit.confidence;
  t.bins_per_decade = o.fit.bins_per_decade;
  t.fit.min_tail = o.fit.min_tail;
  std::vector<SamplePair> pairs;
  for (std::size_t a = 0; a < samples.size(); ++a) {
    for (std::size_t b = a + 1; b < samples.size(); ++b) {
      try {
        pairs.push_back({a, b, compare_samples(samples[a].sample, samples[b].sample, t)});
      } catch (const Error& e) {
        throw InputError(samples[a].name + " vs " + samples[b].name + ": " + e.what());
      }
    }
  }
  return pairs;
}

}  // namespace

std::string_view normalisation_name(Normalisation by) { return by == Normalisation::total_mass ? "total" : "mean"; }

SampleSetFit fit_sample_files(const std::vector<std::string>& paths, const SampleSetOptions& options,
                              const EstimatorOptionNames& names) {
  if (const std::string problem = estimator_option_problem(options.fit, names); !problem.empty()) {
    throw UsageError(problem);
  }
  SampleSetFit fit;
  fit.options = options;
  for (const auto& path : paths) fit.samples.push_back(fit_sample_file(path, options));
  fit.pairs = compare_every_pair(fit.samples, options);
  fit.averages = average_per_unit(fit.samples);
  return fit;
}

}  // namespace shellfrag
