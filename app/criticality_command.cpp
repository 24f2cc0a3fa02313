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

// Paper values (PRE 71, 016108) printed beside ours; never used in the analysis.
struct PaperValue {
  const char* name;
  double pressure, impact;
};
constexpr PaperValue kPaper[] = {
    {"alpha", 0.66, 0.66}, {"beta", NAN, 0.5}, {"gamma", 0.8, 0.79}, {"delta", 1.6, 1.6}, {"tau", 1.55, 1.35}};

void write_mean(JsonWriter& j, const char* name, const MeanWithError& m) {
  j.key(name).begin_object();
  j.key("mean").value(m.mean);
  j.key("error").value(m.error);
  j.key("count").value(m.count);
  j.end_object();
}

void write_line(JsonWriter& j, const char* name, const LineFit& f) {
  j.key(name).begin_object();
  j.key("slope").value(f.slope);
  j.key("slope_err").value(f.slope_err);
  j.key("intercept").value(f.intercept);
  j.key("r2").value(f.r2);
  j.key("points").value(f.points);
  j.key("x_low").value(f.points > 0 ? f.x_low : NAN);
  j.key("x_high").value(f.points > 0 ? f.x_high : NAN);
  j.end_object();
}

void write_exponent(JsonWriter& j, const char* name, double value, const BootstrapSpread& s, double paper) {
  j.key(name).begin_object();
  j.key("value").value(value);
  j.key("error").value(s.sd);
  j.key("low").value(s.low);
  j.key("high").value(s.high);
  j.key("replicates").value(s.replicates);
  j.key("paper").value(paper);
  j.end_object();
}

std::string with_error(double v, double e) {
  if (!std::isfinite(v)) return "-";
  return significant(v, 4) + (std::isfinite(e) ? " +- " + significant(e, 2) : "");
}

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
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      std::size_t used = 0;
      copt.bracket_low = std::stod(o.bracket.substr(0, colon), &used);
      if (used != colon) throw std::invalid_argument("junk");
      copt.bracket_high = std::stod(o.bracket.substr(colon + 1), &used);
      if (used != o.bracket.size() - colon - 1) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
      throw UsageError("--bracket " + o.bracket + ": expected LO:HI, two numbers (e.g. 400:600)");
    }
    if (!(copt.bracket_low < copt.bracket_high)) {
      throw UsageError("--bracket " + o.bracket + ": LO must be below HI");
    }
  }
  copt.window = o.window;

  const sweep::SweepResults results = sweep::read_sweep_results(o.dir);
  const bool pressure = results.loading == sim::Loading::pressure;
  const char* unit = pressure ? "Pa" : "J";
  const char* symbol = pressure ? "P0" : "E0";

  std::vector<EventObservables> events;
  for (const auto& e : results.events) {
    events.push_back(event_observables(e.control, e.seed, e.masses, e.total_mass));
  }
  const auto averages = control_averages(events);
  const CriticalPoint fit = find_critical_point(averages, copt);
  const CriticalBootstrap boot = bootstrap_critical_point(events, fit, copt, o.bootstrap, o.seed);
  const double critical_err = critical_error(fit, boot);
  const RealizationJumps jumps = realization_jumps(events, copt.max_step);

  // Data collapse over the control values of the line above the critical point.
  std::vector<double> controls;
  std::vector<std::vector<CollapseEvent>> curves;
  for (std::size_t i = 0; i < results.events.size(); ++i) {
    const auto& e = results.events[i];
    if (e.control < fit.largest_above.x_low || e.control > fit.largest_above.x_high) continue;
    if (controls.empty() || controls.back() != e.control) controls.push_back(e.control), curves.emplace_back();
    CollapseEvent ce;
    for (double m : e.masses) ce.masses.push_back(m / e.total_mass);
    ce.average_mass = events[i].average_mass;
    ce.seed = e.seed;
    curves.back().push_back(std::move(ce));
  }
  CollapseOptions col;
  col.bins_per_decade = o.bins_per_decade;
  col.min_mass = o.min_nodes / static_cast<double>(results.nodes);
  col.tau_max_u = o.tau_max_u;
  const DataCollapse collapse = collapse_distributions(controls, curves, col);
  const CollapseBootstrap collapse_boot = bootstrap_collapse(controls, curves, col, o.bootstrap, o.seed + 1);

  // tau by maximum likelihood: the bounded power law on [min_mass, M] (below the cut-off, above
  // the resolution) of the pooled masses of the first curve in the scaling regime above c.
  std::optional<BoundedPowerLawFit> mle;
  std::string mle_error;
  double mle_control = NAN;
  for (std::size_t k = 0; k < collapse.curves.size() && !mle; ++k) {
    const auto& c = collapse.curves[k];
    if (!c.used) continue;
    mle_control = c.control;
    try {
      std::vector<double> pooled;
      for (const auto& e : curves[k])
        for (double m : e.masses)
          if (m >= col.min_mass && m <= c.average_mass) pooled.push_back(m);
      if (pooled.size() < 2) throw InputError("fewer than 2 masses in [min_mass, M]");
      BoundedPowerLawOptions bo;
      bo.xmin = col.min_mass > 0 ? col.min_mass : *std::min_element(pooled.begin(), pooled.end());
      bo.xmax = c.average_mass;
      mle = fit_bounded_power_law(pooled, bo, "criticality");
    } catch (const Error& e) {
      mle_error = e.what();
    }
    break;
  }
  if (!mle && mle_error.empty()) mle_error = "no curve in the scaling regime";
  // Collapse tau and MLE tau measure the same exponent: a strong disagreement is a warning.
  std::string tau_warning;
  if (mle && std::isfinite(collapse.tau)) {
    const double sd = std::hypot(std::isfinite(collapse_boot.tau_sd) ? collapse_boot.tau_sd : 0.0, mle->tau_err);
    if (std::abs(collapse.tau - mle->tau) > 3 * sd) {
      tau_warning = "tau from the collapse (" + significant(collapse.tau, 3) + ") and by MLE (" +
                    significant(mle->tau, 3) + ") differ by more than 3 standard errors";
    }
  }

  // --- criticality.json
  // Output folder: DIR unless -o (a read-only shared results folder can be analysed elsewhere).
  // Every output is renamed into place at the end, all or none (a full disk left an empty
  // folder, or criticality.json without its tables).
  const std::filesystem::path dir(o.output.empty() ? o.dir : o.output);
  OutputFiles outputs(dir);
  std::ostringstream text;
  JsonWriter j(text);
  const auto paper = [&](const char* name) {
    for (const auto& p : kPaper)
      if (std::string_view(p.name) == name) return pressure ? p.pressure : p.impact;
    return static_cast<double>(NAN);
  };
  j.begin_object();
  j.key("written_by").value(written_by());
  j.key("command").value(command_line());
  j.key("folder").value(o.dir);
  // The resolved options, so that the numbers can be reproduced from this file alone.
  j.key("options").begin_object();
  j.key("bracket").value(o.bracket.empty() ? std::string("automatic") : o.bracket);
  j.key("window").value(std::isfinite(o.window) ? shortest_decimal(o.window) : std::string("inf"));
  j.key("bootstrap").value(o.bootstrap);
  j.key("seed").value(static_cast<std::int64_t>(o.seed));
  j.key("bins_per_decade").value(o.bins_per_decade);
  j.key("min_nodes").value(o.min_nodes);
  j.key("tau_max_u").value(o.tau_max_u);
  j.key("jump").value(copt.jump);
  j.key("max_step").value(copt.max_step);
  j.key("min_decades").value(col.min_decades);
  j.key("min_tau_decades").value(col.min_tau_decades);
  j.key("branches").value(fit.both_branches ? "both (from the transition kind)" : "upper (from the transition kind)");
  j.end_object();
  j.key("files").begin_array();
  for (const auto& e : results.events) j.value(e.file.filename().string());
  j.end_array();
  j.key("load").value(pressure ? "pressure" : "impact");
  j.key("control").value(symbol);
  j.key("unit").value(unit);
  j.key("nodes").value(results.nodes);
  j.key("run_files").value(results.events.size());
  j.key("missing_tasks").value(results.missing_tasks);
  j.key("bootstrap_replicates").value(o.bootstrap);
  j.key("seed").value(static_cast<std::int64_t>(o.seed));
  j.key("bootstrap_note").value(boot.no_error_reason);
  j.key("collapse_bootstrap_note").value(collapse_boot.no_error_reason);
  j.key("controls").begin_array();
  for (const auto& a : averages) {
    j.begin_object();
    j.key("control").value(a.control);
    j.key("events").value(a.events);
    write_mean(j, "largest_fraction", a.largest_fraction);
    write_mean(j, "second_fraction", a.second_fraction);
    write_mean(j, "average_mass", a.average_mass);
    write_mean(j, "fragments", a.fragments);
    j.end_object();
  }
  j.end_array();
  j.key("critical").begin_object();
  j.key("value").value(fit.critical);
  j.key("error").value(critical_err);
  j.key("bootstrap_error").value(boot.critical.sd);
  j.key("grid_resolution").value(fit.grid_resolution);
  j.key("low").value(boot.critical.low);
  j.key("high").value(boot.critical.high);
  j.key("method").value(fit.both_branches ? "straightest log <Mmax/Mtot> vs log|X0 - Xc| on both sides of Xc"
                                          : "straightest log <Mmax/Mtot> vs log(X0 - Xc) above Xc");
  j.key("both_branches").value(fit.both_branches);
  j.key("bracket_low").value(fit.bracket_low);
  j.key("bracket_high").value(fit.bracket_high);
  j.key("at_bracket_edge").value(fit.at_bracket_edge);
  j.key("peak_second_fraction").value(fit.peak_second);
  j.key("peak_average_mass").value(fit.peak_average_mass);
  j.key("scan_c").begin_array();
  for (double c : fit.scan_c) j.value(c);
  j.end_array();
  j.key("scan_ssr").begin_array();
  for (double s : fit.scan_ssr) j.value(s);
  j.end_array();
  j.end_object();
  j.key("exponents").begin_object();
  write_exponent(j, "alpha", fit.alpha, boot.alpha, paper("alpha"));
  write_exponent(j, "beta", fit.beta, boot.beta, paper("beta"));
  write_exponent(j, "gamma", fit.gamma, boot.gamma, paper("gamma"));
  write_exponent(j, "gamma_below", fit.gamma_below, boot.gamma_below, NAN);
  j.end_object();
  j.key("lines").begin_object();
  write_line(j, "largest_above", fit.largest_above);
  write_line(j, "largest_below", fit.largest_below);
  write_line(j, "mass_above", fit.mass_above);
  write_line(j, "mass_below", fit.mass_below);
  j.end_object();
  j.key("transition").begin_object();
  j.key("kind").value(transition_name(fit.transition));
  j.key("criterion")
      .value("abrupt if <Mmax/Mtot> drops by >= " + shortest_decimal(copt.jump) +
             " between two control values x_i < x_j with (x_j - x_i) / ((x_i + x_j) / 2) <= " +
             shortest_decimal(copt.max_step) +
             "; unresolved if only a wider step between neighbours drops that much; "
             "continuous otherwise");
  j.key("largest_drop").value(fit.largest_drop);
  j.key("realization_drop").begin_object();
  j.key("mean").value(jumps.drop.mean);
  j.key("error").value(jumps.drop.error);
  j.key("seeds").value(jumps.drop.count);
  j.key("largest").value(jumps.largest);
  j.key("definition")
      .value(
          "per seed, the largest drop of its own Mmax/Mtot between two of its control values within the "
          "criterion's step; mean over seeds (about 1: each shell jumps; small: each comes apart gradually)");
  j.end_object();
  j.key("drop_low").value(fit.largest_drop_low);
  j.key("drop_high").value(fit.largest_drop_high);
  j.key("drop_sigma").value(fit.largest_drop_sigma);
  j.key("window_drop").value(fit.window_drop);
  j.key("window_drop_low").value(fit.window_drop_low);
  j.key("window_drop_high").value(fit.window_drop_high);
  j.end_object();
  j.key("collapse").begin_object();
  j.key("delta").value(collapse.delta);
  j.key("delta_error").value(collapse_boot.delta_sd);
  j.key("tau").value(collapse.tau);
  j.key("tau_error").value(collapse_boot.tau_sd);
  j.key("cutoff_b").value(collapse.cutoff_b);
  j.key("quality").value(collapse.quality);
  j.key("overlaps").value(collapse.overlaps);
  j.key("curves_used").value(collapse.curves_used);
  j.key("min_decades").value(col.min_decades);
  j.key("delta_reason").value(collapse.delta_reason);
  j.key("tau_reason").value(collapse.tau_reason);
  j.key("tau_decades").value(collapse.tau_decades);
  j.key("tau_points").value(collapse.tau_points);
  j.key("tau_replicates").value(collapse_boot.tau_replicates);
  j.key("replicates").value(collapse_boot.replicates);
  j.key("min_mass_fraction").value(col.min_mass);
  j.key("tau_max_u").value(col.tau_max_u);
  j.key("paper_delta").value(paper("delta"));
  j.key("paper_tau").value(paper("tau"));
  j.key("curves").begin_array();
  for (const auto& c : collapse.curves) {
    j.begin_object();
    j.key("control").value(c.control);
    j.key("average_mass").value(c.average_mass);
    j.key("events").value(c.events);
    j.key("used").value(c.used);
    j.key("u").begin_array();
    for (double u : c.u) j.value(u);
    j.end_array();
    j.key("density").begin_array();
    for (double f : c.density) j.value(f);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
  j.key("tau_mle").begin_object();
  j.key("control").value(mle_control);
  j.key("method").value("bounded power law on [min_mass, M] (m/Mtot), first curve in the scaling regime");
  if (mle) {
    j.key("tau").value(mle->tau);
    j.key("tau_err").value(mle->tau_err);
    j.key("xmin").value(mle->xmin);
    j.key("xmax").value(mle->xmax);
    j.key("n_tail").value(mle->n_tail);
    j.key("ks").value(mle->ks);
    j.key("warning").value(tau_warning);
  } else {
    j.key("error").value(mle_error);
  }
  j.end_object();
  j.end_object();
  text << '\n';
  outputs.add("criticality.json", text.str());

  // --- CSV tables
  std::ostringstream csv;
  // Derived tables: their provenance is criticality.json beside them.
  const std::string provenance = "# derived from criticality.json; " + written_by() + "; " + command_line() + "\n";
  csv << provenance;
  csv << "control,events,largest_fraction,largest_fraction_err,second_fraction,second_fraction_err,"
         "average_mass,average_mass_err,fragments,fragments_err\n";
  const auto num = [](double x) { return std::isfinite(x) ? shortest_decimal(x) : std::string(); };
  for (const auto& a : averages) {
    csv << num(a.control) << ',' << a.events << ',' << num(a.largest_fraction.mean) << ','
        << num(a.largest_fraction.error) << ',' << num(a.second_fraction.mean) << ',' << num(a.second_fraction.error)
        << ',' << num(a.average_mass.mean) << ',' << num(a.average_mass.error) << ',' << num(a.fragments.mean) << ','
        << num(a.fragments.error) << '\n';
  }
  outputs.add("criticality-controls.csv", csv.str());
  std::ostringstream ccsv;
  ccsv << provenance << "control,average_mass,u,density,used\n";
  for (const auto& c : collapse.curves)
    for (std::size_t i = 0; i < c.u.size(); ++i)
      ccsv << num(c.control) << ',' << num(c.average_mass) << ',' << num(c.u[i]) << ',' << num(c.density[i]) << ','
           << (c.used ? 1 : 0) << '\n';
  outputs.add("criticality-collapse.csv", ccsv.str());

  // --- figures (the report section's), drawn by gnuplot
  std::size_t figures = 0;
  std::string figure_note;
  if (o.plots && report::gnuplot_available()) {
    const JsonValue doc = parse_json(text.str(), (dir / "criticality.json").string());
    for (const auto& f : report::criticality_figures(doc, (dir / "criticality.json").string())) {
      outputs.add("criticality-" + f.stem + ".svg", report::svg_file_text(f.figure));
      ++figures;
    }
  } else if (o.plots) {
    figure_note = "note: gnuplot not found (Debian: gnuplot-nox): no figures drawn\n";
  }
  outputs.commit();

  // --- summary
  std::cout << "criticality of " << o.dir << ": " << (pressure ? "pressure" : "impact")
            << " sweep, N = " << results.nodes << ", " << results.events.size() << " run files, " << averages.size()
            << " control values";
  if (results.skipped_files > 0) {
    std::cout << " (" << results.skipped_files << " other .h5 file(s) "
              << (results.from_index ? "not listed in sweep.json" : "not run files") << " left out)";
  }
  std::cout << "\n";
  if (results.missing_tasks > 0 || results.mismatched_files > 0) {
    std::cerr << "warning: " << results.missing_tasks << " task(s) listed in sweep.json have no complete run file yet"
              << " (still running, failed or lost)";
    if (results.mismatched_files > 0)
      std::cerr << "; " << results.mismatched_files << " listed file(s) hold another task's scene";
    std::cerr << ": analysed the " << results.events.size() << " complete ones\n";
  }
  std::printf("  %10s %6s %18s %18s %18s %14s\n", symbol, "events", "Mmax/Mtot", "M2nd/Mtot", "(M2/M1)/Mtot",
              "fragments");
  for (const auto& a : averages) {
    std::printf("  %10s %6zu %18s %18s %18s %14s\n", significant(a.control, 5).c_str(), a.events,
                with_error(a.largest_fraction.mean, a.largest_fraction.error).c_str(),
                with_error(a.second_fraction.mean, a.second_fraction.error).c_str(),
                with_error(a.average_mass.mean, a.average_mass.error).c_str(),
                with_error(a.fragments.mean, a.fragments.error).c_str());
  }
  // At the bracket's edge every replicate lands on the edge too: no error to show.
  std::cout << "  critical point: " << (pressure ? "Pc" : "Ec") << " = "
            << (fit.at_bracket_edge ? significant(fit.critical, 4) : with_error(fit.critical, critical_err)) << " "
            << unit << " (bracket " << significant(fit.bracket_low, 5) << ".." << significant(fit.bracket_high, 5)
            << (fit.grid_resolution > 0 && !fit.at_bracket_edge
                    ? "; the jump is located only to this step: its " + significant(fit.grid_resolution, 3) +
                          " (uniform in it) with the bootstrap's " + significant(boot.critical.sd, 3)
                    : "")
            << (fit.at_bracket_edge ? ", AT ITS EDGE: not bracketed, no error; try --bracket" : "")
            << "); peaks: M2nd at " << significant(fit.peak_second, 5) << ", M2/M1 at "
            << significant(fit.peak_average_mass, 5) << "\n";
  std::cout << "  transition: " << transition_name(fit.transition) << " (";
  if (std::isfinite(fit.window_drop)) {
    std::cout << "<Mmax/Mtot> drops by " << significant(fit.window_drop, 3) << " from "
              << significant(fit.window_drop_low, 5) << " to " << significant(fit.window_drop_high, 5);
  } else {
    std::cout << "no two control values within " << significant(copt.max_step, 3) << " of each other";
  }
  std::cout << "; largest step " << significant(fit.largest_drop, 3) << " from " << significant(fit.largest_drop_low, 5)
            << " to " << significant(fit.largest_drop_high, 5) << ")\n";
  if (jumps.drop.count > 0) {
    std::cout << "  each realization: its Mmax/Mtot drops by " << with_error(jumps.drop.mean, jumps.drop.error)
              << " within " << significant(copt.max_step, 3) << " of the load (mean over " << jumps.drop.count
              << " seeds; largest " << significant(jumps.largest, 3) << ")\n";
  }
  const auto row = [&](const char* name, double v, const BootstrapSpread& s, const LineFit& line) {
    std::cout << "  " << name << " = " << with_error(v, s.sd) << "  (paper " << with_error(paper(name), NAN) << "; "
              << line.points << " points, R^2 = " << significant(line.r2, 4) << ")\n";
  };
  row("alpha", fit.alpha, boot.alpha, fit.largest_above);
  if (fit.both_branches) row("beta", fit.beta, boot.beta, fit.largest_below);
  row("gamma", fit.gamma, boot.gamma, fit.mass_above);
  if (fit.both_branches) {
    std::cout << "  gamma below = " << with_error(fit.gamma_below, boot.gamma_below.sd) << " (" << fit.mass_below.points
              << " points)\n";
  }
  std::cout << "  collapse: delta = " << with_error(collapse.delta, collapse_boot.delta_sd)
            << " (paper 1.6), tau = " << with_error(collapse.tau, collapse_boot.tau_sd) << " (paper "
            << significant(paper("tau"), 3) << "), weighted rms " << with_error(collapse.quality, NAN)
            << " decades over " << collapse.curves_used << " of " << collapse.curves.size()
            << " curves (M >= 10 x resolution)\n";
  if (!collapse.delta_reason.empty()) std::cout << "    no delta: " << collapse.delta_reason << "\n";
  if (!collapse.tau_reason.empty()) std::cout << "    no tau from the collapse: " << collapse.tau_reason << "\n";
  if (mle) {
    std::cout << "  tau (MLE, bounded power law, " << symbol << " = " << significant(mle_control, 5) << ", "
              << significant(mle->xmin, 3) << " <= m/Mtot <= M = " << significant(mle->xmax, 3) << ", " << mle->n_tail
              << " masses) = " << with_error(mle->tau, mle->tau_err) << "\n";
  } else {
    std::cout << "  tau (MLE): not fitted: " << mle_error << "\n";
  }
  if (!tau_warning.empty()) std::cerr << "warning: " << tau_warning << "\n";
  std::cout << "  bootstrap over seeds (whole realizations): " << o.bootstrap << " replicates (" << boot.failed
            << " failed)";
  if (!boot.no_error_reason.empty() || !collapse_boot.no_error_reason.empty()) {
    std::cout << "; " << (boot.no_error_reason.empty() ? collapse_boot.no_error_reason : boot.no_error_reason);
  }
  std::cout << "\n";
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
