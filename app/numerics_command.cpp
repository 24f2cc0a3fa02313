// shellfrag numerics SCENE.toml... [-o DIR] [options]: the work-precision study and the
// stability limits of each scene (sim/work_precision.hpp). Writes DIR/ladder.csv,
// DIR/orders.csv, DIR/stability.csv, DIR/numerics.json and DIR/work_precision-NAME.svg
// (drawn from the JSON by the report's numerics section: the same figure as in report.html).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/report/numerics_files.hpp"
#include "shellfrag/sim/numerics_record.hpp"
#include "shellfrag/sim/numerics_scenes.hpp"
#include "shellfrag/sim/numerics_text.hpp"
#include "shellfrag/sim/work_precision.hpp"

namespace shellfrag::app {
namespace {

struct NumericsOptions {
  std::vector<std::string> scenes;
  std::string output = "numerics";
  std::vector<std::string> set;
  sim::WorkPrecisionOptions study;  // ladder and fracture from the two flags below
  bool stability_only = false;
  bool no_fracture = false;
  bool quiet = false;
};

void run_numerics(NumericsOptions o) {
  sim::WorkPrecisionOptions& options = o.study;
  if (options.threads < 1 || options.threads > 1024)
    throw UsageError("--threads " + std::to_string(options.threads) + ": must be in [1, 1024]");
  require_output_folder(o.output);
  options.ladder = !o.stability_only;
  options.fracture = !o.no_fracture;
  const std::vector<sim::NamedScene> scenes = sim::read_numerics_scenes(o.scenes, o.set);
  try {
    sim::validate(options);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }

  sim::NumericsRecord record;
  record.command = command_line();
  record.options = options;
  for (const auto& scene : scenes) {
    std::cout << "== " << scene.file << "\n" << std::flush;
    // Progress on a terminal only: logs and pipes (CI) get the results alone.
    static const bool terminal = ::isatty(STDERR_FILENO) != 0;
    auto progress = [&](const std::string& line) {
      if (!o.quiet && terminal) std::cerr << "  " << line << "\n";
    };
    record.scenes.push_back(
        {scene.file, scene.resolved, sim::run_work_precision(scene.scene, scene.name, options, progress)});
    sim::write_numerics_text(std::cout, record.scenes.back().study, options);
  }
  const std::vector<std::string> written = report::write_numerics_files(o.output, record);
  std::cout << "wrote " << std::filesystem::path(o.output).string() << "/: ";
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
  sub->add_option("--levels", o->study.levels, "Ladder dt_0 2^-k, k = 0..LEVELS-1 (1-12)")->capture_default_str();
  sub->add_option("--reference-levels", o->study.reference_levels,
                  "Position reference this many halvings below the finest level (1-8)")
      ->capture_default_str();
  sub->add_option("--seeds", o->study.seeds,
                  "Seeds (meshes) for the after-fracture observables and their noise floor (1-100)")
      ->capture_default_str();
  sub->add_option("--threads", o->study.threads, "OpenMP threads per run (results do not depend on it)")
      ->capture_default_str();
  sub->add_option("--bisections", o->study.bisections, "Bisections of the blow-up step (1-30)")->capture_default_str();
  sub->add_option("--stability-steps", o->study.stability_steps, "Steps per stability try (10-1e7)")
      ->capture_default_str();
  sub->add_flag("--stability-only", o->stability_only, "Only the stability table and the run at dt = auto (no ladder)");
  sub->add_flag("--no-fracture", o->no_fracture, "Ladder without the after-fracture observables (one seed)");
  sub->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr (they appear on a terminal only)");
  sub->callback([o] { run_numerics(*o); });
}

}  // namespace shellfrag::app
