#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "log_bin_plot.hpp"
#include "report_text.hpp"
#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {

std::optional<ReportSection> rescaled_section(const std::vector<ModelInput>& models, const FitResults& fits,
                                              double delta) {
  std::set<std::pair<std::string, double>> loads;
  for (const auto& m : models) {
    if (!m.load_kind.empty()) loads.insert({m.load_kind, m.load});
  }
  if (models.size() < 2 || loads.size() < 2) return std::nullopt;
  struct Curve {
    std::string label, load;
    double average_mass = 0;
    std::vector<LogBin> bins;
  };
  std::vector<Curve> curves;
  GnuplotFigure fig;
  fig.title = "Rescaled F(m) of the model runs";
  fig.width_px = 760;
  fig.height_px = 500;
  std::ostringstream s, plot;
  s << log_log_axes << "set xlabel 'm / M'\nset ylabel 'F(m) M^{" << num(delta, 3)
    << "}'\nset key top right font ',9'\n";
  plot << "plot ";
  // Inputs are the experiments, then the models (run_report): a fit's model is input - experiments.
  const std::size_t experiments = fits.inputs - models.size();
  for (std::size_t i = 0; i < fits.samples.size(); ++i) {
    if (fits.samples[i].role != "model") continue;
    const ModelInput& m = models.at(fits.samples[i].input - experiments);
    const EventMoments em = event_moments(m.sample.masses, m.sample.total_mass);
    if (!std::isfinite(em.average_mass) || em.average_mass <= 0) continue;
    Curve c{m.label, m.load_text, em.average_mass, fits.samples[i].table.bins};
    DataBlock b{"R" + std::to_string(i), {{}, {}}};
    for (const LogBin& bin : c.bins) {
      b.columns[0].push_back(bin.centre / c.average_mass);
      b.columns[1].push_back(bin.density * std::pow(c.average_mass, delta));
    }
    fig.data.push_back(b);
    plot << (curves.empty() ? "" : ", \\\n     ") << "$R" << i << " using 1:2 with linespoints pt 7 ps 0.5 lc rgb '"
         << sample_colour(i) << "' title "
         << gp_text(c.label + ", " + c.load + ", M = " + num(c.average_mass, 3) + " kg");
    curves.push_back(std::move(c));
  }
  if (curves.size() < 2) return std::nullopt;
  fig.script = s.str() + plot.str() + "\n";
  ReportSection section;
  section.id = "rescaled";
  section.title = "Rescaled mass distributions of the model runs";
  section.html = figure_html(render_svg(fig),
                             "F(m) of each model run (its own log bins, kg) times M<sup>&delta;</sup> against m/M, "
                             "with M = M<sub>2</sub>/M<sub>1</sub> the run's average mass without the largest "
                             "fragment and &delta; = " +
                                 num(delta, 3) +
                                 " (Wittel et al. 2005: the curves of different loads collapse on one with "
                                 "&delta; = 1.6 &plusmn; 0.03).");
  section.write_numbers = [curves, delta](JsonWriter& w) {
    w.begin_object();
    w.key("delta").value(delta);
    w.key("runs").objects(curves, [&](const Curve& c) {
      w.key("label").value(c.label);
      w.key("load").value(c.load);
      w.key("average_mass").value(c.average_mass);
      w.key("x").begin_array();
      for (const auto& b : c.bins) w.value(b.centre / c.average_mass);
      w.end_array();
      w.key("y").begin_array();
      for (const auto& b : c.bins) w.value(b.density * std::pow(c.average_mass, delta));
      w.end_array();
    });
    w.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
