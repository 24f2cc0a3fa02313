#pragma once
// Several fragment-mass samples fitted side by side, the analysis of `shellfrag fit`: every
// estimator of tau on each sample (estimator_table), the paper's moments averaged over the
// samples of one unit, and each pair of samples compared (two_sample_test). Written as one JSON
// object or as the human-readable table, by the two writers below and nowhere else.
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/compare/estimator_table.hpp"
#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/compare/two_sample_test.hpp"
#include "shellfrag/core/json_writer.hpp"

namespace shellfrag {

struct SampleSetOptions {
  SampleReadOptions read;
  EstimatorOptions fit;
  Normalisation normalisation = Normalisation::total_mass;  // of the pair comparisons
  std::size_t permutations = 999;                           // of the two-sample p-values
};

std::string_view normalisation_name(Normalisation by);  // "total", "mean"

struct FittedSample {
  std::string name;  // the file it came from
  MassSample sample;
  EstimatorTable table;
};

struct SamplePair {
  std::size_t a = 0;  // indices into SampleSetFit::samples, a < b
  std::size_t b = 0;
  TwoSampleComparison comparison;
};

// Averages over events are taken per unit: experiments (px) and simulations (kg) are
// different ensembles, and M2/M1 in px cannot be averaged with M2/M1 in kg.
struct UnitAverage {
  std::string unit;
  MomentAverages average;
};

struct SampleSetFit {
  SampleSetOptions options;
  std::vector<FittedSample> samples;
  std::vector<SamplePair> pairs;      // every pair, in the order (0,1), (0,2), ..., (1,2), ...
  std::vector<UnitAverage> averages;  // one per unit with two or more samples
};

// Reads and fits each file. Throws InputError naming the file (or the pair) at fault, and
// UsageError for options out of range (named as `names` says).
SampleSetFit fit_sample_files(const std::vector<std::string>& paths, const SampleSetOptions& options,
                              const EstimatorOptionNames& names = {});

// One JSON object: written_by, command, seed and replicates, then "fits", "vuong", "moments",
// "comparisons" and "log_bins".
void write_json(JsonWriter& json, const SampleSetFit& fit, std::string_view command);

// The table: per sample its estimators, likelihood-ratio tests and moments, then the
// averages per unit and the pair comparisons.
void write_text(std::FILE* out, const SampleSetFit& fit);

}  // namespace shellfrag
