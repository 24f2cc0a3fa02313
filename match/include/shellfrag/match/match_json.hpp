#pragma once
// match.json, the record of `shellfrag match`: at its top `matched` = {parameter ("energy" or
// "pressure"), value, low, high, unit, low_bounded, high_bounded, identifiable}, then the
// options and inputs, and every evaluation (load, round, runs, fragments above the cut and
// all four objectives with their errors), ascending in load.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shellfrag/match/load_match.hpp"

namespace shellfrag::match {

std::string match_json(const LoadMatch& match, const MatchOptions& options);

// Writes match_json() to options.output_dir / "match.json" atomically; returns that path.
std::filesystem::path write_match_json(const LoadMatch& match, const MatchOptions& options);

// match.json read back (the one reader of the layout above), with what the report draws.
struct MatchRecord {
  std::filesystem::path file;                                           // the match.json
  sweep::ControlParameter parameter = sweep::ControlParameter::energy;  // E0 [J] or P0 [Pa]
  std::string unit;                                                     // "J" or "Pa"
  std::string objective;                                                // the one the search followed
  LocatedMatch matched;                                                 // best: index into evaluations
  std::filesystem::path experiment;                                     // as match was given it
  std::filesystem::path runs_folder;                                    // DIR/runs beside the match.json
  std::string experiment_loading, command, written_by;
  double cut = 0.0, sigmas = 2.0;
  std::int64_t seeds = 0;
  std::size_t experiment_shells = 0, runs = 0;
  struct Evaluation {
    double load = 0.0;
    int round = 0;
    std::size_t model_fragments = 0;
    ObjectiveValue value;  // of `objective`
    std::vector<std::string> runs;
  };
  std::vector<Evaluation> evaluations;  // ascending load
};

// InputError naming the file when it is missing, not JSON or lacks a field.
MatchRecord read_match_json(const std::filesystem::path& path);

// The experiment and the runs at the best evaluated load, as pooled fractions of their shells
// above the record's cut-off, with the two-sample KS distance and its asymptotic p-value
// (Kolmogorov, Stephens' correction). The pooled fragments of one shell are not independent,
// so p is a guide, not a test at its nominal level. InputError when a file is missing.
struct MatchedDistributions {
  std::vector<double> experiment, model;  // fractions >= cut
  double ks = 0.0, ks_p = 0.0;
};
MatchedDistributions matched_distributions(const MatchRecord& record);

}  // namespace shellfrag::match
