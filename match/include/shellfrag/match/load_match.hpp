#pragma once
// Matched simulations: the load (E0 of an impact scene, P0 of a pressure scene) at which the
// model's broken shells are most like an experiment's.
//
//  1. The experiment's shells (one per scanned image) and every run as fractions of their own
//     shell (shell_fractions.hpp), compared above the common cut-off, the larger of the dust
//     cut-off and one node's mass in shell units (match_objective.hpp).
//  2. A coarse grid: the range's two ends and points - 2 loads log-spaced between them (4
//     significant digits), R seeds at each load, the same seeds at every load (common random
//     numbers: the curve's wiggles from disorder are shared, not added).
//  3. Refinement rounds: around the best load, the geometric midpoints to its two neighbours;
//     each round halves the log-spacing there.
//  4. The matched value and its interval from the chosen objective (match_interval.hpp).
// The runs are tasks of a sweep folder (DIR/runs with its sweep.json), named by load and
// seed, so that a second match (resumed, or with another objective) reruns nothing it has.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shellfrag/match/match_interval.hpp"
#include "shellfrag/match/match_objective.hpp"
#include "shellfrag/sweep/sweep_runner.hpp"
#include "shellfrag/sweep/sweep_spec.hpp"
#include "shellfrag/sweep/sweep_task.hpp"

namespace shellfrag::match {

// How the caller names the options in its messages: the command's flags by default; Python
// passes its keyword names.
struct MatchOptionNames {
  std::string points = "--points", refine = "--refine", seeds = "--seeds", sigmas = "--sigmas", range = "--range";
};

struct MatchOptions {
  std::filesystem::path experiment;    // `shellfrag scan -o` file, or any mass sample
  std::filesystem::path scene;         // TOML of the model
  std::vector<std::string> scene_set;  // KEY=VALUE overrides of the scene
  double low = 0.0, high = 0.0;        // the range searched [J] or [Pa]; 0: scene's load / 10 to * 10
  std::int64_t points = 9;             // of the coarse grid, >= 3
  std::int64_t refine = 2;             // refinement rounds, >= 0
  std::int64_t seeds = 4;              // R per load, >= 2 (the interval needs their spread)
  std::uint64_t first_seed = 1;
  // fragment_count: in the recovery study (README "Matched simulations") it held the true load
  // in every interval and gave the narrowest ones.
  Objective objective = Objective::fragment_count;
  double k = 2.0;                    // the interval's width in standard errors
  std::filesystem::path output_dir;  // runs go to output_dir / "runs"
  int jobs = 0;                      // tasks at once; 0: auto (sweep's rule)
  std::string command;               // stored in the run files and the index
  std::function<void(const sweep::SweepTask&, const sweep::TaskRecord&, std::size_t, std::size_t)> on_finished;
  std::function<void(int round, std::size_t tasks_to_run)> on_round;  // before each round's runs
  MatchOptionNames names;                                             // in UsageError messages
};

struct MatchEvaluation {
  double load = 0.0;
  int round = 0;                  // 0: the coarse grid; r: added by refinement r
  std::vector<std::string> runs;  // run files in output_dir/runs, one per seed
  ShellComparison comparison;
};

struct LoadMatch {
  sweep::ControlParameter parameter = sweep::ControlParameter::energy;
  std::string unit;         // "J" or "Pa"
  double scene_load = 0.0;  // what the scene itself states
  double low = 0.0, high = 0.0;
  std::string experiment_loading;  // as the lab stated it ("unstated", "impact", "explosion")
  std::size_t experiment_shells = 0;
  double cut = 0.0;
  std::vector<MatchEvaluation> evaluations;  // ascending load
  LocatedMatch matched;                      // on options.objective
  std::size_t runs = 0;                      // run files used
  std::size_t runs_now = 0;                  // of them run by this call
  double wall_seconds = 0.0;
};

// "energy" -> "E0", "pressure" -> "P0", for messages.
std::string_view load_symbol(sweep::ControlParameter parameter);

// InputError for an experiment without fragments, a scene of the other loading, a range that
// cannot bracket the objective (its best load at an end of the coarse grid, the objective
// rising away from it) or a run that failed; UsageError for options out of range. An objective
// flat within its errors over the whole range is an answer: both ends unbounded.
LoadMatch match_load(const MatchOptions& options);

}  // namespace shellfrag::match
