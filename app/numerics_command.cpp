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
#include "shellfrag/sim/numerics_record.hpp"
#include "shellfrag/sim/numerics_text.hpp"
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
    sim::write_numerics_text(std::cout, studies.back(), options);
  }

  sim::NumericsRecord record;
  record.command = command_line();
  record.options = options;
  for (std::size_t k = 0; k < studies.size(); ++k) record.scenes.push_back({o.scenes[k], resolved[k], studies[k]});
  // Everything is written to temporary names and renamed together at the end (the folder is
  // made only now: a study that fails leaves nothing behind).
  OutputFiles files(dir);
  files.add("ladder.csv", sim::numerics_ladder_csv(record));
  files.add("orders.csv", sim::numerics_orders_csv(record));
  files.add("stability.csv", sim::numerics_stability_csv(record));
  files.add("numerics.json", sim::numerics_json(record));
  std::vector<std::string> written{"ladder.csv", "orders.csv", "stability.csv", "numerics.json"};
  for (const auto& study : studies) {
    const auto figure = report::work_precision_figure(study);
    if (!figure) continue;
    const std::string name = "work_precision-" + study.scene_name + ".svg";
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
