#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "report_text.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

// Energies against dv = (V - V0) / V0 (the paper's Fig. 4), with the elastic energy of a
// uniform expansion, E_el = C [(dv + 1)^(1/3) - 1]^2, for reference.
std::string energy_figure(const ModelInput& m) {
  GnuplotFigure fig;
  fig.title = "Energies against relative volume change, " + m.label;
  fig.width_px = 640;
  fig.height_px = 420;
  DataBlock e{"E", {m.dv.value, {}, {}, {}, {}, {}, {}, {}, {}}};
  const std::size_t n = m.dv.value.size();
  const auto at = [n](const Series& s, std::size_t i) { return s.value.size() == n ? s.value[i] : NAN; };
  for (std::size_t i = 0; i < n; ++i) {
    e.columns[1].push_back(at(m.kinetic, i));
    e.columns[2].push_back(at(m.elastic, i));
    e.columns[3].push_back(at(m.dissipated, i));
    e.columns[4].push_back(at(m.broken_energy, i));
    e.columns[5].push_back(at(m.pressure_work, i));
    e.columns[6].push_back(at(m.bending, i));
    e.columns[7].push_back(at(m.angular, i));
    e.columns[8].push_back(at(m.plate, i));
  }
  fig.data.push_back(e);
  // The uniform-expansion curve describes the intact shell: drawn up to twice the dv at which
  // the elastic energy peaks (where breaking takes over).
  double dv_max = n ? *std::max_element(m.dv.value.begin(), m.dv.value.end()) : 1;
  if (m.elastic.value.size() == n && n > 0) {
    const auto peak = std::max_element(m.elastic.value.begin(), m.elastic.value.end()) - m.elastic.value.begin();
    dv_max = std::min(dv_max, 2 * m.dv.value[static_cast<std::size_t>(peak)]);
  }
  DataBlock c{"C", {{}, {}}};
  for (int k = 0; k <= 100; ++k) {
    const double dv = std::max(dv_max, 1e-6) * k / 100.0;
    c.columns[0].push_back(dv);
    c.columns[1].push_back(m.affine_c * std::pow(std::cbrt(dv + 1) - 1, 2));
  }
  fig.data.push_back(c);
  std::ostringstream s;
  s << "set grid lc rgb '#dddddd'\nset xlabel 'relative volume change dv = (V - V_0)/V_0'\nset ylabel 'energy [J]'\n"
    << "set key top left font ',9'\nset logscale y\nset yrange [1e-3:*]\n"
    << "plot $E using 1:2 with lines lw 2 lc rgb '#d62728' title 'kinetic', \\\n"
    << "     $E using 1:3 with lines lw 2 lc rgb '#1f77b4' title 'elastic', \\\n"
    << "     $E using 1:4 with lines lw 1.5 lc rgb '#2ca02c' title 'dissipated (dashpots)', \\\n"
    << "     $E using 1:5 with lines lw 1.5 lc rgb '#9467bd' title 'lost with broken springs"
    << (m.bending.empty() && m.angular.empty() ? "'" : " (and hinges, corners)'");
  if (m.load_kind == "pressure")
    s << ", \\\n     $E using 1:6 with lines lw 1.5 lc rgb '#ff7f0e' title 'work of the pressure'";
  // The optional terms' stored energy, drawn only for a scene that has them, so that the curves
  // add up to the balance for every scene.
  if (!m.bending.empty()) s << ", \\\n     $E using 1:7 with lines lw 1.5 lc rgb '#8c564b' title 'bending hinges'";
  if (!m.angular.empty()) s << ", \\\n     $E using 1:8 with lines lw 1.5 lc rgb '#e377c2' title 'angular springs'";
  if (!m.plate.empty()) s << ", \\\n     $E using 1:9 with lines lw 1.5 lc rgb '#7f7f7f' title 'plate contact'";
  s << ", \\\n     $C using 1:2 with lines dt 2 lc rgb '#555555' title "
    << "'C[(dv+1)^{1/3} - 1]^2, C = " << num(m.affine_c, 3) << " J'\n";  // enhanced text: superscripts
  fig.script = s.str();
  return render_svg(fig);
}

// Cumulative broken springs against time, from the break records (one per break).
std::string breaks_figure(const ModelInput& m) {
  GnuplotFigure fig;
  fig.title = "Broken springs against time, " + m.label;
  fig.width_px = 640;
  fig.height_px = 420;
  DataBlock b{"K", {{0.0}, {0.0}}};
  const std::size_t n = m.break_time.size();
  const std::size_t step = std::max<std::size_t>(1, n / 1500);  // at most ~1500 points
  for (std::size_t i = 0; i < n; i += step) {
    b.columns[0].push_back(m.break_time[i] * 1e3);
    b.columns[1].push_back(static_cast<double>(i + 1));
  }
  if (n > 0) {
    b.columns[0].push_back(m.break_time.back() * 1e3);
    b.columns[1].push_back(static_cast<double>(n));
  }
  fig.data.push_back(b);
  std::ostringstream s;
  s << "set grid lc rgb '#dddddd'\nset xlabel 'time [ms]'\nset ylabel 'broken springs'\nset key bottom right font "
       "',9'\n";
  if (m.springs > 0)
    s << "set y2label 'fraction of the " << m.springs << " springs'\nset y2range [0:"
      << shortest_decimal(static_cast<double>(std::max<std::size_t>(n, 1)) / static_cast<double>(m.springs) * 1.05)
      << "]\nset yrange [0:" << shortest_decimal(static_cast<double>(std::max<std::size_t>(n, 1)) * 1.05)
      << "]\nset y2tics\n";
  s << "plot $K using 1:2 with steps lw 2 lc rgb '#1f77b4' title " << gp_text(std::to_string(n) + " breaks") << "\n";
  fig.script = s.str();
  return render_svg(fig);
}

// Colour of fragment f on the crack map: hues by the golden ratio (neighbours differ), single
// nodes light grey.
std::int64_t fragment_rgb(std::int64_t f, bool single) {
  if (single) return 0xd0d0d0;
  const double h = std::fmod(static_cast<double>(f) * 0.6180339887498949, 1.0) * 6.0;
  const double v = f % 2 == 0 ? 0.85 : 0.65, sat = 0.8;
  const double c = v * sat, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), base = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0:
      r = c;
      g = x;
      break;
    case 1:
      r = x;
      g = c;
      break;
    case 2:
      g = c;
      b = x;
      break;
    case 3:
      g = x;
      b = c;
      break;
    case 4:
      r = x;
      b = c;
      break;
    default:
      r = c;
      b = x;
      break;
  }
  const auto byte = [&](double u) { return static_cast<std::int64_t>(std::lround((u + base) * 255)); };
  return byte(r) << 16 | byte(g) << 8 | byte(b);
}

// Nodes at their initial positions, coloured by fragment: each hemisphere in Lambert's
// azimuthal equal-area projection about its pole (radius sqrt 2 at the equator), seen from
// outside, side by side.
std::string crack_map_figure(const ModelInput& m, std::size_t& multi_node_fragments) {
  GnuplotFigure fig;
  fig.title = "Crack map, " + m.label;
  fig.width_px = 820;
  fig.height_px = 430;
  std::vector<std::int64_t> size;
  for (const auto f : m.node_fragment) {
    if (f >= static_cast<std::int64_t>(size.size())) size.resize(static_cast<std::size_t>(f) + 1, 0);
    ++size[static_cast<std::size_t>(f)];
  }
  multi_node_fragments =
      static_cast<std::size_t>(std::count_if(size.begin(), size.end(), [](auto s) { return s > 1; }));
  DataBlock p{"P", {{}, {}, {}}};
  for (std::size_t i = 0; i < m.node_fragment.size(); ++i) {
    const double x = m.positions[3 * i], y = m.positions[3 * i + 1], z = m.positions[3 * i + 2];
    const double r = std::sqrt(x * x + y * y + z * z);
    const double ux = x / r, uy = y / r, uz = z / r;
    const bool north = uz >= 0;
    // k = sqrt(2 / (1 + cos theta)) about +z (north) or -z (south, mirrored: seen from outside).
    const double k = std::sqrt(2.0 / (1.0 + std::abs(uz)));
    const double px = (north ? -1.6 : 1.6) + k * (north ? ux : -ux), py = k * uy;
    const auto f = m.node_fragment[i];
    p.columns[0].push_back(px);
    p.columns[1].push_back(py);
    p.columns[2].push_back(static_cast<double>(fragment_rgb(f, size[static_cast<std::size_t>(f)] == 1)));
  }
  fig.data.push_back(p);
  // The equators (radius sqrt 2 in this projection), as two polylines separated by a NaN row.
  DataBlock o{"O", {{}, {}}};
  for (const double cx : {-1.6, 1.6}) {
    for (int k = 0; k <= 180; ++k) {
      const double a = 2 * std::numbers::pi * k / 180;
      o.columns[0].push_back(cx + std::sqrt(2.0) * std::cos(a));
      o.columns[1].push_back(std::sqrt(2.0) * std::sin(a));
    }
    o.columns[0].push_back(NAN);
    o.columns[1].push_back(NAN);
  }
  fig.data.push_back(o);
  const double ps =
      std::clamp(18.0 / std::sqrt(static_cast<double>(std::max<std::size_t>(1, m.node_fragment.size()))), 0.12, 0.6);
  std::ostringstream s;
  s << "unset border\nunset tics\nunset key\nset size ratio -1\nset xrange [-3.1:3.1]\nset yrange [-1.6:1.75]\n"
    << "set label 1 'northern hemisphere (z > 0)' at -1.6, 1.6 center font ',10'\n"
    << "set label 2 'southern hemisphere (z < 0)' at 1.6, 1.6 center font ',10'\n"
    << "plot $O using 1:2 with lines lc rgb '#999999', $P using 1:2:3 with points pt 7 ps " << shortest_decimal(ps)
    << " lc rgb variable\n";
  fig.script = s.str();
  return render_svg(fig);
}

}  // namespace

std::optional<ReportSection> diagnostics_section(const std::vector<ModelInput>& models) {
  if (models.empty()) return std::nullopt;
  std::ostringstream h;
  struct Numbers {
    std::string label, load;
    std::size_t breaks = 0, multi = 0;
    std::int64_t nodes = 0, springs = 0, fragments = 0;
    double dv_final = NAN, ekin_final = NAN, eel_max = NAN, c = 0, wall = 0;
  };
  std::vector<Numbers> numbers;
  for (const ModelInput& m : models) {
    Numbers n{m.label,
              m.load_text,
              m.break_time.size(),
              0,
              m.nodes,
              m.springs,
              static_cast<std::int64_t>(m.sample.masses.size())};
    n.c = m.affine_c;
    n.wall = m.wall_time_s;
    h << "<h3>" << html_escape(m.label) << (m.load_text.empty() ? "" : ", " + html_escape(m.load_text)) << "</h3>\n";
    h << "<p>" << m.nodes << " nodes, " << m.springs << " springs, " << m.sample.masses.size() << " fragments, "
      << m.break_time.size() << " breaks; simulated in " << num(m.wall_time_s, 3) << " s.</p>\n";
    if (!m.dv.empty() && !m.elastic.empty()) {
      n.dv_final = m.dv.value.back();
      n.ekin_final = m.kinetic.empty() ? NAN : m.kinetic.value.back();
      n.eel_max = *std::max_element(m.elastic.value.begin(), m.elastic.value.end());
      h << figure_html(energy_figure(m),
                       "Energies against the relative volume change dv (Wittel et al. 2005, Fig. 4), " +
                           std::to_string(m.dv.time.size()) +
                           " observations; dashed: the elastic energy of a uniform expansion of the intact shell, "
                           "C[(dv+1)<sup>1/3</sup> &minus; 1]<sup>2</sup> with C of the run's stiffness rule. The "
                           "elastic curve leaves it where springs start to break.");
    }
    h << figure_html(breaks_figure(m), "Cumulative number of broken springs against time (one record per break).");
    if (!m.node_fragment.empty()) {
      const std::string svg = crack_map_figure(m, n.multi);  // sets n.multi, used in the caption
      h << figure_html(svg,
                       "Crack map: every node at its initial position, coloured by its final fragment (" +
                           std::to_string(n.multi) +
                           " fragments of two or more nodes; single nodes light grey), each hemisphere in Lambert's "
                           "equal-area projection about its pole, seen from outside. Borders between colours are "
                           "the cracks.");
    }
    numbers.push_back(n);
  }
  ReportSection section{"diagnostics", "Simulation diagnostics", h.str(), nullptr};
  section.write_numbers = [numbers](JsonWriter& w) {
    w.objects(numbers, [&](const Numbers& n) {
      w.key("label").value(n.label);
      w.key("load").value(n.load);
      w.key("nodes").value(n.nodes);
      w.key("springs").value(n.springs);
      w.key("fragments").value(n.fragments);
      w.key("fragments_of_two_or_more_nodes").value(n.multi);
      w.key("breaks").value(n.breaks);
      w.key("final_dv").value(n.dv_final);
      w.key("final_kinetic_energy").value(n.ekin_final);
      w.key("max_elastic_energy").value(n.eel_max);
      w.key("affine_elastic_constant_C").value(n.c);
      w.key("wall_time_s").value(n.wall);
    });
  };
  return section;
}

}  // namespace shellfrag::report
