// shellfrag numerics SCENE.toml... [-o DIR] [options]: the work-precision study and the
// stability limits of each scene (sim/work_precision.hpp). Writes DIR/ladder.csv,
// DIR/orders.csv, DIR/stability.csv, DIR/numerics.json and DIR/work_precision-NAME.svg
// (drawn from the JSON by the report's numerics section: the same figure as in report.html).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/output_files.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/numerics_section.hpp"
#include "shellfrag/sim/scene.hpp"
#include "shellfrag/sim/work_precision.hpp"

namespace shellfrag::app {
namespace {

struct NumericsOptions {
  std::vector<std::string> scenes;
  std::string output = "numerics";
  std::vector<std::string> set;
  int levels = 5;
  int reference_levels = 3;
  int seeds = 3;
  int threads = 1;
  int bisections = 8;
  std::int64_t stability_steps = 2000;
  bool stability_only = false;
  bool no_fracture = false;
  bool quiet = false;
};

std::string csv_number(double x) { return std::isfinite(x) ? shortest_decimal(x) : ""; }
// CSV field: quoted when it holds a comma, quote or line break.
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_study_json(JsonWriter& j, const sim::WorkPrecisionStudy& s) {
  j.begin_object();
  j.key("scene").value(s.scene_name);
  j.key("nodes").value(s.nodes);
  j.key("springs").value(s.springs);
  j.key("omega_max_power_iteration").value(s.omega_power);
  j.key("omega_max_gershgorin_bound").value(s.omega_gershgorin);
  j.key("breathing_omega").value(s.breathing_omega);
  j.key("dt0").value(s.dt0);
  j.key("position_time").value(s.position_time);
  j.key("first_break_time").value(s.first_break_time);
  j.key("reference_dt").value(s.reference_dt);
  j.key("fracture_reference_dt").value(s.fracture_reference_dt);
  j.key("reference_position_error").value(s.reference_position_error);
  j.key("ladder").begin_array();
  for (const auto& p : s.ladder) {
    j.begin_object();
    j.key("integrator").value(p.integrator);
    j.key("level").value(p.level);
    j.key("dt").value(p.dt);
    j.key("omega_dt").value(p.omega_dt);
    j.key("observable").value(p.observable);
    j.key("status").value(p.status);
    j.key("error").value(p.error);
    j.key("noise_floor").value(p.noise_floor);
    j.key("wall_seconds").value(p.wall_seconds);
    j.key("steps").value(p.steps);
    j.end_object();
  }
  j.end_array();
  j.key("orders").begin_array();
  for (const auto& o : s.orders) {
    j.begin_object();
    j.key("integrator").value(o.integrator);
    j.key("observable").value(o.observable);
    j.key("order").value(o.order);
    j.key("points").value(o.points);
    j.key("at_floor").value(o.at_floor);
    j.key("curved").value(o.curved);
    j.key("local_slopes").begin_array();
    for (const double slope : o.local_slopes) j.value(slope);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("reference_spread").begin_array();
  for (const auto& r : s.reference_spread) {
    j.begin_object();
    j.key("observable").value(r.observable);
    j.key("mean").value(r.mean);
    j.key("sd").value(r.sd);
    j.end_object();
  }
  j.end_array();
  j.key("stability").begin_array();
  for (const auto& r : s.stability) {
    j.begin_object();
    j.key("integrator").value(r.integrator);
    j.key("theory_omega_dt").value(r.theory_omega_dt);
    j.key("accepted_dt").value(r.accepted_dt);
    j.key("auto_dt").value(r.auto_dt);
    j.key("stable_dt").value(r.stable_dt);
    j.key("blowup_dt").value(r.blowup_dt);
    j.key("blowup_omega_dt").value(r.blowup_omega_dt);
    j.key("blowup_gershgorin_omega_dt").value(s.omega_gershgorin * r.blowup_dt);
    j.key("blowup_reason").value(r.blowup_reason);
    j.key("auto_status").value(r.auto_status);
    j.key("auto_energy_error").value(r.auto_energy_error);
    j.key("auto_broken_fraction").value(r.auto_broken_fraction);
    j.key("auto_fragments").value(r.auto_fragments);
    j.key("auto_wall_seconds").value(r.auto_wall_seconds);
    j.key("auto_steps").value(r.auto_steps);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void run_numerics(const NumericsOptions& o) {
  if (o.threads < 1 || o.threads > 1024)
    throw UsageError("--threads " + std::to_string(o.threads) + ": must be in [1, 1024]");
  require_output_folder(o.output);
  sim::WorkPrecisionOptions options;
  options.levels = o.levels;
  options.reference_levels = o.reference_levels;
  options.seeds = o.seeds;
  options.threads = o.threads;
  options.ladder = !o.stability_only;
  options.fracture = !o.no_fracture;
  options.bisections = o.bisections;
  options.stability_steps = o.stability_steps;
  // Every scene is read and validated before anything runs.
  std::vector<sim::Scene> scenes;
  std::vector<std::string> names, resolved;
  for (const auto& file : o.scenes) {
    Config config = Config::from_file(file);
    for (const auto& assignment : o.set) config.set(assignment);
    scenes.push_back(sim::read_scene(config));
    names.push_back(std::filesystem::path(file).stem().string());
    resolved.push_back(config.resolved());
  }
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      if (names[a] == names[b]) throw UsageError("two scenes named '" + names[a] + "' (their tables would clash)");
    }
  }
  try {
    sim::validate(options);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  const std::filesystem::path dir(o.output);

  std::vector<sim::WorkPrecisionStudy> studies;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    std::cout << "== " << o.scenes[k] << "\n" << std::flush;
    // Progress on a terminal only: logs and pipes (CI) get the results alone.
    static const bool terminal = ::isatty(STDERR_FILENO) != 0;
    auto progress = [&](const std::string& line) {
      if (!o.quiet && terminal) std::cerr << "  " << line << "\n";
    };
    studies.push_back(sim::run_work_precision(scenes[k], names[k], options, progress));
    const auto& s = studies.back();
    const auto g = [](double x) { return significant(x, 4); };
    std::cout << "mesh: " << s.nodes << " nodes, " << s.springs << " springs; omega_max = " << g(s.omega_power)
              << " rad/s (power iteration), Gershgorin bound " << g(s.omega_gershgorin) << " rad/s\n";
    if (!s.ladder.empty()) {
      std::cout << "ladder: dt_0 = " << g(s.dt0) << " s (omega_max dt_0 = " << g(s.omega_power * s.dt0)
                << ") x 2^-k, k = 0.." << o.levels - 1 << "; positions at t_a = " << g(s.position_time)
                << " s (first break " << g(s.first_break_time) << " s); reference error "
                << g(s.reference_position_error) << "\n";
      std::cout << "convergence orders (slope of ln error vs ln dt):\n";
      for (const auto& order : s.orders) {
        std::string slopes;
        for (const double slope : order.local_slopes) slopes += (slopes.empty() ? "" : " ") + significant(slope, 3);
        std::printf(
            "  %-8s %-17s %8s  (%d levels; local slopes %s)%s\n", order.integrator.c_str(), order.observable.c_str(),
            order.at_floor ? "at floor" : (std::isfinite(order.order) ? significant(order.order, 3).c_str() : "-"),
            order.points, slopes.empty() ? "-" : slopes.c_str(), order.curved ? " curved: not one power law" : "");
      }
      std::cout << "work-precision (error, wall s of the time loop):\n";
      std::printf("  %-8s %5s %10s %8s  %-17s %-15s %11s %11s %9s\n", "integr.", "level", "dt", "omega_dt",
                  "observable", "status", "error", "noise", "wall_s");
      for (const auto& p : s.ladder) {
        std::printf("  %-8s %5d %10s %8s  %-17s %-15s %11s %11s %9s\n", p.integrator.c_str(), p.level,
                    significant(p.dt, 3).c_str(), significant(p.omega_dt, 3).c_str(), p.observable.c_str(),
                    p.status.c_str(), std::isfinite(p.error) ? significant(p.error, 3).c_str() : "-",
                    std::isfinite(p.noise_floor) ? significant(p.noise_floor, 3).c_str() : "-",
                    significant(p.wall_seconds, 3).c_str());
      }
    }
    std::cout << "stability (breaking off, " << o.stability_steps
              << " steps per try; omega dt with the power-iteration omega_max):\n";
    std::printf("  %-8s %8s %11s %11s %11s %10s %10s  %-15s %9s %8s %9s\n", "integr.", "theory", "accepted_dt",
                "blowup_dt", "omega_dt", "Gersh._dt", "auto_dt", "auto run", "residual", "broken", "fragments");
    for (const auto& r : s.stability) {
      std::printf("  %-8s %8s %11s %11s %11s %10s %10s  %-15s %9s %8s %9lld\n", r.integrator.c_str(),
                  significant(r.theory_omega_dt, 4).c_str(), significant(r.accepted_dt, 3).c_str(),
                  std::isfinite(r.blowup_dt) ? significant(r.blowup_dt, 3).c_str() : "none",
                  std::isfinite(r.blowup_omega_dt) ? significant(r.blowup_omega_dt, 4).c_str() : "-",
                  significant(r.theory_omega_dt / s.omega_gershgorin, 3).c_str(), significant(r.auto_dt, 3).c_str(),
                  r.auto_status.c_str(), significant(r.auto_energy_error, 3).c_str(),
                  significant(r.auto_broken_fraction, 3).c_str(), static_cast<long long>(r.auto_fragments));
    }
  }

  // Tables.
  std::ostringstream ladder, orders, stability, json_text;
  ladder << "scene,integrator,level,dt,omega_dt,observable,status,error,noise_floor,wall_seconds,steps\n";
  orders << "scene,integrator,observable,order,points,at_floor,local_slopes\n";
  stability << "scene,nodes,omega_max_power_iteration,omega_max_gershgorin_bound,integrator,theory_omega_dt,"
               "accepted_dt,auto_dt,stable_dt,blowup_dt,blowup_omega_dt,blowup_gershgorin_omega_dt,blowup_reason,"
               "auto_status,auto_energy_error,auto_broken_fraction,auto_fragments,auto_wall_seconds,auto_steps\n";
  for (const auto& s : studies) {
    for (const auto& p : s.ladder) {
      ladder << csv_text(s.scene_name) << ',' << p.integrator << ',' << p.level << ',' << csv_number(p.dt) << ','
             << csv_number(p.omega_dt) << ',' << p.observable << ',' << p.status << ',' << csv_number(p.error) << ','
             << csv_number(p.noise_floor) << ',' << csv_number(p.wall_seconds) << ',' << p.steps << '\n';
    }
    for (const auto& r : s.orders) {
      orders << csv_text(s.scene_name) << ',' << r.integrator << ',' << r.observable << ',' << csv_number(r.order)
             << ',' << r.points << ',' << (r.at_floor ? "true" : "false") << ',';
      for (std::size_t k = 0; k < r.local_slopes.size(); ++k) orders << (k ? ";" : "") << csv_number(r.local_slopes[k]);
      orders << '\n';
    }
    for (const auto& r : s.stability) {
      stability << csv_text(s.scene_name) << ',' << s.nodes << ',' << csv_number(s.omega_power) << ','
                << csv_number(s.omega_gershgorin) << ',' << r.integrator << ',' << csv_number(r.theory_omega_dt) << ','
                << csv_number(r.accepted_dt) << ',' << csv_number(r.auto_dt) << ',' << csv_number(r.stable_dt) << ','
                << csv_number(r.blowup_dt) << ',' << csv_number(r.blowup_omega_dt) << ','
                << csv_number(s.omega_gershgorin * r.blowup_dt) << ',' << csv_text(r.blowup_reason) << ','
                << r.auto_status << ',' << csv_number(r.auto_energy_error) << ',' << csv_number(r.auto_broken_fraction)
                << ',' << r.auto_fragments << ',' << csv_number(r.auto_wall_seconds) << ',' << r.auto_steps << '\n';
    }
  }
  {
    JsonWriter j(json_text);
    j.begin_object();
    j.key("kind").value("shellfrag numerics");
    j.key("written_by").value(written_by());
    j.key("command").value(command_line());
    j.key("options").begin_object();
    j.key("levels").value(o.levels);
    j.key("reference_levels").value(o.reference_levels);
    j.key("reference_integrator").value(options.reference_integrator);
    j.key("seeds").value(o.seeds);
    j.key("threads").value(o.threads);
    j.key("bisections").value(o.bisections);
    j.key("stability_steps").value(o.stability_steps);
    j.key("ladder").value(options.ladder);
    j.key("fracture").value(options.fracture);
    j.end_object();
    j.key("scenes").begin_array();
    for (std::size_t k = 0; k < studies.size(); ++k) {
      j.begin_object();
      j.key("file").value(o.scenes[k]);
      j.key("resolved_scene").value(resolved[k]);
      j.key("study");
      write_study_json(j, studies[k]);
      j.end_object();
    }
    j.end_array();
    j.end_object();
    json_text << '\n';
  }
  // Everything is written to temporary names and renamed together at the end (the folder is
  // made only now: a study that fails leaves nothing behind).
  OutputFiles files(dir);
  files.add("ladder.csv", ladder.str());
  files.add("orders.csv", orders.str());
  files.add("stability.csv", stability.str());
  files.add("numerics.json", json_text.str());
  std::vector<std::string> written{"ladder.csv", "orders.csv", "stability.csv", "numerics.json"};
  const JsonValue doc = parse_json(json_text.str(), (dir / "numerics.json").string());
  for (const auto& scene : doc["scenes"].array()) {
    const JsonValue& study = scene["study"];
    const auto figure = report::work_precision_figure(study);
    if (!figure) continue;
    const std::string name = "work_precision-" + study["scene"].string() + ".svg";
    files.add(name, report::svg_file_text(*figure));
    written.push_back(name);
  }
  files.commit();
  std::cout << "wrote " << dir.string() << "/: ";
  for (std::size_t k = 0; k < written.size(); ++k) std::cout << (k ? ", " : "") << written[k];
  std::cout << "\n";
}

}  // namespace

void add_numerics_command(CLI::App& app) {
  auto o = std::make_shared<NumericsOptions>();
  CLI::App* sub = app.add_subcommand(
      "numerics", "Work-precision study (error against run time per integrator and dt) and stability limits of scenes");
  sub->add_option("scenes", o->scenes, "Scene files (TOML; see data/scenes/, data/scenes/extreme/)")->required();
  sub->add_option("-o,--output", o->output, "Folder for ladder.csv, orders.csv, stability.csv, numerics.json, SVG")
      ->capture_default_str();
  sub->add_option("--set", o->set, "Override a scene key in every scene: KEY=VALUE (repeatable)");
  sub->add_option("--levels", o->levels, "Ladder dt_0 2^-k, k = 0..LEVELS-1 (1-12)")->capture_default_str();
  sub->add_option("--reference-levels", o->reference_levels,
                  "Position reference this many halvings below the finest level (1-8)")
      ->capture_default_str();
  sub->add_option("--seeds", o->seeds,
                  "Seeds (meshes) for the after-fracture observables and their noise floor (1-100)")
      ->capture_default_str();
  sub->add_option("--threads", o->threads, "OpenMP threads per run (results do not depend on it)")
      ->capture_default_str();
  sub->add_option("--bisections", o->bisections, "Bisections of the blow-up step (1-30)")->capture_default_str();
  sub->add_option("--stability-steps", o->stability_steps, "Steps per stability try (10-1e7)")->capture_default_str();
  sub->add_flag("--stability-only", o->stability_only, "Only the stability table and the run at dt = auto (no ladder)");
  sub->add_flag("--no-fracture", o->no_fracture, "Ladder without the after-fracture observables (one seed)");
  sub->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr (they appear on a terminal only)");
  sub->callback([o] { run_numerics(*o); });
}

}  // namespace shellfrag::app
