// shellfrag match EXPERIMENT SCENE.toml -o DIR [--range LO:HI] [--points N] [--refine N]
// [--seeds R] [--objective NAME] [--set KEY=VALUE]...: the load (E0 or P0) at which the
// scene's broken shells match the experiment's, with its interval; the runs go to DIR/runs
// (a sweep folder, resumed), the record to DIR/match.json.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/match/load_match.hpp"
#include "shellfrag/match/load_range.hpp"
#include "shellfrag/match/match_json.hpp"
#include "shellfrag/sweep/job_count.hpp"
#include "task_progress.hpp"

namespace shellfrag::app {
namespace {

struct MatchCommandOptions {
  std::string experiment, scene, output, range, objective = "fragment_count", jobs = "auto";
  std::vector<std::string> set;
  match::MatchOptions search;
};

void run_match(MatchCommandOptions& c) {
  match::MatchOptions& o = c.search;
  o.objective = match::parse_objective(c.objective, "--objective");
  if (!c.range.empty()) std::tie(o.low, o.high) = match::parse_load_range(c.range);
  o.jobs = sweep::parse_jobs(c.jobs);
  o.experiment = c.experiment;
  o.scene = c.scene;
  o.scene_set = c.set;
  o.output_dir = c.output;
  o.command = command_line();
  // Each round's lines count its own runs, and their time left is the round's.
  auto round_start = std::chrono::steady_clock::now();
  o.on_round = [&round_start](int round, std::size_t to_run) {
    std::cout << (round == 0 ? "coarse grid" : "refinement " + std::to_string(round)) << ": " << to_run
              << " run(s) to do" << std::endl;
    round_start = std::chrono::steady_clock::now();
  };
  o.on_finished = [&round_start](const sweep::SweepTask& task, const sweep::TaskRecord& r, std::size_t finished,
                                 std::size_t to_run) {
    print_finished_task(task, r, finished, to_run,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - round_start).count(), "  ");
  };
  const match::LoadMatch m = match::match_load(o);
  const std::string symbol(match::load_symbol(m.parameter));
  std::printf("\n%-12s %6s %8s %22s %20s %22s %22s\n", (symbol + " [" + m.unit + "]").c_str(), "round", "n>cut",
              "ks D +- err", "ad A2 +- err", "M2/M1 model/exp", "count model/exp");
  for (const auto& e : m.evaluations) {
    const auto& v = e.comparison.values;
    const auto pm = [](const match::ObjectiveValue& x) {
      return significant(x.misfit, 3) + " +- " + significant(x.error, 2);
    };
    const auto pair = [](const match::ObjectiveValue& x) {
      return significant(x.model, 3) + " / " + significant(x.experiment, 3);
    };
    std::printf("%-12s %6d %8zu %22s %20s %22s %22s%s\n", significant(e.load, 4).c_str(), e.round,
                e.comparison.model_fragments, pm(v[0]).c_str(), pm(v[1]).c_str(), pair(v[2]).c_str(),
                pair(v[3]).c_str(), &e == &m.evaluations[m.matched.best] ? "  <- best" : "");
  }
  const auto& mt = m.matched;
  std::printf("\nexperiment %s: %zu shell(s), %zu fragments above the cut-off %s of the shell (loading %s)\n",
              o.experiment.c_str(), m.experiment_shells, m.evaluations.front().comparison.experiment_fragments,
              significant(m.cut, 3).c_str(), m.experiment_loading.c_str());
  std::printf("matched %s = %s %s by %s, interval [%s, %s] %s (%s standard errors, %lld seeds per load)\n",
              symbol.c_str(), significant(mt.value, 4).c_str(), m.unit.c_str(), c.objective.c_str(),
              significant(mt.low, 4).c_str(), significant(mt.high, 4).c_str(), m.unit.c_str(),
              significant(o.k, 3).c_str(), static_cast<long long>(o.seeds));
  if (!mt.low_bounded || !mt.high_bounded) {
    std::printf("not identifiable %s: the objective stays within the errors up to the end of the searched range\n",
                !mt.low_bounded && !mt.high_bounded
                    ? ("in [" + significant(mt.low, 4) + ", " + significant(mt.high, 4) + "] " + m.unit).c_str()
                : !mt.low_bounded ? ("below " + significant(mt.low, 4) + " " + m.unit).c_str()
                                  : ("above " + significant(mt.high, 4) + " " + m.unit).c_str());
  }
  std::printf("%zu runs (%zu run now) in %s; wall %s s\n", m.runs, m.runs_now, (o.output_dir / "runs").c_str(),
              significant(m.wall_seconds, 3).c_str());
  std::printf("wrote %s\n", match::write_match_json(m, o).c_str());
}

}  // namespace

void add_match_command(CLI::App& app) {
  auto c = std::make_shared<MatchCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "match",
      "Find the load (E0 or P0) at which the scene's fragment masses match an experiment's, with its interval");
  sub->add_option("experiment", c->experiment, "Experiment file of shellfrag scan (or any mass sample)")->required();
  sub->add_option("scene", c->scene, "Scene of the model (TOML; its load.kind picks E0 or P0)")->required();
  sub->add_option("-o,--output", c->output, "Folder for match.json and the runs (DIR/runs, resumed)")->required();
  sub->add_option("--range", c->range, "Loads to search, LO:HI in J or Pa (default: the scene's load / 10 to x 10)");
  sub->add_option("--points", c->search.points, "Loads of the coarse grid, log-spaced, ends included")
      ->capture_default_str();
  sub->add_option("--refine", c->search.refine, "Refinement rounds about the best load (2 loads each)")
      ->capture_default_str();
  sub->add_option("--seeds", c->search.seeds, "Runs per load (seeds first .. first + R - 1, the same at every load)")
      ->capture_default_str();
  sub->add_option("--first-seed", c->search.first_seed, "First seed of the runs")->capture_default_str();
  sub->add_option("--objective", c->objective, "What the search minimises: ks, ad, average_mass or fragment_count")
      ->capture_default_str();
  sub->add_option("--sigmas", c->search.k, "Width of the interval in standard errors of the objective")
      ->check(finite_in(0.0, 100.0, true))
      ->capture_default_str();
  sub->add_option("--set", c->set, "Override a scene key, KEY=VALUE (repeatable)");
  sub->add_option("--jobs", c->jobs, "Runs at once; auto: one per core")->capture_default_str();
  sub->callback([c] { run_match(*c); });
}

}  // namespace shellfrag::app
