// shellfrag fit SAMPLE...: tau of each fragment-mass sample by every estimator side by side
// (maximum likelihood with xmin by KS, bounded, with exponential cut-off, and the least-squares
// line through the log-binned F(m)), bootstrap interval and goodness-of-fit p-value,
// likelihood-ratio tests, the paper's moments, and pairwise sample comparisons.
// A human-readable table by default; --json prints one JSON object.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/compare/estimator_table.hpp"
#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/compare/two_sample_json.hpp"
#include "shellfrag/compare/two_sample_test.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag::app {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct FitOptions {
  std::vector<std::string> samples;
  SampleReadOptions read;
  bool json = false;
  bool discrete = false;
  bool continuous = false;
  std::string ls_range;             // "LO:HI"
  EstimatorOptions fit;             // the options bind to it; kind and the ls range are set from the two above
  std::string normalise = "total";  // a key of `normalisations`
  std::size_t permutations = 999;
};

// --normalise names -> normalisation (one table).
const std::map<std::string, Normalisation> normalisations{{"total", Normalisation::total_mass},
                                                          {"mean", Normalisation::mean}};

struct SampleResult {
  std::string name;
  MassSample sample;
  EstimatorTable table;
};

std::pair<double, double> parse_range(const std::string& text) {
  const auto colon = text.find(':');
  auto number = [&](const std::string& part) {
    if (part.empty()) return nan;
    const double v = parse_whole_number(part).value_or(nan);
    if (!std::isfinite(v) || v < 0) {
      throw UsageError("--ls-range '" + text + "': expected LO:HI with numbers >= 0 (either may be empty)");
    }
    return v;
  };
  if (colon == std::string::npos) throw UsageError("--ls-range '" + text + "': expected LO:HI");
  const double lo = number(text.substr(0, colon)), hi = number(text.substr(colon + 1));
  if (lo >= hi) throw UsageError("--ls-range '" + text + "': LO must be below HI");  // false when either is NaN
  return {lo, hi};
}

EstimatorOptions estimator_options(const FitOptions& o) {
  EstimatorOptions e = o.fit;
  if (o.discrete) e.kind = MassKind::discrete;
  if (o.continuous) e.kind = MassKind::continuous;
  if (!o.ls_range.empty()) std::tie(e.ls_lower, e.ls_upper) = parse_range(o.ls_range);
  return e;
}

SampleResult fit_sample(const std::string& path, const FitOptions& o) {
  SampleResult r;
  r.name = path;
  r.sample = read_mass_sample(path, o.read).sample;
  // The readers set total_mass (the sum of the masses when the file states none).
  r.table = fit_every_estimator(r.sample.masses, r.sample.total_mass, estimator_options(o), path);
  return r;
}

struct PairResult {
  std::size_t a = 0;
  std::size_t b = 0;
  TwoSampleComparison c;
};

// Averages over events are taken per unit: experiments (px) and simulations (kg) are different
// ensembles, and M2/M1 in px cannot be averaged with M2/M1 in kg.
struct UnitAverage {
  std::string unit;
  MomentAverages average;
};

std::vector<UnitAverage> average_per_unit(const std::vector<SampleResult>& results) {
  std::vector<UnitAverage> averages;
  std::vector<std::string> units;
  for (const auto& r : results) {
    if (std::find(units.begin(), units.end(), r.sample.unit) == units.end()) units.push_back(r.sample.unit);
  }
  for (const auto& unit : units) {
    std::vector<EventMoments> events;
    for (const auto& r : results) {
      if (r.sample.unit == unit) events.push_back(r.table.moments);
    }
    if (events.size() > 1) averages.push_back({unit, average_moments(events)});
  }
  return averages;
}

// "fits": one object per estimator row of every sample.
void write_fits(JsonWriter& j, const std::vector<SampleResult>& results) {
  j.key("fits").begin_array();
  for (const auto& r : results) {
    for (const auto& row : r.table.rows) {
      j.begin_object();
      j.key("sample").value(r.name);
      j.key("method").value(row.method);
      j.key("kind").value(kind_name(r.table.kind));
      j.key("unit").value(r.sample.unit);
      j.key("n").value(row.n);
      j.key("n_tail").value(row.n_tail);
      j.key("tau").value(row.tau);
      j.key("tau_err").value(row.tau_err);
      j.key("tau_low").value(row.tau_low);
      j.key("tau_high").value(row.tau_high);
      j.key("xmin").value(row.xmin);
      j.key("xmax").value(row.xmax);
      j.key("ks").value(row.ks);
      j.key("p_value").value(row.p_value);
      j.key("m0").value(row.m0);
      j.key("m0_err").value(row.m0_err);
      j.key("log_likelihood").value(row.log_likelihood);
      if (row.error.empty()) {
        j.key("error").null();
      } else {
        j.key("error").value(row.error);
      }
      if (row.method == "mle") {
        j.key("xmin_scan").value(r.table.mle.scan.exhaustive ? "exhaustive" : "hierarchical");
        j.key("bootstrap_failed").value(r.table.interval.failed);
        j.key("gof_failed").value(r.table.gof.failed);
      }
      j.end_object();
    }
  }
  j.end_array();
}

// "vuong": the likelihood-ratio tests of each sample's power law against the alternatives.
void write_vuong(JsonWriter& j, const std::vector<SampleResult>& results) {
  j.key("vuong").begin_array();
  for (const auto& r : results) {
    if (!r.table.vuong_error.empty()) {
      j.begin_object().key("sample").value(r.name).key("error").value(r.table.vuong_error).end_object();
    }
    for (const auto& v : r.table.vuong) {
      j.begin_object();
      j.key("sample").value(r.name);
      j.key("alternative").value(v.alternative);
      j.key("nested").value(v.nested);
      j.key("xmin").value(r.table.mle.xmin);
      j.key("log_likelihood_ratio").value(v.log_likelihood_ratio);
      j.key("normalised_ratio").value(v.normalised_ratio);
      j.key("p_value").value(v.p_value);
      j.key("p_value_chi2").value(v.p_value_chi2);
      j.key("favoured").value(v.favoured);
      j.end_object();
    }
  }
  j.end_array();
}

// "moments": the paper's single-event moments, and their averages per unit.
void write_moments(JsonWriter& j, const std::vector<SampleResult>& results, const std::vector<UnitAverage>& averages) {
  j.key("moments").begin_object();
  j.key("events").begin_array();
  for (const auto& r : results) {
    const EventMoments& e = r.table.moments;
    j.begin_object();
    j.key("sample").value(r.name);
    j.key("fragments").value(e.fragments);
    j.key("total_mass").value(e.total_mass);
    j.key("M1").value(e.m1);
    j.key("M2").value(e.m2);
    j.key("average_mass").value(e.average_mass);
    j.key("mmax_over_total").value(e.largest_fraction);
    j.key("m2nd_over_total").value(e.second_fraction);
    j.end_object();
  }
  j.end_array();
  const auto mean_err = [&](const char* name, const MeanWithError& v) {
    j.key(name).begin_object().key("mean").value(v.mean).key("error").value(v.error).end_object();
  };
  j.key("averages").begin_array();  // one entry per unit with two or more events
  for (const auto& [unit, avg] : averages) {
    j.begin_object();
    j.key("unit").value(unit);
    j.key("events").value(avg.events);
    mean_err("average_mass", avg.average_mass);
    mean_err("mmax_over_total", avg.largest_fraction);
    mean_err("m2nd_over_total", avg.second_fraction);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

// "comparisons": each pair of samples.
void write_comparisons(JsonWriter& j, const FitOptions& o, const std::vector<SampleResult>& results,
                       const std::vector<PairResult>& pairs) {
  j.key("comparisons").begin_array();
  for (const auto& p : pairs) {
    const auto& c = p.c;
    j.begin_object();
    j.key("a").value(results[p.a].name);
    j.key("b").value(results[p.b].name);
    j.key("normalisation").value(o.normalise);
    write_two_sample_fields(j, c);
    j.end_object();
  }
  j.end_array();
}

// "log_bins": each sample's log-binned F(m).
void write_log_bins(JsonWriter& j, const FitOptions& o, const std::vector<SampleResult>& results) {
  j.key("log_bins").begin_array();
  for (const auto& r : results) {
    j.begin_object();
    j.key("sample").value(r.name);
    j.key("bins_per_decade").value(o.fit.bins_per_decade);
    j.key("bins").begin_array();
    for (const auto& b : r.table.bins) {
      j.begin_object();
      j.key("lower").value(b.lower).key("upper").value(b.upper).key("centre").value(b.centre);
      j.key("count").value(b.count).key("F").value(b.density).key("error").value(b.error);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
}

void write_json(const FitOptions& o, const std::vector<SampleResult>& results, const std::vector<PairResult>& pairs,
                const std::vector<UnitAverage>& averages) {
  JsonWriter j(std::cout);
  j.begin_object();
  j.key("written_by").value(written_by());
  j.key("command").value(command_line());
  j.key("seed").value(static_cast<std::int64_t>(o.fit.seed));
  j.key("bootstrap_replicates").value(o.fit.bootstrap);
  j.key("gof_replicates").value(o.fit.gof);
  j.key("confidence").value(o.fit.confidence);
  write_fits(j, results);
  write_vuong(j, results);
  write_moments(j, results, averages);
  write_comparisons(j, o, results, pairs);
  write_log_bins(j, o, results);
  j.end_object();
}

// Table cells: a missing value (NaN) shows as "-".
std::string num(double x, int digits = 5) { return std::isnan(x) ? "-" : significant(x, digits); }

void write_table(const FitOptions& o, const std::vector<SampleResult>& results, const std::vector<PairResult>& pairs,
                 const std::vector<UnitAverage>& averages) {
  std::printf("%s; seed %llu, %zu bootstrap and %zu goodness-of-fit replicates, %g%% intervals\n", written_by().c_str(),
              static_cast<unsigned long long>(o.fit.seed), o.fit.bootstrap, o.fit.gof, 100.0 * o.fit.confidence);
  for (const auto& r : results) {
    std::printf("\nsample: %s (%zu masses, %s%s%s)\n", r.name.c_str(), r.sample.masses.size(),
                std::string(kind_name(r.table.kind)).c_str(), r.sample.unit.empty() ? "" : ", unit ",
                r.sample.unit.c_str());
    std::printf("  %-12s %8s %8s %8s %19s %10s %10s %8s %6s %10s\n", "method", "n_tail", "tau", "tau_err", "interval",
                "xmin", "xmax", "ks", "p", "m0");
    for (const auto& row : r.table.rows) {
      const std::string interval =
          std::isnan(row.tau_low) ? "-" : "[" + num(row.tau_low) + ", " + num(row.tau_high) + "]";
      if (!row.error.empty()) {
        std::printf("  %-12s no fit: %s\n", row.method.c_str(), row.error.c_str());
        continue;
      }
      // A bootstrap p of 0 only says p < 1/replicates.
      const std::size_t gof_ok = r.table.gof.replicates - r.table.gof.failed;
      const std::string p =
          row.p_value == 0.0 && gof_ok > 0 ? "<" + num(1.0 / static_cast<double>(gof_ok), 1) : num(row.p_value, 2);
      std::printf("  %-12s %8zu %8s %8s %19s %10s %10s %8s %6s %10s\n", row.method.c_str(), row.n_tail,
                  num(row.tau).c_str(), num(row.tau_err, 2).c_str(), interval.c_str(), num(row.xmin).c_str(),
                  num(row.xmax).c_str(), num(row.ks, 3).c_str(), p.c_str(), num(row.m0).c_str());
    }
    if (!r.table.vuong_error.empty())
      std::printf("  likelihood-ratio tests not run: %s\n", r.table.vuong_error.c_str());
    if (!r.table.vuong.empty())
      std::printf("  likelihood ratio vs power law above xmin (R > 0 favours the power law):\n");
    for (const auto& v : r.table.vuong) {
      std::printf("    %-17s R = %-10s p = %-9s %s%s\n", v.alternative.c_str(), num(v.log_likelihood_ratio).c_str(),
                  num(v.p_value, 3).c_str(), v.favoured.c_str(), v.nested ? " (nested)" : "");
    }
    const EventMoments& e = r.table.moments;
    std::printf("  moments: M2/M1 = %s, Mmax/Mtot = %s, M2nd/Mtot = %s (Mtot = %s)\n", num(e.average_mass).c_str(),
                num(e.largest_fraction).c_str(), num(e.second_fraction).c_str(), num(e.total_mass).c_str());
  }
  for (const auto& [unit, avg] : averages) {
    std::printf("\naverages over the %zu samples (events) in %s, +- standard error:\n", avg.events,
                unit.empty() ? "no unit" : unit.c_str());
    std::printf("  M2/M1 = %s +- %s, Mmax/Mtot = %s +- %s, M2nd/Mtot = %s +- %s\n", num(avg.average_mass.mean).c_str(),
                num(avg.average_mass.error, 2).c_str(), num(avg.largest_fraction.mean).c_str(),
                num(avg.largest_fraction.error, 2).c_str(), num(avg.second_fraction.mean).c_str(),
                num(avg.second_fraction.error, 2).c_str());
  }
  for (const auto& p : pairs) {
    const auto& c = p.c;
    std::printf("\ncompare %s with %s (masses / %s mass, above %s: %zu and %zu masses):\n", results[p.a].name.c_str(),
                results[p.b].name.c_str(), o.normalise.c_str(), num(c.cut).c_str(), c.n_a, c.n_b);
    std::printf("  KS D = %s (p = %s, asymptotic %s), AD A2 = %s (p = %s), %zu permutations\n", num(c.ks, 4).c_str(),
                num(c.ks_p, 3).c_str(), num(c.ks_p_asymptotic, 3).c_str(), num(c.ad, 4).c_str(), num(c.ad_p, 3).c_str(),
                c.permutations);
    std::printf("  tau_a - tau_b = %s +- %s, %g%% interval [%s, %s]\n", num(c.tau_difference, 4).c_str(),
                num(c.tau_difference_err, 2).c_str(), 100.0 * o.fit.confidence, num(c.tau_difference_low, 4).c_str(),
                num(c.tau_difference_high, 4).c_str());
  }
}

void run_fit(const FitOptions& o) {
  if (o.discrete && o.continuous) throw UsageError("--discrete and --continuous exclude each other");
  // The flags' names in the messages; --ls-range's own parse has refused a bad range already.
  const EstimatorOptionNames flags{"--xmin",     "--xmax",      "--min-tail", "--confidence", "--bins-per-decade",
                                   "--ls-range", "significance"};
  if (const std::string problem = estimator_option_problem(estimator_options(o), flags); !problem.empty()) {
    throw UsageError(problem);
  }
  std::vector<SampleResult> results;
  for (const auto& path : o.samples) results.push_back(fit_sample(path, o));
  std::vector<PairResult> pairs;
  TwoSampleOptions t;
  t.by = normalisations.at(o.normalise);
  t.permutations = o.permutations;
  t.seed = o.fit.seed;
  t.confidence = o.fit.confidence;
  t.bins_per_decade = o.fit.bins_per_decade;
  t.fit.min_tail = o.fit.min_tail;
  for (std::size_t a = 0; a < results.size(); ++a) {
    for (std::size_t b = a + 1; b < results.size(); ++b) {
      try {
        pairs.push_back({a, b, compare_samples(results[a].sample, results[b].sample, t)});
      } catch (const Error& e) {
        throw InputError(results[a].name + " vs " + results[b].name + ": " + e.what());
      }
    }
  }
  const std::vector<UnitAverage> averages = average_per_unit(results);
  if (o.json) {
    write_json(o, results, pairs, averages);
  } else {
    write_table(o, results, pairs, averages);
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
