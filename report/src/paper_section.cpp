#include "shellfrag/report/paper_section.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "report_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/report/criticality_section.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Measured {
  double value = kNaN, error = kNaN;
};

// A field that criticality leaves out when it measured nothing (tau_mle without a curve in
// the scaling regime): NaN then.
double field(const JsonValue& object, const char* key) { return object.has(key) ? object[key].number_or_nan() : kNaN; }

Measured exponent(const JsonValue& doc, const char* name) {
  const JsonValue& e = doc["exponents"][name];
  return {field(e, "value"), field(e, "error")};
}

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

std::vector<PaperRow> paper_rows(const JsonValue& impact, const JsonValue& pressure) {
  const auto collapse = [](const JsonValue& d, const char* v, const char* e) {
    return Measured{field(d["collapse"], v), field(d["collapse"], e)};
  };
  const auto mle = [](const JsonValue& d) {
    return Measured{field(d["tau_mle"], "tau"), field(d["tau_mle"], "tau_err")};
  };
  const std::vector<std::pair<PaperValue, Measured>> rows{
      {{"alpha (impact)", 0.66, 0.02}, exponent(impact, "alpha")},
      {{"beta (impact)", 0.5, 0.02}, exponent(impact, "beta")},
      {{"gamma (impact)", 0.79, 0.02}, exponent(impact, "gamma")},
      {{"alpha (pressure)", 0.66, 0.02}, exponent(pressure, "alpha")},
      {{"gamma (pressure)", 0.8, 0.02}, exponent(pressure, "gamma")},
      {{"delta (impact, collapse)", 1.6, 0.03}, collapse(impact, "delta", "delta_error")},
      {{"delta (pressure, collapse)", 1.6, 0.03}, collapse(pressure, "delta", "delta_error")},
      {{"tau (impact, collapse)", 1.35, 0.03}, collapse(impact, "tau", "tau_error")},
      {{"tau (impact, ML)", 1.35, 0.03}, mle(impact)},
      {{"tau (pressure, collapse)", 1.55, 0.03}, collapse(pressure, "tau", "tau_error")},
      {{"tau (pressure, ML)", 1.55, 0.03}, mle(pressure)},
  };
  std::vector<PaperRow> out;
  for (const auto& [p, m] : rows) out.push_back({p.quantity, p.value, p.error, m.value, m.error});
  return out;
}

ReportSection paper_section(const JsonValue& impact, const std::string& impact_source, const JsonValue& pressure,
                            const std::string& pressure_source) {
  for (const auto& [doc, source, load] :
       {std::tuple{&impact, &impact_source, "impact"}, std::tuple{&pressure, &pressure_source, "pressure"}}) {
    if (!doc->has("load") || doc->operator[]("load").string() != load) {
      throw InputError(*source + ": not the criticality.json of a" + std::string(load[0] == 'i' ? "n " : " ") + load +
                       " sweep");
    }
  }
  std::vector<PaperRow> rows;
  try {
    rows = paper_rows(impact, pressure);
  } catch (const InputError& e) {
    throw InputError(impact_source + " / " + pressure_source + ": " + e.what());
  }
  const std::string impact_kind = impact["transition"]["kind"].string();
  const std::string pressure_kind = pressure["transition"]["kind"].string();
  std::ostringstream h;
  h << "<p>Impact sweep " << html_escape(impact_source) << " (N = " << impact["nodes"].number() << "), pressure sweep "
    << html_escape(pressure_source) << " (N = " << pressure["nodes"].number()
    << "). Paper: Wittel et al., PRE 71, 016108 (2005). &sigma; = (ours - paper) / the two errors combined.</p>\n";
  h << "<table>\n<tr><th>quantity</th><th>paper</th><th>ours</th><th>&sigma;</th></tr>\n";
  // The kind, with how far each realization drops within the criterion's step where known.
  const auto kind_cell = [](const JsonValue& doc) {
    const std::string drop = realization_drop_text(doc).value;
    return html_escape(doc["transition"]["kind"].string()) +
           (drop.empty() ? "" : " (each realization drops " + drop + ")");
  };
  h << "<tr><td>transition (impact)</td><td>continuous</td><td>" << kind_cell(impact) << "</td><td>"
    << (impact_kind == "continuous" ? "agrees" : "differs") << "</td></tr>\n";
  h << "<tr><td>transition (pressure)</td><td>abrupt</td><td>" << kind_cell(pressure) << "</td><td>"
    << (pressure_kind == "abrupt" ? "agrees" : "differs") << "</td></tr>\n";
  h << "<tr><td>critical point (impact)</td><td>-</td><td>"
    << with_error(impact["critical"]["value"].number_or_nan(), impact["critical"]["error"].number_or_nan(), 3) << " "
    << html_escape(impact["unit"].string()) << "</td><td></td></tr>\n";
  h << "<tr><td>critical point (pressure)</td><td>-</td><td>"
    << with_error(pressure["critical"]["value"].number_or_nan(), pressure["critical"]["error"].number_or_nan(), 3)
    << " " << html_escape(pressure["unit"].string()) << "</td><td></td></tr>\n";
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
