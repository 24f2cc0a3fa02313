#include "shellfrag/report/criticality_section.hpp"

#include <cmath>
#include <sstream>

#include "report_text.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

// "; each realization's own Mmax/Mtot drops by 0.92 ± 0.03 within that step (mean over 4 seeds)".
std::string realization_drop_clause(const sweep::CriticalityRecord& r) {
  const RealizationDropText drop = realization_drop_text(r);
  if (drop.value.empty()) return "";
  return "; each realization's own M<sub>max</sub>/M<sub>tot</sub> drops by " + drop.value +
         " within that step (mean over " + shortest_decimal(drop.seeds) + " seeds)";
}

using Column = std::vector<double>;

struct Controls {
  Column x, largest, largest_err, second, second_err, mass, mass_err, fragments, fragments_err;
};

Controls columns_of(const std::vector<ControlAverage>& averages) {
  Controls c;
  for (const auto& p : averages) {
    c.x.push_back(p.control);
    c.largest.push_back(p.largest_fraction.mean);
    c.largest_err.push_back(p.largest_fraction.error);
    c.second.push_back(p.second_fraction.mean);
    c.second_err.push_back(p.second_fraction.error);
    c.mass.push_back(p.average_mass.mean);
    c.mass_err.push_back(p.average_mass.error);
    c.fragments.push_back(p.fragments.mean);
    c.fragments_err.push_back(p.fragments.error);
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
                       const LineFit& line, bool above) {
  DataBlock b{name, {{}, {}, {}, {}}};
  if (line.points < 1) return b;
  const double lo = line.x_low, hi = line.x_high;
  const double a = line.intercept, slope = line.slope;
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

bool fitted(const LineFit& line) { return std::isfinite(line.intercept) && std::isfinite(line.slope); }

}  // namespace

std::vector<NamedFigure> criticality_figures(const sweep::CriticalityRecord& r) {
  const sweep::CriticalityAnalysis& a = r.analysis;
  {
    const Controls c = columns_of(a.averages);
    const std::string symbol(r.control()), unit(r.unit());
    // Log grids span decades: a log x axis when the values do (and are positive).
    const bool log_x = !c.x.empty() && c.x.front() > 0 && c.x.back() >= 5 * c.x.front();
    const std::string xlabel = "set xlabel " + quoted(symbol + " [" + unit + "]") + "\n" +
                               (log_x ? "set logscale x\n" : "") + "set format y '10^{%L}'\n";
    const double xc = a.fit.critical;
    const std::string crit = std::isfinite(xc) ? "set arrow from " + gp_num(xc) + ", graph 0 to " + gp_num(xc) +
                                                     ", graph 1 nohead dashtype 2 lc rgb 'gray40'\n"
                                               : "";
    const std::string where = " (N = " + gp_num(static_cast<double>(r.nodes)) + ", " + std::string(r.load()) + ")";
    std::vector<NamedFigure> out;

    NamedFigure order{"order-parameter", {}};
    order.figure.title = "Largest and second largest fragment" + where;
    order.figure.data.push_back({"C", {c.x, c.largest, c.largest_err, c.second, c.second_err}});
    order.figure.script = xlabel + crit +
                          "set ylabel 'fraction of M_{tot}'\nset logscale y\nset key bottom left\n"
                          "plot $C using 1:2:3 with yerrorlines pt 7 title '<M_{max}/M_{tot}>', "
                          "$C using 1:4:5 with yerrorlines pt 5 title '<M_{2nd}/M_{tot}>'";
    out.push_back(std::move(order));

    // One mean with its error bars against the control value, on a log y axis.
    const auto against_control = [&](const std::string& stem, const std::string& title, const Column& y,
                                     const Column& err, const std::string& ylabel, const std::string& legend) {
      NamedFigure f{stem, {}};
      f.figure.title = title + where;
      f.figure.data.push_back({"C", {c.x, y, err}});
      f.figure.script = xlabel + crit + "set ylabel '" + ylabel + "'\nset logscale y\n" +
                        "plot $C using 1:2:3 with yerrorlines pt 7 title '" + legend + "'";
      out.push_back(std::move(f));
    };
    against_control("average-mass", "Average fragment mass", c.mass, c.mass_err, "<M_2/M_1>/M_{tot}", "average mass");
    against_control("fragments", "Number of fragments", c.fragments, c.fragments_err, "fragments per event",
                    "mean fragment count");

    const auto loglog = [&](const std::string& stem, const std::string& title, const Column& y, const Column& err,
                            const LineFit& above, const LineFit& below, const std::string& ylabel,
                            const std::string& above_name, const std::string& below_name) {
      NamedFigure f{stem, {}};
      f.figure.title = title + where;
      f.figure.data.push_back(branch_block("A", c.x, y, err, xc, above, true));
      f.figure.data.push_back(branch_block("B", c.x, y, err, xc, below, false));
      std::string plot =
          "plot $A using 1:2:3 with yerrorbars pt 7 lc rgb 'dark-red' title " + quoted(symbol + " > " + symbol + "_c");
      if (fitted(above)) {
        plot += ", $A using 1:4 with lines lc rgb 'dark-red' title " + quoted(above_name);
      }
      if (!f.figure.data[1].columns[0].empty()) {
        plot +=
            ", $B using 1:2:3 with yerrorbars pt 5 lc rgb 'dark-blue' title " + quoted(symbol + " < " + symbol + "_c");
        if (fitted(below)) {
          plot += ", $B using 1:4 with lines lc rgb 'dark-blue' title " + quoted(below_name);
        }
      }
      if (f.figure.data[1].columns[0].empty()) f.figure.data.pop_back();
      f.figure.script = "set logscale xy\nset format xy '10^{%L}'\nset xlabel " +
                        quoted("|" + symbol + " - " + symbol + "_c| [" + unit + "]") + "\nset ylabel " +
                        quoted(ylabel) + "\nset key bottom left\n" + plot;
      out.push_back(std::move(f));
    };
    loglog("largest-loglog", "Largest fragment against the distance to the critical point", c.largest, c.largest_err,
           a.fit.largest_above, a.fit.largest_below, "<M_{max}/M_{tot}>", "alpha = " + significant(a.fit.alpha, 3),
           "beta = " + significant(a.fit.beta, 3));
    loglog("mass-loglog", "Average mass against the distance to the critical point", c.mass, c.mass_err,
           a.fit.mass_above, a.fit.mass_below, "<M_2/M_1>/M_{tot}", "gamma = " + significant(a.fit.gamma, 3),
           "gamma below = " + significant(a.fit.gamma_below, 3));

    NamedFigure scan{"straightness", {}};
    scan.figure.title = "Straightness of the log-log line against the trial critical point" + where;
    scan.figure.data.push_back({"S", {a.fit.scan_c, a.fit.scan_ssr}});
    scan.figure.script = "set xlabel " + quoted("trial " + symbol + "_c [" + unit + "]") + "\n" + crit +
                         "set ylabel 'residual sum of squares [decades^2]'\nset logscale y\n"
                         "plot $S using 1:2 with lines lw 2 title 'log-log line residual'";
    out.push_back(std::move(scan));

    const double delta = a.collapse.delta;
    NamedFigure collapse{"collapse", {}};
    collapse.figure.title = "Data collapse of F(m) above the critical point" + where;
    std::string plot;
    int k = 0;
    for (const auto& curve : a.collapse.curves) {
      const double m = curve.average_mass;
      Column u, g;
      for (std::size_t i = 0; i < curve.u.size() && i < curve.density.size(); ++i) {
        u.push_back(curve.u[i]);
        g.push_back(curve.density[i] * std::pow(m, std::isfinite(delta) ? delta : 0.0));
      }
      if (u.empty()) continue;
      const std::string name = "K" + std::to_string(k++);
      collapse.figure.data.push_back({name, {u, g}});
      plot += std::string(plot.empty() ? "plot " : ", ") + "$" + name +
              " using 1:2 with linespoints pt 7 ps 0.6 title " + quoted(symbol + " = " + significant(curve.control, 4));
    }
    if (!plot.empty()) {
      collapse.figure.script = "set logscale xy\nset format xy '10^{%L}'\nset xlabel 'm/M'\nset ylabel " +
                               quoted("F(m) M^{" + significant(delta, 3) + "}") + "\nset key outside right\n" + plot;
      collapse.figure.width_px = 820;
      out.push_back(std::move(collapse));
    }
    return out;
  }
}

ReportSection criticality_section(const sweep::CriticalityRecord& r) {
  const auto figures = criticality_figures(r);
  const sweep::CriticalityAnalysis& a = r.analysis;
  ReportSection s;
  s.id = "criticality";
  s.title = "Fragmentation transition and critical exponents";
  const std::string symbol(r.control()), unit(r.unit());
  const std::string critical = with_error(a.fit.critical, a.critical_error);
  std::ostringstream h;
  h << "<p>" << html_escape(std::string(r.load())) << " sweep of " << html_escape(r.folder)
    << ": N = " << gp_num(static_cast<double>(r.nodes)) << " nodes, " << gp_num(static_cast<double>(r.run_files))
    << " runs over " << a.averages.size() << " values of " << html_escape(symbol)
    << ". Critical point by the paper's method "
    << "(the straightest log-log line of &lt;M<sub>max</sub>/M<sub>tot</sub>&gt;): " << html_escape(symbol)
    << "<sub>c</sub> = " << critical << " " << html_escape(unit) << " (scanned between "
    << significant(a.fit.bracket_low, 5) << " and " << significant(a.fit.bracket_high, 5) << " " << html_escape(unit)
    << (a.fit.at_bracket_edge ? "; the best value lies at the edge of that range: not bracketed" : "")
    << "); peak of &lt;M<sub>2nd</sub>/M<sub>tot</sub>&gt; at " << significant(a.fit.peak_second, 5)
    << ", of &lt;M<sub>2</sub>/M<sub>1</sub>&gt; at " << significant(a.fit.peak_average_mass, 5) << ". Transition: <b>"
    << html_escape(std::string(transition_name(a.fit.transition))) << "</b> (" << html_escape(r.criterion)
    << "; largest drop " << significant(a.fit.largest_drop, 3) << ")" << realization_drop_clause(r)
    << ". Errors: bootstrap over seeds, " << gp_num(static_cast<double>(r.bootstrap_replicates))
    << " replicates.</p>\n";
  h << "<table>\n<tr><th>quantity</th><th>this sweep</th><th>paper</th></tr>\n";
  const auto row = [&](const std::string& name, const std::string& ours, double paper) {
    h << "<tr><td>" << name << "</td><td>" << ours << "</td><td>"
      << (std::isfinite(paper) ? significant(paper, 3) : "-") << "</td></tr>\n";
  };
  // The exponents as the section shows and stores them: value, bootstrap error, the paper's.
  struct Exp {
    std::string name;
    double value, error, paper;
  };
  const auto paper = [&](const char* name) { return sweep::paper_exponent(name, r.loading); };
  const std::vector<Exp> exps{{"alpha", a.fit.alpha, a.bootstrap.alpha.sd, paper("alpha")},
                              {"beta", a.fit.beta, a.bootstrap.beta.sd, paper("beta")},
                              {"gamma", a.fit.gamma, a.bootstrap.gamma.sd, paper("gamma")},
                              {"gamma_below", a.fit.gamma_below, a.bootstrap.gamma_below.sd, NAN},
                              {"delta", a.collapse.delta, a.collapse_bootstrap.delta_sd, paper("delta")},
                              {"tau", a.collapse.tau, a.collapse_bootstrap.tau_sd, paper("tau")}};
  row(html_escape(symbol) + "<sub>c</sub> [" + html_escape(unit) + "]", critical, NAN);
  for (std::size_t k = 0; k < 3; ++k) row(exps[k].name, with_error(exps[k].value, exps[k].error), exps[k].paper);
  row("delta (collapse)", with_error(exps[4].value, exps[4].error), exps[4].paper);
  row("tau (collapse)", with_error(exps[5].value, exps[5].error), exps[5].paper);
  h << "</table>\n";
  for (const auto& f : figures) h << "<figure>" << render_svg(f.figure) << "</figure>\n";
  s.html = h.str();
  const double c = a.fit.critical, c_err = a.critical_error;
  const std::string kind(transition_name(a.fit.transition)), load(r.load());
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

RealizationDropText realization_drop_text(const sweep::CriticalityRecord& r) {
  const MeanWithError& drop = r.analysis.jumps.drop;
  if (drop.count == 0) return {};
  return {with_error(drop.mean, drop.error), static_cast<double>(drop.count)};
}

}  // namespace shellfrag::report
