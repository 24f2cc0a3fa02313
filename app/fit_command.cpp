// shellfrag fit SAMPLE...: tau of each fragment-mass sample by every estimator side by side
// (maximum likelihood with xmin by KS, bounded, with exponential cut-off, and the least-squares
// line through the log-binned F(m)), bootstrap interval and goodness-of-fit p-value,
// likelihood-ratio tests, the paper's moments, and pairwise sample comparisons.
// A human-readable table by default; --json prints one JSON object.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/compare/ls_range.hpp"
#include "shellfrag/compare/sample_set_fit.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::app {
namespace {

struct FitOptions {
  std::vector<std::string> samples;
  SampleReadOptions read;
  bool json = false;
  bool discrete = false;
  bool continuous = false;
  std::string ls_range;  // "LO:HI"
  EstimatorOptions fit;  // the options bind to it; kind and the ls range are set from the two above
  std::string normalise{normalisation_name(Normalisation::total_mass)};  // a key of `normalisations`
  std::size_t permutations = 999;
};

// --normalise names -> normalisation, named as the JSON names them (normalisation_name).
const std::map<std::string, Normalisation> normalisations{
    {std::string(normalisation_name(Normalisation::total_mass)), Normalisation::total_mass},
    {std::string(normalisation_name(Normalisation::mean)), Normalisation::mean}};

EstimatorOptions estimator_options(const FitOptions& o) {
  EstimatorOptions e = o.fit;
  if (o.discrete) e.kind = MassKind::discrete;
  if (o.continuous) e.kind = MassKind::continuous;
  if (!o.ls_range.empty()) std::tie(e.ls_lower, e.ls_upper) = parse_ls_range(o.ls_range);
  return e;
}

void run_fit(const FitOptions& o) {
  if (o.discrete && o.continuous) throw UsageError("--discrete and --continuous exclude each other");
  SampleSetOptions set;
  set.read = o.read;
  set.fit = estimator_options(o);  // --ls-range's own parse refuses a bad range
  set.normalisation = normalisations.at(o.normalise);
  set.permutations = o.permutations;
  // The flags' names in the messages.
  const EstimatorOptionNames flags{"--xmin",     "--xmax",      "--min-tail", "--confidence", "--bins-per-decade",
                                   "--ls-range", "significance"};
  const SampleSetFit fit = fit_sample_files(o.samples, set, flags);
  if (o.json) {
    JsonWriter json(std::cout);
    write_json(json, fit, command_line());
  } else {
    write_text(stdout, fit);
  }
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand(
      "fit", "Fit tau to mass samples (MLE with xmin by KS, bounded, cut-off, log-binned line) and compare them");
  sub->add_option("samples", o->samples, "Mass samples (HDF5, CSV with a mass column, or text)")->required();
  sub->add_flag("--json", o->json, "Print one JSON object instead of the table");
  sub->add_flag("--discrete", o->discrete, "Treat masses as integers (default when every mass is one)");
  sub->add_flag("--continuous", o->continuous, "Treat masses as real numbers");
  sub->add_option("--xmin", o->fit.xmin, "Fix xmin instead of scanning it by the KS distance")
      ->check(finite_positive());
  sub->add_option("--xmax", o->fit.xmax, "Upper bound of the bounded power law (default: the largest mass)")
      ->check(finite_positive());
  sub->add_option("--min-tail", o->fit.min_tail, "Fewest masses at or above a candidate xmin")
      ->check(CLI::Range(std::size_t{2}, std::size_t{1} << 40))
      ->capture_default_str();
  sub->add_flag("--exhaustive-scan", o->fit.exhaustive_scan,
                "Compute the KS distance at every candidate xmin (O(n^2))");
  sub->add_option("--bins-per-decade", o->fit.bins_per_decade, "Log bins per decade of mass")->capture_default_str();
  sub->add_option("--ls-range", o->ls_range, "Bin centres LO:HI for the least-squares line (default: xmin:)");
  sub->add_option("--bootstrap", o->fit.bootstrap, "Bootstrap replicates for the tau interval (0: none)")
      ->capture_default_str();
  sub->add_option("--gof", o->fit.gof, "Replicates for the goodness-of-fit p-value (0: none)")->capture_default_str();
  sub->add_option("--confidence", o->fit.confidence, "Confidence level of the intervals")->capture_default_str();
  sub->add_option("--seed", o->fit.seed, "Seed of the bootstrap and permutations (stored in the output)")
      ->check(seed_value())
      ->capture_default_str();
  sub->add_option("--threads", o->fit.threads, "Threads for the bootstrap (0: all cores); results do not depend on it")
      ->capture_default_str();
  sub->add_option("--normalise", o->normalise, "Comparisons: divide masses by the total or the mean mass")
      ->check(CLI::IsMember(normalisations))
      ->capture_default_str();
  sub->add_option("--permutations", o->permutations, "Permutations for the two-sample p-values")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str();
  sub->add_option("--significance", o->fit.significance, "Level below which a likelihood-ratio test decides")
      ->check(finite_in(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--group", o->read.hdf5_group, "HDF5 group holding the samples")->capture_default_str();
  sub->add_option("--column", o->read.csv_column, "CSV column holding the masses")->capture_default_str();
  sub->callback([o] { run_fit(*o); });
}

}  // namespace shellfrag::app
