#include "shellfrag/report/match_section.hpp"

#include <cmath>
#include <sstream>

#include "log_bin_plot.hpp"
#include "report_text.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/match/load_match.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/html.hpp"
#include "shellfrag/sweep/sweep_spec.hpp"

namespace shellfrag::report {
namespace {

std::string symbol_of(const match::MatchRecord& r) { return std::string(match::load_symbol(r.parameter)); }

std::string objective_figure(const match::MatchRecord& r) {
  GnuplotFigure fig;
  fig.title = "Objective " + r.objective + " against the load";
  DataBlock points{"P", {{}, {}, {}, {}}};
  for (const auto& e : r.evaluations) {
    points.columns[0].push_back(e.load);
    points.columns[1].push_back(e.value.misfit);
    points.columns[2].push_back(std::max(e.value.misfit - e.value.error, 0.0));
    points.columns[3].push_back(e.value.misfit + e.value.error);
  }
  fig.data.push_back(points);
  std::ostringstream s;
  s << "set logscale x\nset grid lc rgb '#dddddd'\nset key top left\n"
    << "set xlabel " << gp_text(symbol_of(r) + " [" + r.unit + "]") << "\nset ylabel "
    << gp_text(r.objective + " misfit (experiment against model)") << "\n"
    << "set object 1 rect from first " << shortest_decimal(r.matched.low) << ", graph 0 to first "
    << shortest_decimal(r.matched.high) << ", graph 1 behind fc rgb '#1f77b4' fs transparent solid 0.15 noborder\n"
    << "set arrow 1 from first " << shortest_decimal(r.matched.value) << ", graph 0 to first "
    << shortest_decimal(r.matched.value) << ", graph 1 nohead lc rgb '#1f77b4' lw 2\n"
    << "plot $P using 1:2:3:4 with yerrorbars pt 7 ps 0.7 lc rgb '#d62728' title "
    << gp_text("misfit +- standard error (" + std::to_string(r.seeds) + " seeds per load)")
    << ", $P using 1:2 with lines lc rgb '#d62728' notitle\n";
  fig.script = s.str();
  return render_svg(fig);
}

std::string distributions_figure(const match::MatchRecord& r, const match::MatchedDistributions& d,
                                 double bins_per_decade) {
  GnuplotFigure fig;
  fig.title = "F(m/M_shell) of the experiment and of the matched model";
  LogBinOptions bins;
  bins.bins_per_decade = bins_per_decade;
  bins.lower = r.cut;
  std::ostringstream s, plot;
  s << log_log_axes << "set xlabel 'm / M_{shell}'\nset ylabel 'F(m / M_{shell})'\nset key top right\nset bars small\n";
  plot << "plot ";
  const double best = r.evaluations[r.matched.best].load;
  int k = 0;
  for (const auto& [name, sample, colour, point] :
       {std::tuple{std::string("experiment"), &d.experiment, std::string("#1f77b4"), 7},
        std::tuple{"model at " + symbol_of(r) + " = " + significant(best, 4) + " " + r.unit, &d.model,
                   std::string("#d62728"), 4}}) {
    fig.data.push_back(error_bar_block("B" + std::to_string(k), log_binned_density(*sample, bins)));
    plot << (k ? ", \\\n     " : "") << "$B" << k << " using 1:2:3:4 with yerrorbars pt " << point << " ps 0.7 lc rgb '"
         << colour << "' title " << gp_text(name);
    ++k;
  }
  fig.script = s.str() + plot.str() + "\n";
  return render_svg(fig);
}

}  // namespace

ReportSection match_section(const match::MatchRecord& r, double bins_per_decade) {
  const match::MatchedDistributions d = match::matched_distributions(r);
  const std::string symbol = symbol_of(r);
  const auto& best = r.evaluations[r.matched.best];
  const bool identifiable = r.matched.low_bounded && r.matched.high_bounded;
  std::ostringstream html;
  html << "<p>The load of the model that matches the experiment <code>" << html_escape(r.experiment.string())
       << "</code> (" << r.experiment_shells << " shell(s), loading " << html_escape(r.experiment_loading)
       << "): <strong>" << symbol << " = " << num(r.matched.value) << " " << r.unit << "</strong>, interval ["
       << num(r.matched.low) << ", " << num(r.matched.high) << "] " << r.unit << " (objective <code>"
       << html_escape(r.objective) << "</code>, the loads within " << num(r.sigmas, 3)
       << " standard errors of the best; " << r.seeds << " seeds per load, " << r.runs << " runs). "
       << (identifiable ? "" : "<strong>Not identifiable</strong> beyond the searched range on the open side(s). ")
       << "Both sides as fractions of their own shell above the common cut-off " << num(r.cut, 3) << ".</p>\n";
  html << figure_html(objective_figure(r),
                      "The objective at every evaluated load (points: misfit &plusmn; its "
                      "standard error from the shell-to-shell spread); line: the matched value, "
                      "shaded: its interval.");
  html << figure_html(distributions_figure(r, d, bins_per_decade),
                      "F(m/M<sub>shell</sub>) above the cut-off, pooled over the experiment's shells and over the "
                      "runs at the best evaluated load (" +
                          num(best.load) + " " + r.unit + "); two-sample KS D = " + num(d.ks, 3) +
                          ", p = " + num(d.ks_p, 3) + " (" + std::to_string(d.experiment.size()) + " and " +
                          std::to_string(d.model.size()) +
                          " fragments; asymptotic p, and the fragments of one shell are not independent: a guide). "
                          "The best evaluated load is not the matched value: a run at the matched value itself, given "
                          "to the report with --model, is compared in the sections above.");
  html << "<table>\n<tr><th>" << symbol << " [" << r.unit << "]</th><th>round</th><th>model fragments &gt; cut</th><th>"
       << html_escape(r.objective) << " misfit</th><th>model</th><th>experiment</th></tr>\n";
  for (const auto& e : r.evaluations) {
    html << "<tr" << (&e == &best ? " class=\"best\"" : "") << "><td>" << num(e.load) << "</td><td>" << e.round
         << "</td><td>" << e.model_fragments << "</td><td>" << with_error(e.value.misfit, e.value.error, 3)
         << "</td><td>" << num(e.value.model) << "</td><td>" << num(e.value.experiment) << "</td></tr>\n";
  }
  html << "</table>\n";
  ReportSection section{"match", "Matched simulations", html.str(), nullptr};
  const match::MatchRecord copy = r;
  const double ks = d.ks, ks_p = d.ks_p;
  section.write_numbers = [copy, ks, ks_p](JsonWriter& w) {
    w.begin_object();
    w.key("parameter").value(sweep::parameter_name(copy.parameter));
    w.key("unit").value(copy.unit);
    w.key("value").value(copy.matched.value);
    w.key("low").value(copy.matched.low);
    w.key("high").value(copy.matched.high);
    w.key("identifiable").value(copy.matched.low_bounded && copy.matched.high_bounded);
    w.key("objective").value(copy.objective);
    w.key("best_evaluated").value(copy.evaluations[copy.matched.best].load);
    w.key("ks").value(ks);
    w.key("ks_p").value(ks_p);
    w.key("match_file").value(copy.file.string());
    w.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
