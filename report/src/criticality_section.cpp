#include "shellfrag/report/criticality_section.hpp"

#include <cmath>
#include <sstream>

#include "report_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

// "; each realization's own Mmax/Mtot drops by 0.92 ± 0.03 within that step (mean over 4 seeds)".
std::string realization_drop_clause(const JsonValue& doc) {
  const RealizationDropText drop = realization_drop_text(doc);
  if (drop.value.empty()) return "";
  return "; each realization's own M<sub>max</sub>/M<sub>tot</sub> drops by " + drop.value +
         " within that step (mean over " + shortest_decimal(drop.seeds) + " seeds)";
}

using Column = std::vector<double>;

struct Controls {
  Column x, largest, largest_err, second, second_err, mass, mass_err, fragments, fragments_err;
};

Controls read_controls(const JsonValue& doc) {
  Controls c;
  for (const auto& p : doc["controls"].array()) {
    c.x.push_back(p["control"].number());
    c.largest.push_back(p["largest_fraction"]["mean"].number_or_nan());
    c.largest_err.push_back(p["largest_fraction"]["error"].number_or_nan());
    c.second.push_back(p["second_fraction"]["mean"].number_or_nan());
    c.second_err.push_back(p["second_fraction"]["error"].number_or_nan());
    c.mass.push_back(p["average_mass"]["mean"].number_or_nan());
    c.mass_err.push_back(p["average_mass"]["error"].number_or_nan());
    c.fragments.push_back(p["fragments"]["mean"].number_or_nan());
    c.fragments_err.push_back(p["fragments"]["error"].number_or_nan());
  }
  return c;
}

// A number in gnuplot input: exact shortest decimal, NaN for a missing value.
std::string gp_num(double x) { return std::isfinite(x) ? shortest_decimal(x) : "NaN"; }

// gnuplot's single-quoted string: a quote is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char ch : text) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

// Points of one branch against |x - c|: x in [low, high] on the side of c; column 4 is the
// fitted line at the point (NaN when no line was fitted).
DataBlock branch_block(const std::string& name, const Column& x, const Column& y, const Column& err, double c,
                       const JsonValue& line, bool above) {
  DataBlock b{name, {{}, {}, {}, {}}};
  if (line["points"].number() < 1) return b;
  const double lo = line["x_low"].number_or_nan(), hi = line["x_high"].number_or_nan();
  const double a = line["intercept"].number_or_nan(), slope = line["slope"].number_or_nan();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = above ? x[i] - c : c - x[i];
    if (!(d > 0) || x[i] < lo || x[i] > hi) continue;
    b.columns[0].push_back(d);
    b.columns[1].push_back(y[i]);
    b.columns[2].push_back(err[i]);
    b.columns[3].push_back(std::pow(10.0, a + slope * std::log10(d)));
  }
  return b;
}

bool fitted(const JsonValue& line) {
  return std::isfinite(line["intercept"].number_or_nan()) && std::isfinite(line["slope"].number_or_nan());
}

std::string value_with_error(const JsonValue& v) {
  return with_error(v["value"].number_or_nan(), v["error"].number_or_nan());
}

}  // namespace

std::vector<NamedFigure> criticality_figures(const JsonValue& doc, const std::string& source) {
  try {
    const Controls c = read_controls(doc);
    const std::string symbol = doc["control"].string(), unit = doc["unit"].string();
    // Log grids span decades: a log x axis when the values do (and are positive).
    const bool log_x = !c.x.empty() && c.x.front() > 0 && c.x.back() >= 5 * c.x.front();
    const std::string xlabel = "set xlabel " + quoted(symbol + " [" + unit + "]") + "\n" +
                               (log_x ? "set logscale x\n" : "") + "set format y '10^{%L}'\n";
    const double xc = doc["critical"]["value"].number_or_nan();
    const std::string crit = std::isfinite(xc) ? "set arrow from " + gp_num(xc) + ", graph 0 to " + gp_num(xc) +
                                                     ", graph 1 nohead dashtype 2 lc rgb 'gray40'\n"
                                               : "";
    const std::string where = " (N = " + gp_num(doc["nodes"].number()) + ", " + doc["load"].string() + ")";
    std::vector<NamedFigure> out;

    NamedFigure order{"order-parameter", {}};
    order.figure.title = "Largest and second largest fragment" + where;
    order.figure.data.push_back({"C", {c.x, c.largest, c.largest_err, c.second, c.second_err}});
    order.figure.script = xlabel + crit +
                          "set ylabel 'fraction of M_{tot}'\nset logscale y\nset key bottom left\n"
                          "plot $C using 1:2:3 with yerrorlines pt 7 title '<M_{max}/M_{tot}>', "
                          "$C using 1:4:5 with yerrorlines pt 5 title '<M_{2nd}/M_{tot}>'";
    out.push_back(std::move(order));

    NamedFigure mass{"average-mass", {}};
    mass.figure.title = "Average fragment mass" + where;
    mass.figure.data.push_back({"C", {c.x, c.mass, c.mass_err}});
    mass.figure.script = xlabel + crit +
                         "set ylabel '<M_2/M_1>/M_{tot}'\nset logscale y\n"
                         "plot $C using 1:2:3 with yerrorlines pt 7 title 'average mass'";
    out.push_back(std::move(mass));

    NamedFigure frag{"fragments", {}};
    frag.figure.title = "Number of fragments" + where;
    frag.figure.data.push_back({"C", {c.x, c.fragments, c.fragments_err}});
    frag.figure.script = xlabel + crit +
                         "set ylabel 'fragments per event'\nset logscale y\n"
                         "plot $C using 1:2:3 with yerrorlines pt 7 title 'mean fragment count'";
    out.push_back(std::move(frag));

    const auto& lines = doc["lines"];
    const auto loglog = [&](const std::string& stem, const std::string& title, const Column& y, const Column& err,
                            const char* above_key, const char* below_key, const std::string& ylabel,
                            const std::string& above_name, const std::string& below_name) {
      NamedFigure f{stem, {}};
      f.figure.title = title + where;
      f.figure.data.push_back(branch_block("A", c.x, y, err, xc, lines[above_key], true));
      f.figure.data.push_back(branch_block("B", c.x, y, err, xc, lines[below_key], false));
      std::string plot =
          "plot $A using 1:2:3 with yerrorbars pt 7 lc rgb 'dark-red' title " + quoted(symbol + " > " + symbol + "_c");
      if (fitted(lines[above_key])) {
        plot += ", $A using 1:4 with lines lc rgb 'dark-red' title " + quoted(above_name);
      }
      if (!f.figure.data[1].columns[0].empty()) {
        plot +=
            ", $B using 1:2:3 with yerrorbars pt 5 lc rgb 'dark-blue' title " + quoted(symbol + " < " + symbol + "_c");
        if (fitted(lines[below_key])) {
          plot += ", $B using 1:4 with lines lc rgb 'dark-blue' title " + quoted(below_name);
        }
      }
      if (f.figure.data[1].columns[0].empty()) f.figure.data.pop_back();
      f.figure.script = "set logscale xy\nset format xy '10^{%L}'\nset xlabel " +
                        quoted("|" + symbol + " - " + symbol + "_c| [" + unit + "]") + "\nset ylabel " +
                        quoted(ylabel) + "\nset key bottom left\n" + plot;
      out.push_back(std::move(f));
    };
    const auto& ex = doc["exponents"];
    loglog("largest-loglog", "Largest fragment against the distance to the critical point", c.largest, c.largest_err,
           "largest_above", "largest_below", "<M_{max}/M_{tot}>",
           "alpha = " + significant(ex["alpha"]["value"].number_or_nan(), 3),
           "beta = " + significant(ex["beta"]["value"].number_or_nan(), 3));
    loglog("mass-loglog", "Average mass against the distance to the critical point", c.mass, c.mass_err, "mass_above",
           "mass_below", "<M_2/M_1>/M_{tot}", "gamma = " + significant(ex["gamma"]["value"].number_or_nan(), 3),
           "gamma below = " + significant(ex["gamma_below"]["value"].number_or_nan(), 3));

    NamedFigure scan{"straightness", {}};
    scan.figure.title = "Straightness of the log-log line against the trial critical point" + where;
    Column sc, ss;
    for (const auto& v : doc["critical"]["scan_c"].array()) sc.push_back(v.number_or_nan());
    for (const auto& v : doc["critical"]["scan_ssr"].array()) ss.push_back(v.number_or_nan());
    scan.figure.data.push_back({"S", {sc, ss}});
    scan.figure.script = "set xlabel " + quoted("trial " + symbol + "_c [" + unit + "]") + "\n" + crit +
                         "set ylabel 'residual sum of squares [decades^2]'\nset logscale y\n"
                         "plot $S using 1:2 with lines lw 2 title 'log-log line residual'";
    out.push_back(std::move(scan));

    const auto& col = doc["collapse"];
    const double delta = col["delta"].number_or_nan();
    NamedFigure collapse{"collapse", {}};
    collapse.figure.title = "Data collapse of F(m) above the critical point" + where;
    std::string plot;
    int k = 0;
    for (const auto& curve : col["curves"].array()) {
      const double m = curve["average_mass"].number_or_nan();
      Column u, g;
      const auto& us = curve["u"].array();
      const auto& fs = curve["density"].array();
      for (std::size_t i = 0; i < us.size() && i < fs.size(); ++i) {
        u.push_back(us[i].number_or_nan());
        g.push_back(fs[i].number_or_nan() * std::pow(m, std::isfinite(delta) ? delta : 0.0));
      }
      if (u.empty()) continue;
      const std::string name = "K" + std::to_string(k++);
      collapse.figure.data.push_back({name, {u, g}});
      plot += std::string(plot.empty() ? "plot " : ", ") + "$" + name +
              " using 1:2 with linespoints pt 7 ps 0.6 title " +
              quoted(symbol + " = " + significant(curve["control"].number(), 4));
    }
    if (!plot.empty()) {
      collapse.figure.script = "set logscale xy\nset format xy '10^{%L}'\nset xlabel 'm/M'\nset ylabel " +
                               quoted("F(m) M^{" + significant(delta, 3) + "}") + "\nset key outside right\n" + plot;
      collapse.figure.width_px = 820;
      out.push_back(std::move(collapse));
    }
    return out;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

ReportSection criticality_section(const JsonValue& doc, const std::string& source) {
  const auto figures = criticality_figures(doc, source);
  ReportSection s;
  s.id = "criticality";
  s.title = "Fragmentation transition and critical exponents";
  const auto& ex = doc["exponents"];
  const auto& col = doc["collapse"];
  const auto& crit = doc["critical"];
  const std::string symbol = doc["control"].string(), unit = doc["unit"].string();
  std::ostringstream h;
  h << "<p>" << html_escape(doc["load"].string()) << " sweep of " << html_escape(doc["folder"].string())
    << ": N = " << gp_num(doc["nodes"].number()) << " nodes, " << gp_num(doc["run_files"].number()) << " runs over "
    << doc["controls"].array().size() << " values of " << html_escape(symbol)
    << ". Critical point by the paper's method "
    << "(the straightest log-log line of &lt;M<sub>max</sub>/M<sub>tot</sub>&gt;): " << html_escape(symbol)
    << "<sub>c</sub> = " << value_with_error(crit) << " " << html_escape(unit) << " (scanned between "
    << significant(crit["bracket_low"].number(), 5) << " and " << significant(crit["bracket_high"].number(), 5) << " "
    << html_escape(unit)
    << (crit["at_bracket_edge"].boolean() ? "; the best value lies at the edge of that range: not bracketed" : "")
    << "); peak of &lt;M<sub>2nd</sub>/M<sub>tot</sub>&gt; at " << significant(crit["peak_second_fraction"].number(), 5)
    << ", of &lt;M<sub>2</sub>/M<sub>1</sub>&gt; at " << significant(crit["peak_average_mass"].number(), 5)
    << ". Transition: <b>" << html_escape(doc["transition"]["kind"].string()) << "</b> ("
    << html_escape(doc["transition"]["criterion"].string()) << "; largest drop "
    << significant(doc["transition"]["largest_drop"].number_or_nan(), 3) << ")" << realization_drop_clause(doc)
    << ". Errors: bootstrap over seeds, " << gp_num(doc["bootstrap_replicates"].number()) << " replicates.</p>\n";
  h << "<table>\n<tr><th>quantity</th><th>this sweep</th><th>paper</th></tr>\n";
  const auto row = [&](const std::string& name, const std::string& ours, double paper) {
    h << "<tr><td>" << name << "</td><td>" << ours << "</td><td>"
      << (std::isfinite(paper) ? significant(paper, 3) : "-") << "</td></tr>\n";
  };
  row(html_escape(symbol) + "<sub>c</sub> [" + html_escape(unit) + "]", value_with_error(crit), NAN);
  for (const char* name : {"alpha", "beta", "gamma"}) {
    row(name, value_with_error(ex[name]), ex[name]["paper"].number_or_nan());
  }
  const auto collapse_value = [&](const char* v, const char* e) {
    return with_error(col[v].number_or_nan(), col[e].number_or_nan());
  };
  row("delta (collapse)", collapse_value("delta", "delta_error"), col["paper_delta"].number_or_nan());
  row("tau (collapse)", collapse_value("tau", "tau_error"), col["paper_tau"].number_or_nan());
  h << "</table>\n";
  for (const auto& f : figures) h << "<figure>" << render_svg(f.figure) << "</figure>\n";
  s.html = h.str();
  // The numbers the section shows, copied from criticality.json.
  const double c = crit["value"].number_or_nan(), c_err = crit["error"].number_or_nan();
  struct Exp {
    std::string name;
    double value, error, paper;
  };
  std::vector<Exp> exps;
  for (const char* name : {"alpha", "beta", "gamma", "gamma_below"}) {
    exps.push_back({name, ex[name]["value"].number_or_nan(), ex[name]["error"].number_or_nan(),
                    ex[name]["paper"].number_or_nan()});
  }
  exps.push_back(
      {"delta", col["delta"].number_or_nan(), col["delta_error"].number_or_nan(), col["paper_delta"].number_or_nan()});
  exps.push_back(
      {"tau", col["tau"].number_or_nan(), col["tau_error"].number_or_nan(), col["paper_tau"].number_or_nan()});
  const std::string kind = doc["transition"]["kind"].string(), load = doc["load"].string();
  s.write_numbers = [c, c_err, exps, kind, load, unit](JsonWriter& j) {
    j.begin_object();
    j.key("load").value(load);
    j.key("critical").value(c);
    j.key("critical_error").value(c_err);
    j.key("unit").value(unit);
    j.key("transition").value(kind);
    for (const auto& e : exps) {
      j.key(e.name).begin_object();
      j.key("value").value(e.value);
      j.key("error").value(e.error);
      j.key("paper").value(e.paper);
      j.end_object();
    }
    j.end_object();
  };
  return s;
}

RealizationDropText realization_drop_text(const JsonValue& criticality) {
  const JsonValue& transition = criticality["transition"];
  if (!transition.has("realization_drop")) return {};
  const JsonValue& r = transition["realization_drop"];
  if (!(r["seeds"].number_or_nan() > 0)) return {};
  return {with_error(r["mean"].number_or_nan(), r["error"].number_or_nan()), r["seeds"].number()};
}

}  // namespace shellfrag::report
