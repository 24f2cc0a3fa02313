#include "shellfrag/report/paper_section.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>

#include "report_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/report/criticality_section.hpp"
#include "shellfrag/report/html.hpp"
#include "shellfrag/sim/scene.hpp"

namespace shellfrag::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Measured {
  double value = kNaN, error = kNaN;
};

// The paper's values (PRE 71, 016108): text and Figs. 7-14.
struct PaperValue {
  const char* quantity;
  double value, error;
};

}  // namespace

double PaperRow::sigmas() const {
  const double e = std::hypot(std::isfinite(ours_error) ? ours_error : 0.0, paper_error);
  return e > 0 ? (ours - paper) / e : kNaN;
}

std::vector<PaperRow> paper_rows(const sweep::CriticalityRecord& impact, const sweep::CriticalityRecord& pressure) {
  const auto exponent = [](double value, const BootstrapSpread& spread) { return Measured{value, spread.sd}; };
  const auto collapse_delta = [](const sweep::CriticalityRecord& r) {
    return Measured{r.analysis.collapse.delta, r.analysis.collapse_bootstrap.delta_sd};
  };
  const auto collapse_tau = [](const sweep::CriticalityRecord& r) {
    return Measured{r.analysis.collapse.tau, r.analysis.collapse_bootstrap.tau_sd};
  };
  const auto mle = [](const sweep::CriticalityRecord& r) {
    const auto& fit = r.analysis.mle.fit;
    return fit ? Measured{fit->tau, fit->tau_err} : Measured{};
  };
  const auto& i = impact.analysis;
  const auto& p = pressure.analysis;
  const std::vector<std::pair<PaperValue, Measured>> rows{
      {{"alpha (impact)", 0.66, 0.02}, exponent(i.fit.alpha, i.bootstrap.alpha)},
      {{"beta (impact)", 0.5, 0.02}, exponent(i.fit.beta, i.bootstrap.beta)},
      {{"gamma (impact)", 0.79, 0.02}, exponent(i.fit.gamma, i.bootstrap.gamma)},
      {{"alpha (pressure)", 0.66, 0.02}, exponent(p.fit.alpha, p.bootstrap.alpha)},
      {{"gamma (pressure)", 0.8, 0.02}, exponent(p.fit.gamma, p.bootstrap.gamma)},
      {{"delta (impact, collapse)", 1.6, 0.03}, collapse_delta(impact)},
      {{"delta (pressure, collapse)", 1.6, 0.03}, collapse_delta(pressure)},
      {{"tau (impact, collapse)", 1.35, 0.03}, collapse_tau(impact)},
      {{"tau (impact, ML)", 1.35, 0.03}, mle(impact)},
      {{"tau (pressure, collapse)", 1.55, 0.03}, collapse_tau(pressure)},
      {{"tau (pressure, ML)", 1.55, 0.03}, mle(pressure)},
  };
  std::vector<PaperRow> out;
  for (const auto& [p, m] : rows) out.push_back({p.quantity, p.value, p.error, m.value, m.error});
  return out;
}

ReportSection paper_section(const sweep::CriticalityRecord& impact, const std::string& impact_source,
                            const sweep::CriticalityRecord& pressure, const std::string& pressure_source) {
  for (const auto& [record, source, loading] : {std::tuple{&impact, &impact_source, sim::Loading::impact},
                                                std::tuple{&pressure, &pressure_source, sim::Loading::pressure}}) {
    if (record->loading != loading) {
      const std::string load(sim::loading_name(loading));
      throw InputError(*source + ": not the criticality.json of a" + std::string(load[0] == 'i' ? "n " : " ") + load +
                       " sweep");
    }
  }
  const std::vector<PaperRow> rows = paper_rows(impact, pressure);
  const std::string impact_kind(transition_name(impact.analysis.fit.transition));
  const std::string pressure_kind(transition_name(pressure.analysis.fit.transition));
  std::ostringstream h;
  h << "<p>Impact sweep " << html_escape(impact_source) << " (N = " << impact.nodes << "), pressure sweep "
    << html_escape(pressure_source) << " (N = " << pressure.nodes
    << "). Paper: Wittel et al., PRE 71, 016108 (2005). &sigma; = (ours - paper) / the two errors combined.</p>\n";
  h << "<table>\n<tr><th>quantity</th><th>paper</th><th>ours</th><th>&sigma;</th></tr>\n";
  // The kind, with how far each realization drops within the criterion's step where known.
  const auto kind_cell = [](const sweep::CriticalityRecord& r) {
    const std::string drop = realization_drop_text(r).value;
    return html_escape(std::string(transition_name(r.analysis.fit.transition))) +
           (drop.empty() ? "" : " (each realization drops " + drop + ")");
  };
  h << "<tr><td>transition (impact)</td><td>continuous</td><td>" << kind_cell(impact) << "</td><td>"
    << (impact_kind == "continuous" ? "agrees" : "differs") << "</td></tr>\n";
  h << "<tr><td>transition (pressure)</td><td>abrupt</td><td>" << kind_cell(pressure) << "</td><td>"
    << (pressure_kind == "abrupt" ? "agrees" : "differs") << "</td></tr>\n";
  for (const auto& [name, r] : {std::pair{"impact", &impact}, std::pair{"pressure", &pressure}}) {
    h << "<tr><td>critical point (" << name << ")</td><td>-</td><td>"
      << with_error(r->analysis.fit.critical, r->analysis.critical_error, 3) << " "
      << html_escape(std::string(r->unit())) << "</td><td></td></tr>\n";
  }
  for (const auto& r : rows) {
    const double s = r.sigmas();
    h << "<tr><td>" << html_escape(r.quantity) << "</td><td>" << with_error(r.paper, r.paper_error, 3) << "</td><td>"
      << with_error(r.ours, r.ours_error, 3) << "</td><td>" << (std::isfinite(s) ? significant(s, 2) : std::string("-"))
      << "</td></tr>\n";
  }
  h << "</table>\n";
  ReportSection section{"paper", "Reproducing the paper", h.str(), nullptr};
  section.write_numbers = [rows, impact_kind, pressure_kind, impact_source, pressure_source](JsonWriter& j) {
    j.begin_object();
    j.key("impact_file").value(impact_source);
    j.key("pressure_file").value(pressure_source);
    j.key("transition_impact").begin_object().key("paper").value("continuous").key("ours").value(impact_kind);
    j.end_object();
    j.key("transition_pressure").begin_object().key("paper").value("abrupt").key("ours").value(pressure_kind);
    j.end_object();
    j.key("rows").begin_array();
    for (const auto& r : rows) {
      j.begin_object().key("quantity").value(r.quantity).key("paper").value(r.paper);
      j.key("paper_error").value(r.paper_error).key("ours").value(r.ours).key("ours_error").value(r.ours_error);
      j.key("sigmas").value(r.sigmas()).end_object();
    }
    j.end_array();
    j.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
