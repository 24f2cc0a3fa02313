#include "shellfrag/sweep/criticality_text.hpp"

#include <cmath>
#include <string>

#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/printf_text.hpp"

namespace shellfrag::sweep {
namespace {

// One row of the table of averages: the control value, the events and four columns.
std::string columns(const std::string& control, const std::string& events, const std::string& largest,
                    const std::string& second, const std::string& average, const std::string& fragments) {
  return printf_text("  %10s %6s %18s %18s %18s %14s\n", control.c_str(), events.c_str(), largest.c_str(),
                     second.c_str(), average.c_str(), fragments.c_str());
}

std::string with_error(double v, double e) {
  if (!std::isfinite(v)) return "-";
  return significant(v, 4) + (std::isfinite(e) ? " +- " + significant(e, 2) : "");
}

}  // namespace

void write_criticality_text(std::ostream& out, std::ostream& warnings, const SweepResults& results,
                            const CriticalityAnalysis& a, const CriticalityOptions& options, std::string_view folder) {
  const bool pressure = results.loading == sim::Loading::pressure;
  const std::string unit(sim::load_unit(results.loading)), symbol(sim::load_symbol(results.loading));
  const auto& averages = a.averages;
  const CriticalPoint& fit = a.fit;
  const CriticalBootstrap& boot = a.bootstrap;
  const double critical_err = a.critical_error;
  const RealizationJumps& jumps = a.jumps;
  const DataCollapse& collapse = a.collapse;
  const CollapseBootstrap& collapse_boot = a.collapse_bootstrap;
  const auto& mle = a.mle.fit;
  const double max_step = options.critical.max_step;
  const auto paper = [&](const char* name) { return paper_exponent(name, results.loading); };
  out << "criticality of " << folder << ": " << sim::loading_name(results.loading) << " sweep, N = " << results.nodes
      << ", " << results.events.size() << " run files, " << averages.size() << " control values";
  if (results.skipped_files > 0) {
    out << " (" << results.skipped_files << " other .h5 file(s) "
        << (results.from_index ? "not listed in sweep.json" : "not run files") << " left out)";
  }
  out << "\n";
  if (results.missing_tasks > 0 || results.mismatched_files > 0) {
    warnings << "warning: " << results.missing_tasks << " task(s) listed in sweep.json have no complete run file yet"
             << " (still running, failed or lost)";
    if (results.mismatched_files > 0)
      warnings << "; " << results.mismatched_files << " listed file(s) hold another task's scene";
    warnings << ": analysed the " << results.events.size() << " complete ones\n";
  }
  out << columns(symbol, "events", "Mmax/Mtot", "M2nd/Mtot", "(M2/M1)/Mtot", "fragments");
  for (const auto& c : averages) {
    out << columns(significant(c.control, 5), std::to_string(c.events),
                   with_error(c.largest_fraction.mean, c.largest_fraction.error),
                   with_error(c.second_fraction.mean, c.second_fraction.error),
                   with_error(c.average_mass.mean, c.average_mass.error),
                   with_error(c.fragments.mean, c.fragments.error));
  }
  // At the bracket's edge every replicate lands on the edge too: no error to show.
  out << "  critical point: " << (pressure ? "Pc" : "Ec") << " = "
      << (fit.at_bracket_edge ? significant(fit.critical, 4) : with_error(fit.critical, critical_err)) << " " << unit
      << " (bracket " << significant(fit.bracket_low, 5) << ".." << significant(fit.bracket_high, 5)
      << (fit.grid_resolution > 0 && !fit.at_bracket_edge
              ? "; the jump is located only to this step: its " + significant(fit.grid_resolution, 3) +
                    " (uniform in it) with the bootstrap's " + significant(boot.critical.sd, 3)
              : "")
      << (fit.at_bracket_edge ? ", AT ITS EDGE: not bracketed, no error; try --bracket" : "") << "); peaks: M2nd at "
      << significant(fit.peak_second, 5) << ", M2/M1 at " << significant(fit.peak_average_mass, 5) << "\n";
  out << "  transition: " << transition_name(fit.transition) << " (";
  if (std::isfinite(fit.window_drop)) {
    out << "<Mmax/Mtot> drops by " << significant(fit.window_drop, 3) << " from " << significant(fit.window_drop_low, 5)
        << " to " << significant(fit.window_drop_high, 5);
  } else {
    out << "no two control values within " << significant(max_step, 3) << " of each other";
  }
  out << "; largest step " << significant(fit.largest_drop, 3) << " from " << significant(fit.largest_drop_low, 5)
      << " to " << significant(fit.largest_drop_high, 5) << ")\n";
  if (jumps.drop.count > 0) {
    out << "  each realization: its Mmax/Mtot drops by " << with_error(jumps.drop.mean, jumps.drop.error) << " within "
        << significant(max_step, 3) << " of the load (mean over " << jumps.drop.count << " seeds; largest "
        << significant(jumps.largest, 3) << ")\n";
  }
  const auto row = [&](const char* name, double v, const BootstrapSpread& s, const LineFit& line) {
    out << "  " << name << " = " << with_error(v, s.sd) << "  (paper " << with_error(paper(name), NAN) << "; "
        << line.points << " points, R^2 = " << significant(line.r2, 4) << ")\n";
  };
  row("alpha", fit.alpha, boot.alpha, fit.largest_above);
  if (fit.both_branches) row("beta", fit.beta, boot.beta, fit.largest_below);
  row("gamma", fit.gamma, boot.gamma, fit.mass_above);
  if (fit.both_branches) {
    out << "  gamma below = " << with_error(fit.gamma_below, boot.gamma_below.sd) << " (" << fit.mass_below.points
        << " points)\n";
  }
  out << "  collapse: delta = " << with_error(collapse.delta, collapse_boot.delta_sd)
      << " (paper 1.6), tau = " << with_error(collapse.tau, collapse_boot.tau_sd) << " (paper "
      << significant(paper("tau"), 3) << "), weighted rms " << with_error(collapse.quality, NAN) << " decades over "
      << collapse.curves_used << " of " << collapse.curves.size() << " curves (M >= 10 x resolution)\n";
  if (!collapse.delta_reason.empty()) out << "    no delta: " << collapse.delta_reason << "\n";
  if (!collapse.tau_reason.empty()) out << "    no tau from the collapse: " << collapse.tau_reason << "\n";
  if (mle) {
    out << "  tau (MLE, bounded power law, " << symbol << " = " << significant(a.mle.control, 5) << ", "
        << significant(mle->xmin, 3) << " <= m/Mtot <= M = " << significant(mle->xmax, 3) << ", " << mle->n_tail
        << " masses) = " << with_error(mle->tau, mle->tau_err) << "\n";
  } else {
    out << "  tau (MLE): not fitted: " << a.mle.error << "\n";
  }
  if (!a.mle.warning.empty()) warnings << "warning: " << a.mle.warning << "\n";
  out << "  bootstrap over seeds (whole realizations): " << options.bootstrap << " replicates (" << boot.failed
      << " failed)";
  if (!boot.no_error_reason.empty() || !collapse_boot.no_error_reason.empty()) {
    out << "; " << (boot.no_error_reason.empty() ? collapse_boot.no_error_reason : boot.no_error_reason);
  }
  out << "\n";
}

}  // namespace shellfrag::sweep
