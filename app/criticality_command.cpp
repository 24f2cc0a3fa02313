// shellfrag criticality DIR [--bracket LO:HI] [--window W] [--bootstrap N] [--seed S] ...:
// the fragmentation transition of a sweep folder (Wittel et al., PRE 71, 016108, 2005):
// per control value <Mmax/Mtot>, <M2nd/Mtot>, <M2/M1>, fragment counts with standard errors;
// the critical point by straightness; alpha, beta, gamma with bootstrap errors over seeds; the
// kind of transition; the data collapse (delta, tau). Writes DIR/criticality.json and CSV tables.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/report/criticality_files.hpp"
#include "shellfrag/sweep/criticality_analysis.hpp"
#include "shellfrag/sweep/criticality_options_check.hpp"
#include "shellfrag/sweep/criticality_text.hpp"
#include "shellfrag/sweep/sweep_results.hpp"

namespace shellfrag::app {
namespace {

struct CriticalityCommandOptions {
  std::string dir;
  std::string output;  // folder for criticality.json, CSVs, SVGs (default: dir)
  sweep::CriticalityOptions analysis;
  bool plots = true;
};

void run_criticality(CriticalityCommandOptions o) {
  require_output_folder(o.output.empty() ? o.dir : o.output);
  sweep::resolve_criticality_options(o.analysis);
  const sweep::SweepResults results = sweep::read_sweep_results(o.dir);
  const sweep::CriticalityAnalysis analysis = sweep::analyse_criticality(results, o.analysis);
  // Output folder: DIR unless -o (a read-only shared results folder can be analysed elsewhere).
  const std::filesystem::path dir(o.output.empty() ? o.dir : o.output);
  const report::CriticalityFiles files =
      report::write_criticality_files(dir, results, analysis, o.analysis, {o.dir, command_line()}, o.plots);
  sweep::write_criticality_text(std::cout, std::cerr, results, analysis, o.analysis, o.dir);
  std::cout << files.figure_note << "wrote " << (dir / "criticality.json").string()
            << ", criticality-controls.csv, criticality-collapse.csv";
  if (files.figures > 0) std::cout << " and " << files.figures << " figures criticality-*.svg";
  std::cout << "\n";
}

}  // namespace

void add_criticality_command(CLI::App& app) {
  auto o = std::make_shared<CriticalityCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "criticality", "Critical point, exponents and data collapse of a sweep folder (run files of shellfrag sweep)");
  sub->add_option("dir", o->dir, "Sweep folder (run files *.h5)")->required();
  sub->add_option("-o,--output", o->output,
                  "Folder for criticality.json, the CSVs and figures (default: the sweep folder)");
  sub->add_option("--bracket", o->analysis.bracket_text,
                  "LO:HI: scan the critical point between these (default: from the data)");
  sub->add_option("--window", o->analysis.critical.window,
                  "Fit only control values X0 with |X0 - m| <= W m, m = midpoint of the bracket");
  sub->add_option("--bootstrap", o->analysis.bootstrap, "Bootstrap replicates over seeds")->capture_default_str();
  sub->add_option("--seed", o->analysis.seed, "Seed of the bootstrap")->check(seed_value())->capture_default_str();
  sub->add_option("--bins-per-decade", o->analysis.bins_per_decade, "Log bins of F(m) for the collapse")
      ->capture_default_str();
  sub->add_option("--min-nodes", o->analysis.min_nodes, "Collapse and MLE use masses >= this many mean node masses")
      ->capture_default_str();
  sub->add_option("--tau-max-u", o->analysis.tau_max_u, "Fit tau on the collapsed curve for m/M up to this")
      ->capture_default_str();
  sub->add_flag("!--no-plots", o->plots, "Do not draw the figures (criticality-*.svg)");
  sub->callback([o] { run_criticality(*o); });
}

}  // namespace shellfrag::app
