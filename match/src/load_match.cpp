#include "shellfrag/match/load_match.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/imaging/experiment_file.hpp"
#include "shellfrag/sim/scene.hpp"

namespace shellfrag::match {
namespace {

using sweep::ControlParameter;

// 4 significant digits: loads that name their run files legibly, far finer than any interval.
double rounded(double load) { return std::stod(significant(load, 4)); }

struct SceneLoad {
  ControlParameter parameter = ControlParameter::energy;
  double value = 0.0;
};

SceneLoad scene_load(const MatchOptions& o) {
  require_regular_file(o.scene);
  Config config = Config::from_file(o.scene);
  for (const auto& a : o.scene_set) config.set(a);
  SceneLoad s;
  s.parameter = config.choose("load.kind", sim::loading_names, sim::Loading::pressure) == sim::Loading::pressure
                    ? ControlParameter::pressure
                    : ControlParameter::energy;
  if (s.parameter == ControlParameter::energy && config.contains("load.velocity")) {
    throw InputError(o.scene.string() + ": match varies load.energy, but the scene sets load.velocity");
  }
  s.value = config.number(sweep::parameter_scene_key(s.parameter), 0.0);
  return s;
}

// The experiment's loading against the scene's: impact with impact, explosion with pressure.
void require_same_loading(imaging::Loading lab, ControlParameter parameter, const MatchOptions& o) {
  if (lab == imaging::Loading::unstated) return;
  const bool pressure = parameter == ControlParameter::pressure;
  if ((lab == imaging::Loading::explosion) != pressure) {
    throw InputError(o.experiment.string() + ": an " + std::string(imaging::name_of(lab)) +
                     " experiment cannot be matched by " + o.scene.string() + " (load.kind = '" +
                     (pressure ? "pressure" : "impact") + "'); use a scene of " +
                     (pressure ? "load.kind = 'impact'" : "load.kind = 'pressure'"));
  }
}

void check(const MatchOptions& o) {
  if (o.points < 3 || o.points > 1000)
    throw UsageError(o.names.points + " " + std::to_string(o.points) + ": must be in [3, 1000]");
  if (o.refine < 0 || o.refine > 20)
    throw UsageError(o.names.refine + " " + std::to_string(o.refine) + ": must be in [0, 20]");
  if (o.seeds < 2 || o.seeds > 100000) {
    throw UsageError(o.names.seeds + " " + std::to_string(o.seeds) +
                     ": must be in [2, 100000] (the interval needs their spread)");
  }
  if (!(o.k > 0) || !std::isfinite(o.k))
    throw UsageError(o.names.sigmas + " " + shortest_decimal(o.k) + ": must be > 0");
}

struct Search {
  const MatchOptions& o;
  sweep::SweepSpec spec;
  std::vector<ShellFractions> experiment;
  std::map<double, int> round_of;  // every load asked for, with the round that added it
  struct LoadRuns {
    std::vector<std::string> names;      // run files, in the order of the tasks (by seed)
    std::vector<ShellFractions> shells;  // one per name
  };
  std::map<double, LoadRuns> runs_at;  // the runs read so far, by load
  std::size_t runs_now = 0;

  // Runs every load asked for so far (the done ones are skipped) and reads the new run files.
  void run(int round) {
    spec.grid.added.clear();
    for (const auto& [load, r] : round_of) spec.grid.added.push_back(load);
    std::vector<sweep::SweepTask> tasks = sweep::plan_tasks(spec);
    sweep::RunOptions ro;
    ro.output_dir = o.output_dir / "runs";
    ro.jobs = o.jobs;
    ro.command = o.command;
    ro.on_finished = o.on_finished;
    if (o.on_round) ro.on_start = [&](std::size_t to_run) { o.on_round(round, to_run); };
    const sweep::SweepSummary summary = sweep::run_sweep(spec, tasks, ro);
    runs_now += summary.ran;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const sweep::TaskRecord& r = summary.records[i];
      const std::filesystem::path file = ro.output_dir / tasks[i].name;
      if (r.status != sweep::TaskStatus::done) {
        throw InputError(
            file.string() + ": the run " +
            (r.status == sweep::TaskStatus::failed ? "failed: " + r.error : std::string("is missing")) +
            (r.status == sweep::TaskStatus::failed ? " (its .failed record stays; --retry-failed runs it again)" : ""));
      }
      LoadRuns& at = runs_at[tasks[i].control];
      if (std::find(at.names.begin(), at.names.end(), tasks[i].name) != at.names.end()) continue;
      at.names.push_back(tasks[i].name);
      at.shells.push_back(shell_fractions(read_mass_sample(file).sample, file.string()));
    }
  }

  // Every load's comparison on the cut-off common to the experiment and all runs so far.
  std::vector<MatchEvaluation> evaluate(double& cut) const {
    cut = 0.0;
    for (const auto& [load, at] : runs_at) cut = std::max(cut, common_cut(experiment, at.shells));
    std::vector<MatchEvaluation> out;
    for (const auto& [load, round] : round_of) {
      MatchEvaluation e;
      e.load = load;
      e.round = round;
      const LoadRuns& at = runs_at.at(load);
      e.runs = at.names;
      try {
        e.comparison = compare_shells(experiment, at.shells, cut);
      } catch (const InputError& error) {
        throw InputError(std::string(load_symbol(spec.grid.parameter)) + " = " + significant(load, 4) + ": " +
                         error.what());
      }
      out.push_back(std::move(e));
    }
    return out;
  }
};

std::vector<LoadPoint> points_of(const std::vector<MatchEvaluation>& evaluations, Objective objective) {
  std::vector<LoadPoint> p;
  for (const auto& e : evaluations) {
    const ObjectiveValue& v = e.comparison[objective];
    p.push_back({e.load, v.misfit, v.error});
  }
  return p;
}

}  // namespace

std::string_view load_symbol(ControlParameter parameter) { return parameter == ControlParameter::energy ? "E0" : "P0"; }

LoadMatch match_load(const MatchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  check(o);
  require_output_folder(o.output_dir);
  refuse_overwriting_inputs({{"experiment", o.experiment}, {"scene", o.scene}},
                            {{"-o (match.json)", o.output_dir / "match.json"}});
  require_regular_file(o.experiment);
  const imaging::ExperimentRecord record = imaging::read_experiment_file(o.experiment.string());
  const SceneLoad scene = scene_load(o);
  require_same_loading(record.metadata.loading, scene.parameter, o);

  LoadMatch m;
  m.parameter = scene.parameter;
  m.unit = scene.parameter == ControlParameter::energy ? "J" : "Pa";
  m.scene_load = scene.value;
  m.experiment_loading = std::string(imaging::name_of(record.metadata.loading));
  const std::string symbol(load_symbol(m.parameter));
  if (o.low == 0.0 && o.high == 0.0) {
    if (!(scene.value > 0)) {
      throw UsageError(o.scene.string() + " states no " + std::string(sweep::parameter_scene_key(m.parameter)) +
                       " > 0 to centre the search on; give " + o.names.range + " LO:HI");
    }
    m.low = rounded(scene.value / 10.0);
    m.high = rounded(scene.value * 10.0);
  } else {
    m.low = o.low;
    m.high = o.high;
  }
  if (!(m.low > 0) || !(m.high > m.low) || !std::isfinite(m.high)) {
    throw UsageError(o.names.range + " " + shortest_decimal(m.low) + ":" + shortest_decimal(m.high) +
                     ": needs 0 < LO < HI (finite)");
  }

  Search s{o, {}, experiment_shells(record, o.experiment.string()), {}, {}, 0};
  m.experiment_shells = s.experiment.size();
  s.spec.spec_file = o.scene;
  s.spec.base_scene = o.scene;
  s.spec.scene_set = o.scene_set;
  s.spec.grid.parameter = m.parameter;
  s.spec.grid.spacing = sweep::Spacing::log;
  s.spec.grid.min = m.low;
  s.spec.grid.max = m.high;
  s.spec.grid.points = 2;  // the ends as given; the loads between come rounded through `added`
  s.spec.seed_count = o.seeds;
  s.spec.first_seed = o.first_seed;
  s.spec.resolved = "# shellfrag match: the runs of its search (match.json lists them)\n";
  for (std::int64_t i = 1; i + 1 < o.points; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(o.points - 1);
    s.round_of.emplace(rounded(m.low * std::pow(m.high / m.low, t)), 0);
  }
  s.round_of.emplace(m.low, 0);
  s.round_of.emplace(m.high, 0);

  s.run(0);
  m.evaluations = s.evaluate(m.cut);
  m.matched = locate_match(points_of(m.evaluations, o.objective), o.k);
  // The best at an end with the objective rising away from it: the match lies beyond the range.
  // (At an end of a curve flat within its errors, the answer is "not identifiable", not an error.)
  const std::size_t best = m.matched.best;
  if ((best == 0 && m.matched.high_bounded) || (best + 1 == m.evaluations.size() && m.matched.low_bounded)) {
    throw InputError("the best match by " + std::string(objective_name(o.objective)) + " lies at the " +
                     (best == 0 ? "lower" : "upper") + " end of the range, " + symbol + " = " +
                     significant(m.evaluations[best].load, 4) + " " + m.unit + ": the range cannot bracket it; widen " +
                     o.names.range + " (the runs are kept in " + (o.output_dir / "runs").string() + ")");
  }
  for (int round = 1; round <= o.refine; ++round) {
    const std::size_t b = m.matched.best;
    const auto& e = m.evaluations;
    if (b == 0 || b + 1 == e.size()) break;  // a noisy curve moved the best to an end: the interval says so
    std::size_t added = 0;
    for (const std::size_t n : {b - 1, b + 1}) {
      const double mid = rounded(std::sqrt(e[b].load * e[n].load));
      if (mid != e[b].load && mid != e[n].load && s.round_of.emplace(mid, round).second) ++added;
    }
    if (added == 0) break;  // the grid is as fine as 4 digits name it
    s.run(round);
    m.evaluations = s.evaluate(m.cut);
    m.matched = locate_match(points_of(m.evaluations, o.objective), o.k);
  }
  for (const auto& [load, at] : s.runs_at) m.runs += at.names.size();
  m.runs_now = s.runs_now;
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

}  // namespace shellfrag::match
