#include <algorithm>
#include <cmath>
#include <sstream>

#include "log_bin_plot.hpp"
#include "report_text.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {

std::optional<ReportSection> mass_distribution_section(const FitResults& fits) {
  if (fits.samples.empty()) return std::nullopt;
  GnuplotFigure fig;
  fig.title = "F(m/M_tot) of every sample";
  fig.width_px = 860;
  fig.height_px = 560;
  std::ostringstream s, plot;
  s << log_log_axes
    << "set xlabel 'm / M_{tot}'\nset ylabel 'F(m / M_{tot})  (fragments per unit m/M_{tot}, per fragment)'\n"
    << "set key top right font ',9' spacing 1.1\nset bars small\n";
  plot << "plot ";
  for (std::size_t i = 0; i < fits.samples.size(); ++i) {
    const SampleFit& f = fits.samples[i];
    const std::string c = sample_colour(i);
    const double M = f.event_mass;
    const std::string id = std::to_string(i);
    // Resolution limit: everything below it is not resolved (dust cut-off or one node).
    if (f.resolution_limit > 0) {
      s << "set object " << i + 1 << " rect from graph 0, graph 0 to first " << shortest_decimal(f.resolution_limit / M)
        << ", graph 1 behind fc rgb '" << c << "' fs transparent solid 0.10 noborder\n";
    }
    // Fit range of the ML line: from xmin up.
    s << "set arrow " << i + 1 << " from first " << shortest_decimal(f.table.mle.xmin / M) << ", graph 0 to first "
      << shortest_decimal(f.table.mle.xmin / M) << ", graph 1 nohead lc rgb '" << c << "' dt 2 lw 1\n";
    fig.data.push_back(error_bar_block("B" + id, f.bins));
    // ML: F(x) = (n_tail / n) (tau - 1) / x_min (x / x_min)^-tau, x from xmin to the largest mass.
    const double largest = f.bins.empty() ? f.table.mle.xmin / M : f.bins.back().upper;
    const double x0 = f.table.mle.xmin / M;
    DataBlock ml{"M" + id, {{}, {}}};
    for (const double x : {x0, std::max(largest, x0 * 1.01)}) {
      ml.columns[0].push_back(x);
      ml.columns[1].push_back(static_cast<double>(f.table.mle.n_tail) / static_cast<double>(f.n) *
                              (f.table.mle.tau - 1) / x0 * std::pow(x / x0, -f.table.mle.tau));
    }
    fig.data.push_back(ml);
    const std::string label = f.label + " (" + f.role + ")";
    // Experiments filled circles, models open squares, so that coinciding curves stay visible.
    const bool experiment = f.role == "experiment";
    plot << (i ? ", \\\n     " : "") << "$B" << id << " using 1:2:3:4 with yerrorbars pt " << (experiment ? 7 : 4)
         << " ps " << (experiment ? "0.6" : "0.9") << " lc rgb '" << c << "' title " << gp_text(label)
         << ", \\\n     $M" << id << " using 1:2 with lines lw 2 lc rgb '" << c << "' title "
         << gp_text("  ML τ = " + num(f.table.mle.tau, 3) + " ± " + num(f.table.mle.tau_err, 2));
    if (f.table.ls) {
      // LS: log10 F_m = intercept - tau log10 m in the sample's unit; F_x(x) = M F_m(x M).
      DataBlock ls{"S" + id, {{}, {}}};
      for (const double edge : {f.table.ls->lower_edge, f.table.ls->upper_edge}) {
        ls.columns[0].push_back(edge / M);
        ls.columns[1].push_back(M * std::pow(10.0, f.table.ls->intercept) * std::pow(edge, -f.table.ls->tau));
      }
      fig.data.push_back(ls);
      plot << ", \\\n     $S" << id << " using 1:2 with lines lw 1.5 dt 3 lc rgb '" << c << "' title "
           << gp_text("  LS τ = " + num(f.table.ls->tau, 3) + " ± " + num(f.table.ls->tau_err, 2));
    }
  }
  // The experiments' points once more on top (models drawn later would hide coinciding points).
  for (std::size_t i = 0; i < fits.samples.size(); ++i) {
    if (fits.samples[i].role != "experiment") continue;
    plot << ", \\\n     $B" << i << " using 1:2:3:4 with yerrorbars pt 7 ps 0.6 lc rgb '" << sample_colour(i)
         << "' notitle";
  }
  fig.script = s.str() + plot.str() + "\n";
  std::ostringstream html;
  html << figure_html(
      render_svg(fig),
      "F(m) of every sample on log bins common to all (" + num(fits.options.bins_per_decade, 3) +
          " per decade), masses divided by the mass of one shell M<sub>tot</sub> (an experiment's total over its "
          "images: one image per egg) so that pixel and kilogram samples share the axes; error bars: Poisson, "
          "&radic;count / (n width). Solid lines: maximum-likelihood "
          "power law above x<sub>min</sub> (dashed vertical line, the start of the fit range); dotted: least-squares "
          "line through the sample's own log bins over the bins it used. Shaded (sample's colour): below the "
          "resolution limit, the dust cut-off of a scan or one node's mass of a run.");
  ReportSection section{"mass-distribution", "Fragment mass distributions F(m)", html.str(), nullptr};
  const FitResults copy = fits;
  section.write_numbers = [copy](JsonWriter& w) {
    w.begin_object();
    w.key("bins_per_decade").value(copy.options.bins_per_decade);
    w.key("common_lower_edge").value(copy.common_lower);
    w.key("samples").objects(copy.samples, [&](const SampleFit& f) {
      w.key("label").value(f.label);
      w.key("role").value(f.role);
      w.key("total_mass").value(f.total_mass);
      w.key("events").value(f.events);
      w.key("event_mass").value(f.event_mass);
      w.key("unit").value(f.unit);
      w.key("resolution_limit_fraction").value(f.resolution_limit / f.event_mass);
      w.key("xmin_fraction").value(f.table.mle.xmin / f.event_mass);
      w.key("bins").objects(f.bins, [&](const LogBin& b) {
        w.key("lower").value(b.lower);
        w.key("upper").value(b.upper);
        w.key("centre").value(b.centre);
        w.key("count").value(b.count);
        w.key("density").value(b.density);
        w.key("error").value(b.error);
      });
    });
    w.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
