// shellfrag criticality DIR [--bracket LO:HI] [--window W] [--bootstrap N] [--seed S] ...:
// the fragmentation transition of a sweep folder (Wittel et al., PRE 71, 016108, 2005):
// per control value <Mmax/Mtot>, <M2nd/Mtot>, <M2/M1>, fragment counts with standard errors;
// the critical point by straightness; alpha, beta, gamma with bootstrap errors over seeds; the
// kind of transition; the data collapse (delta, tau). Writes DIR/criticality.json and CSV tables.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/compare/bounded_power_law.hpp"
#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/compare/critical_point.hpp"
#include "shellfrag/compare/critical_point_bootstrap.hpp"
#include "shellfrag/compare/data_collapse.hpp"
#include "shellfrag/compare/realization_jumps.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/output_files.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/report/criticality_section.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/sweep/criticality_analysis.hpp"
#include "shellfrag/sweep/criticality_json.hpp"
#include "shellfrag/sweep/criticality_text.hpp"
#include "shellfrag/sweep/sweep_results.hpp"

namespace shellfrag::app {
namespace {

struct CriticalityOptions {
  std::string dir;
  std::string output;  // folder for criticality.json, CSVs, SVGs (default: dir)
  std::string bracket;
  double window = std::numeric_limits<double>::infinity();
  std::size_t bootstrap = 200;
  std::uint64_t seed = 1;
  double bins_per_decade = 5.0;
  double min_nodes = 3.0;
  double tau_max_u = 3.0;
  bool plots = true;
};

void run_criticality(const CriticalityOptions& o) {
  require_output_folder(o.output.empty() ? o.dir : o.output);
  if (o.bootstrap > 100000) throw UsageError("--bootstrap " + std::to_string(o.bootstrap) + ": at most 100000");
  if (!(o.window > 0)) throw UsageError("--window " + shortest_decimal(o.window) + ": must be > 0");
  if (!(o.bins_per_decade > 0) || o.bins_per_decade > 100) {
    throw UsageError("--bins-per-decade " + shortest_decimal(o.bins_per_decade) + ": allowed (0, 100]");
  }
  if (!(o.min_nodes >= 0)) throw UsageError("--min-nodes " + shortest_decimal(o.min_nodes) + ": must be >= 0");
  if (!(o.tau_max_u > 0)) throw UsageError("--tau-max-u " + shortest_decimal(o.tau_max_u) + ": must be > 0");
  CriticalOptions copt;
  if (!o.bracket.empty()) {
    const auto colon = o.bracket.find(':');
    const auto lo = colon == std::string::npos ? std::nullopt : parse_whole_number(o.bracket.substr(0, colon));
    const auto hi = colon == std::string::npos ? std::nullopt : parse_whole_number(o.bracket.substr(colon + 1));
    if (!lo || !hi) throw UsageError("--bracket " + o.bracket + ": expected LO:HI, two numbers (e.g. 400:600)");
    copt.bracket_low = *lo;
    copt.bracket_high = *hi;
    if (!(copt.bracket_low < copt.bracket_high)) {
      throw UsageError("--bracket " + o.bracket + ": LO must be below HI");
    }
  }
  copt.window = o.window;

  const sweep::SweepResults results = sweep::read_sweep_results(o.dir);
  sweep::CriticalityOptions options;
  options.critical = copt;
  options.bracket_text = o.bracket;
  options.bootstrap = o.bootstrap;
  options.seed = o.seed;
  options.bins_per_decade = o.bins_per_decade;
  options.min_nodes = o.min_nodes;
  options.tau_max_u = o.tau_max_u;
  const sweep::CriticalityAnalysis analysis = sweep::analyse_criticality(results, options);

  // Output folder: DIR unless -o (a read-only shared results folder can be analysed elsewhere).
  // Every output is renamed into place at the end, all or none (a full disk left an empty
  // folder, or criticality.json without its tables).
  const std::filesystem::path dir(o.output.empty() ? o.dir : o.output);
  OutputFiles outputs(dir);
  const std::string json = sweep::criticality_json(results, analysis, options, {o.dir, command_line()});
  outputs.add("criticality.json", json);
  outputs.add("criticality-controls.csv", sweep::criticality_controls_csv(analysis, command_line()));
  outputs.add("criticality-collapse.csv", sweep::criticality_collapse_csv(analysis, command_line()));
  // --- figures (the report section's), drawn by gnuplot
  std::size_t figures = 0;
  std::string figure_note;
  if (o.plots && report::gnuplot_available()) {
    const sweep::CriticalityRecord record = sweep::criticality_record(results, analysis, options, o.dir);
    for (const auto& f : report::criticality_figures(record)) {
      outputs.add("criticality-" + f.stem + ".svg", report::svg_file_text(f.figure));
      ++figures;
    }
  } else if (o.plots) {
    figure_note = "note: gnuplot not found (Debian: gnuplot-nox): no figures drawn\n";
  }
  outputs.commit();
  sweep::write_criticality_text(std::cout, std::cerr, results, analysis, options, o.dir);
  std::cout << figure_note << "wrote " << (dir / "criticality.json").string()
            << ", criticality-controls.csv, criticality-collapse.csv";
  if (figures > 0) std::cout << " and " << figures << " figures criticality-*.svg";
  std::cout << "\n";
}

}  // namespace

void add_criticality_command(CLI::App& app) {
  auto o = std::make_shared<CriticalityOptions>();
  CLI::App* sub = app.add_subcommand(
      "criticality", "Critical point, exponents and data collapse of a sweep folder (run files of shellfrag sweep)");
  sub->add_option("dir", o->dir, "Sweep folder (run files *.h5)")->required();
  sub->add_option("-o,--output", o->output,
                  "Folder for criticality.json, the CSVs and figures (default: the sweep folder)");
  sub->add_option("--bracket", o->bracket, "LO:HI: scan the critical point between these (default: from the data)");
  sub->add_option("--window", o->window,
                  "Fit only control values X0 with |X0 - m| <= W m, m = midpoint of the bracket");
  sub->add_option("--bootstrap", o->bootstrap, "Bootstrap replicates over seeds")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of the bootstrap")->check(seed_value())->capture_default_str();
  sub->add_option("--bins-per-decade", o->bins_per_decade, "Log bins of F(m) for the collapse")->capture_default_str();
  sub->add_option("--min-nodes", o->min_nodes, "Collapse and MLE use masses >= this many mean node masses")
      ->capture_default_str();
  sub->add_option("--tau-max-u", o->tau_max_u, "Fit tau on the collapsed curve for m/M up to this")
      ->capture_default_str();
  sub->add_flag("!--no-plots", o->plots, "Do not draw the figures (criticality-*.svg)");
  sub->callback([o] { run_criticality(*o); });
}

}  // namespace shellfrag::app
