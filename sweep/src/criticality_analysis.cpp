#include "shellfrag/sweep/criticality_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::sweep {
namespace {

// The collapse runs over the control values of the line above the critical point.
struct CollapseInput {
  std::vector<double> controls;
  std::vector<std::vector<CollapseEvent>> curves;
};

CollapseInput collapse_input(const SweepResults& results, const std::vector<EventObservables>& events,
                             const LineFit& above) {
  CollapseInput in;
  for (std::size_t i = 0; i < results.events.size(); ++i) {
    const auto& e = results.events[i];
    if (e.control < above.x_low || e.control > above.x_high) continue;
    if (in.controls.empty() || in.controls.back() != e.control)
      in.controls.push_back(e.control), in.curves.emplace_back();
    CollapseEvent ce;
    for (double m : e.masses) ce.masses.push_back(m / e.total_mass);
    ce.average_mass = events[i].average_mass;
    ce.seed = e.seed;
    in.curves.back().push_back(std::move(ce));
  }
  return in;
}

TauMaximumLikelihood tau_by_maximum_likelihood(const CollapseInput& in, const CriticalityAnalysis& a) {
  TauMaximumLikelihood t;
  const double min_mass = a.collapse_options.min_mass;
  for (std::size_t k = 0; k < a.collapse.curves.size() && !t.fit; ++k) {
    const auto& c = a.collapse.curves[k];
    if (!c.used) continue;
    t.control = c.control;
    try {
      std::vector<double> pooled;
      for (const auto& e : in.curves[k])
        for (double m : e.masses)
          if (m >= min_mass && m <= c.average_mass) pooled.push_back(m);
      if (pooled.size() < 2) throw InputError("fewer than 2 masses in [min_mass, M]");
      BoundedPowerLawOptions bo;
      bo.xmin = min_mass > 0 ? min_mass : *std::min_element(pooled.begin(), pooled.end());
      bo.xmax = c.average_mass;
      t.fit = fit_bounded_power_law(pooled, bo, "criticality");
    } catch (const Error& e) {
      t.error = e.what();
    }
    break;
  }
  if (!t.fit && t.error.empty()) t.error = "no curve in the scaling regime";
  // Collapse tau and MLE tau measure the same exponent: a strong disagreement is a warning.
  if (t.fit && std::isfinite(a.collapse.tau)) {
    const double boot_sd = a.collapse_bootstrap.tau_sd;
    const double sd = std::hypot(std::isfinite(boot_sd) ? boot_sd : 0.0, t.fit->tau_err);
    if (std::abs(a.collapse.tau - t.fit->tau) > 3 * sd) {
      t.warning = "tau from the collapse (" + significant(a.collapse.tau, 3) + ") and by MLE (" +
                  significant(t.fit->tau, 3) + ") differ by more than 3 standard errors";
    }
  }
  return t;
}

}  // namespace

CriticalityAnalysis analyse_criticality(const SweepResults& results, const CriticalityOptions& o) {
  std::vector<EventObservables> events;
  for (const auto& e : results.events) events.push_back(event_observables(e.control, e.seed, e.masses, e.total_mass));
  CriticalityAnalysis a;
  a.averages = control_averages(events);
  a.fit = find_critical_point(a.averages, o.critical);
  a.bootstrap = bootstrap_critical_point(events, a.fit, o.critical, o.bootstrap, o.seed);
  a.critical_error = critical_error(a.fit, a.bootstrap);
  a.jumps = realization_jumps(events, o.critical.max_step);

  const CollapseInput in = collapse_input(results, events, a.fit.largest_above);
  a.collapse_options.bins_per_decade = o.bins_per_decade;
  a.collapse_options.min_mass = o.min_nodes / static_cast<double>(results.nodes);
  a.collapse_options.tau_max_u = o.tau_max_u;
  a.collapse = collapse_distributions(in.controls, in.curves, a.collapse_options);
  a.collapse_bootstrap = bootstrap_collapse(in.controls, in.curves, a.collapse_options, o.bootstrap, o.seed + 1);
  a.mle = tau_by_maximum_likelihood(in, a);
  return a;
}

double paper_exponent(std::string_view name, sim::Loading loading) {
  struct PaperValue {
    std::string_view name;
    double pressure, impact;
  };
  // PRE 71, 016108: alpha 0.66 +- 0.02 (both), beta 0.5 +- 0.02 (impact), gamma 0.8 / 0.79,
  // delta 1.6 +- 0.03, tau 1.55 +- 0.03 (pressure) / 1.35 +- 0.03 (impact).
  constexpr PaperValue paper[] = {
      {"alpha", 0.66, 0.66}, {"beta", NAN, 0.5}, {"gamma", 0.8, 0.79}, {"delta", 1.6, 1.6}, {"tau", 1.55, 1.35}};
  for (const auto& p : paper) {
    if (p.name == name) return loading == sim::Loading::pressure ? p.pressure : p.impact;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace shellfrag::sweep
