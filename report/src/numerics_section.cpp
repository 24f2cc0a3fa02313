#include "shellfrag/report/numerics_section.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "shellfrag/core/number_text.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

// The observables drawn, in this order, each with its point type and legend text.
struct Drawn {
  const char* observable;
  int point_type;
  const char* label;
};
constexpr Drawn kDrawn[] = {
    {"position", 7, "positions at t_a"},
    {"energy", 5, "energy residual, intact phase"},
    {"energy_fracture", 9, "energy residual, whole run"},
    {"broken_curve", 11, "broken springs B(t)"},
    {"largest_fraction", 13, "Mmax/Mtot"},
};

std::string block_name(const std::string& integrator, const std::string& observable) {
  std::string name = integrator + "_" + observable;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

std::string num(double x, int digits = 3) { return std::isfinite(x) ? significant(x, digits) : "&ndash;"; }

}  // namespace

std::optional<GnuplotFigure> work_precision_figure(const sim::WorkPrecisionStudy& study) {
  GnuplotFigure fig;
  fig.title = "Work-precision, " + study.scene_name;
  fig.width_px = 760;
  fig.height_px = 500;
  // integrator -> observable -> (wall, error) of the completed levels; the noise floors.
  std::map<std::string, std::map<std::string, std::vector<std::pair<double, double>>>> curves;
  std::map<std::string, double> floors;
  double wall_min = INFINITY, wall_max = 0.0;
  for (const sim::LadderPoint& p : study.ladder) {
    const double error = p.error, wall = p.wall_seconds;
    const std::string& observable = p.observable;
    const double floor = p.noise_floor;
    if (std::isfinite(floor) && floor > 0.0) floors[observable] = std::max(floors[observable], floor);
    if (p.status != "completed" || !(error > 0.0) || !(wall > 0.0)) continue;
    curves[p.integrator][observable].emplace_back(wall, error);
    wall_min = std::min(wall_min, wall);
    wall_max = std::max(wall_max, wall);
  }
  std::ostringstream plot;
  int line_type = 0;
  for (auto& [integrator, by_observable] : curves) {
    ++line_type;
    for (const Drawn& d : kDrawn) {
      auto it = by_observable.find(d.observable);
      if (it == by_observable.end() || it->second.empty()) continue;
      std::sort(it->second.begin(), it->second.end());
      DataBlock block{block_name(integrator, d.observable), {{}, {}}};
      for (const auto& [wall, error] : it->second) {
        block.columns[0].push_back(wall);
        block.columns[1].push_back(error);
      }
      plot << (plot.tellp() > 0 ? ", \\\n     " : "plot ") << '$' << block.name << " using 1:2 with linespoints lt "
           << line_type << " pt " << d.point_type << " title '" << integrator << ": " << d.label << "'";
      fig.data.push_back(std::move(block));
    }
  }
  if (fig.data.empty()) return std::nullopt;
  for (const Drawn& d : kDrawn) {  // the seed spread: a floor no smaller step can beat
    const auto f = floors.find(d.observable);
    if (f == floors.end()) continue;
    DataBlock block{std::string("floor_") + d.observable, {{wall_min, wall_max}, {f->second, f->second}}};
    plot << ", \\\n     $" << block.name
         << " using 1:2 with lines dt 2 lc rgb '#777777' title 'seed spread: " << d.label << "'";
    fig.data.push_back(std::move(block));
  }
  fig.script =
      "set logscale xy\n"
      "set xlabel 'wall time of the time loop per run [s]'\n"
      "set ylabel 'error (relative; Mmax/Mtot and B(t)/springs absolute)'\n"
      "set format y '10^{%L}'\n"
      "set key outside below maxrows 6 font ',9'\n"
      "set grid\n" +
      plot.str() + "\n";
  return fig;
}

ReportSection numerics_section(const sim::NumericsRecord& numerics) {
  ReportSection section;
  section.id = "numerics";
  section.title = "Numerics: error against run time, stability";
  std::ostringstream html;
  html << "<p>Work-precision study (<code>" << html_escape(numerics.command)
       << "</code>): every integrator over a ladder dt<sub>0</sub> 2<sup>-k</sup>, errors against a reference at "
          "a much smaller step; after fracture, the spread over seeds (meshes) is the noise floor.</p>\n";
  for (const sim::NumericsScene& scene : numerics.scenes) {
    const sim::WorkPrecisionStudy& s = scene.study;
    html << "<h3>" << html_escape(s.scene_name) << "</h3>\n<p>" << num(static_cast<double>(s.nodes), 6) << " nodes; "
         << "omega<sub>max</sub> = " << num(s.omega_power, 4) << " rad/s (power iteration), Gershgorin bound "
         << num(s.omega_gershgorin, 4) << " rad/s; dt<sub>0</sub> = " << num(s.dt0, 4)
         << " s; positions compared at t<sub>a</sub> = " << num(s.position_time, 4) << " s.</p>\n";
    if (const auto fig = work_precision_figure(s)) html << render_svg(*fig) << '\n';
    if (!s.orders.empty()) {
      html << "<table class=\"numbers\"><caption>Measured convergence orders (slope of ln error against ln dt)"
              "</caption>\n<tr><th>integrator</th><th>observable</th><th>order</th><th>levels used</th></tr>\n";
      for (const sim::ConvergenceOrder& o : s.orders) {
        html << "<tr><td>" << html_escape(o.integrator) << "</td><td>" << html_escape(o.observable) << "</td><td>"
             << (o.at_floor ? std::string("at floor") : num(o.order)) << "</td><td>"
             << num(static_cast<double>(o.points), 3) << "</td></tr>\n";
      }
      html << "</table>\n";
    }
    html << "<table class=\"numbers\"><caption>Stability: observed blow-up step against omega<sub>max</sub>"
            "</caption>\n<tr><th>integrator</th><th>(omega dt)<sub>max</sub> theory</th><th>accepted dt [s]</th>"
            "<th>blow-up dt [s]</th><th>omega<sub>max</sub> dt there</th><th>Gershgorin omega dt there</th>"
            "<th>run at auto dt</th><th>energy residual</th><th>broken</th></tr>\n";
    for (const sim::StabilityRow& r : s.stability) {
      html << "<tr><td>" << html_escape(r.integrator) << "</td><td>" << num(r.theory_omega_dt, 4) << "</td><td>"
           << num(r.accepted_dt) << "</td><td>" << num(r.blowup_dt) << "</td><td>" << num(r.blowup_omega_dt, 4)
           << "</td><td>" << num(s.omega_gershgorin * r.blowup_dt, 4) << "</td><td>" << html_escape(r.auto_status)
           << "</td><td>" << num(r.auto_energy_error) << "</td><td>" << num(r.auto_broken_fraction) << "</td></tr>\n";
    }
    html << "</table>\n";
  }
  section.html = html.str();
  // The numbers shown: per scene its study as numerics.json holds it (the record's writer).
  section.write_numbers = [numerics](JsonWriter& j) {
    j.begin_object();
    j.key("command").value(numerics.command);
    j.key("scenes").begin_array();
    for (const sim::NumericsScene& scene : numerics.scenes) sim::write_study_json(j, scene.study);
    j.end_array();
    j.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
