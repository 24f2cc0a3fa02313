// shellfrag scan IMAGE_OR_FOLDER...: scanned fragment images -> per-fragment pixel masses, one
// experiment file (HDF5), a fragment table (CSV) and QC overlays. Settings come from a TOML
// file (--config), --set KEY=VALUE and the options below, which override the file; the
// resolved settings are stored in every output. Nothing is written unless every image scans.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/imaging/experiment.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/image_inputs.hpp"
#include "shellfrag/imaging/overlay.hpp"
#include "shellfrag/imaging/scan_image.hpp"
#include "shellfrag/imaging/scan_settings.hpp"
#include "shellfrag/imaging/scan_summary.hpp"

namespace shellfrag::app {
namespace {

using namespace shellfrag::imaging;

struct ScanOptions {
  std::vector<std::string> inputs;
  std::string output, csv, overlay, config;
  std::vector<std::string> set;
  std::optional<double> dpi;
  std::optional<std::string> foreground, threshold, flat;
  std::optional<int> adaptive_block, background_radius, connectivity;
  std::optional<double> adaptive_offset, split_fraction;
  std::optional<std::int64_t> dust;
  bool background = false, no_fill_holes = false, exclude_border = false, split = false;
  // What the lab states about the experiment (experiment.* keys, imaging/experiment_metadata.hpp).
  std::optional<std::string> loading;
  std::optional<double> drop_height, hole_diameter, egg_mass, egg_length, egg_width;
  std::optional<std::int64_t> eggs;
};

std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The configuration: the file (or nothing), then the options, then --set.
Config build_config(const ScanOptions& o) {
  Config config = o.config.empty() ? Config::empty("command line") : Config::from_file(o.config);
  if (o.dpi) {
    if (!dpi_problem(*o.dpi).empty()) {
      throw UsageError("--dpi " + shortest_decimal(*o.dpi) + ": out of range, allowed " + dpi_range_text());
    }
    config.set("dpi=" + shortest_decimal(*o.dpi), "--dpi " + shortest_decimal(*o.dpi));
  }
  if (o.foreground) config.set("foreground=" + toml_string(*o.foreground), "--foreground " + *o.foreground);
  if (o.threshold) {
    if (*o.threshold == "otsu" || *o.threshold == "adaptive") {
      config.set("threshold.method=" + toml_string(*o.threshold), "--threshold " + *o.threshold);
    } else {
      std::size_t used = 0;
      double t = 0;
      try {
        t = std::stod(*o.threshold, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != o.threshold->size() || !std::isfinite(t)) {
        throw UsageError("--threshold '" + *o.threshold + "': expected otsu, adaptive or a grey value");
      }
      config.set("threshold.method=\"fixed\"", "--threshold " + *o.threshold);
      config.set("threshold.value=" + shortest_decimal(t), "--threshold " + *o.threshold);
    }
  }
  if (o.adaptive_block)
    config.set("threshold.block=" + std::to_string(*o.adaptive_block),
               "--adaptive-block " + std::to_string(*o.adaptive_block));
  if (o.adaptive_offset)
    config.set("threshold.offset=" + shortest_decimal(*o.adaptive_offset),
               "--adaptive-offset " + shortest_decimal(*o.adaptive_offset));
  if (o.flat && o.background) {
    throw UsageError("--flat and --background-correction exclude each other (one illumination correction)");
  }
  if (o.flat) {
    config.set("illumination.method=\"flat\"");
    config.set("illumination.flat=" + toml_string(*o.flat));
  }
  if (o.background) config.set("illumination.method=\"background\"");
  if (o.background_radius)
    config.set("illumination.radius=" + std::to_string(*o.background_radius),
               "--background-radius " + std::to_string(*o.background_radius));
  if (o.connectivity)
    config.set("labelling.connectivity=" + std::to_string(*o.connectivity),
               "--connectivity " + std::to_string(*o.connectivity));
  if (o.no_fill_holes) config.set("labelling.fill_holes=false");
  if (o.exclude_border) config.set("labelling.exclude_border=true");
  if (o.dust) config.set("dust=" + std::to_string(*o.dust), "--dust " + std::to_string(*o.dust));
  if (o.split) config.set("split.enabled=true");
  if (o.split_fraction)
    config.set("split.peak_fraction=" + shortest_decimal(*o.split_fraction),
               "--split-fraction " + shortest_decimal(*o.split_fraction));
  if (o.loading) config.set("experiment.loading=" + toml_string(*o.loading), "--loading " + *o.loading);
  const std::tuple<const char*, const char*, const std::optional<double>&> stated[] = {
      {"--drop-height", "experiment.drop_height", o.drop_height},
      {"--hole-diameter", "experiment.hole_diameter", o.hole_diameter},
      {"--egg-mass", "experiment.egg_mass", o.egg_mass},
      {"--egg-length", "experiment.egg_length", o.egg_length},
      {"--egg-width", "experiment.egg_width", o.egg_width}};
  for (const auto& [option, key, value] : stated) {
    if (value) config.set(std::string(key) + "=" + shortest_decimal(*value), option + (" " + shortest_decimal(*value)));
  }
  if (o.eggs) config.set("experiment.eggs=" + std::to_string(*o.eggs), "--eggs " + std::to_string(*o.eggs));
  for (const auto& assignment : o.set) config.set(assignment);
  return config;
}

// "egg1.png" -> "egg1.png.overlay.png" (the image's unique name, so overlays never collide).
std::string overlay_name(const std::string& image_name) { return image_name + ".overlay.png"; }

// The AtomicFile for an output file named by the user (none for ""): InputError now, not
// after the scan, when its folder is missing or the name is a folder (AtomicFile checks both).
std::unique_ptr<AtomicFile> destination(const std::string& path) {
  return path.empty() ? nullptr : std::make_unique<AtomicFile>(path);
}

void run_scan(const ScanOptions& o) {
  if (!o.output.empty()) require_output_extension(o.output, "-o", "an experiment file is HDF5", {".h5", ".hdf5"});
  Config config = build_config(o);
  Experiment experiment;
  experiment.settings = read_scan_settings(config);
  experiment.settings_toml = config.resolved();
  experiment.command = command_line();
  const ScanSettings& settings = experiment.settings;
  const ImageInputs inputs = collect_image_inputs(o.inputs);
  std::vector<NamedPath> read;
  for (const auto& file : inputs.files) read.push_back({"image", file});
  read.push_back({"--config", o.config});
  if (settings.illumination == Illumination::flat) read.push_back({"--flat", settings.flat_file});
  refuse_overwriting_inputs(read, {{"-o", o.output}, {"--csv", o.csv}});

  std::optional<GreyImage> flat;
  if (settings.illumination == Illumination::flat) flat = read_grey_image(settings.flat_file, FileResolution::ignore);

  // The destinations are checked before any image is read (AtomicFile fails on a missing
  // folder), so a mistyped -o or --csv does not cost a whole scan; all are committed only
  // when everything succeeded.
  std::unique_ptr<AtomicFile> h5_file = destination(o.output), csv_file = destination(o.csv);
  std::vector<std::unique_ptr<AtomicFile>> overlays;
  const bool made_overlay_dir = !o.overlay.empty() && !std::filesystem::exists(o.overlay);
  if (!o.overlay.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.overlay, ec);
    if (ec) throw InputError(o.overlay + ": cannot create overlay folder (" + ec.message() + ")");
  }
  try {
    for (const auto& file : inputs.files) {
      // A stated --dpi replaces the file's resolution, even an absurd one (the error says so).
      const GreyImage image = read_grey_image(file, settings.dpi ? FileResolution::ignore : FileResolution::read);
      ImageScan scan = scan_image(image, settings, flat ? &*flat : nullptr, file.string());
      scan.comment = read_image_comment(file);  // "synthetic: ..." on render-scan's pages
      experiment.add(file.string(), std::move(scan));
      ScannedImage& added = experiment.images.back();
      if (!o.overlay.empty()) {
        overlays.push_back(std::make_unique<AtomicFile>(std::filesystem::path(o.overlay) / overlay_name(added.name)));
        write_overlay(image, added.scan, overlays.back()->temp_path());
      }
      added.scan.labels = {};  // the label image is no longer needed
      std::cout << describe_scan(file.string(), added.scan) << '\n';
    }
    if (h5_file) write_experiment_hdf5(experiment, h5_file->temp_path(), o.output);
    if (csv_file) {
      std::ofstream out(csv_file->temp_path(), std::ios::binary);
      write_fragment_csv(experiment, out);
      out.flush();
      if (!out) throw InputError(o.csv + ": cannot write" + errno_reason());
    }
    std::vector<AtomicFile*> outputs;
    for (AtomicFile* f : {h5_file.get(), csv_file.get()}) {
      if (f != nullptr) outputs.push_back(f);
    }
    for (auto& overlay : overlays) outputs.push_back(overlay.get());
    AtomicFile::commit_together(outputs);
  } catch (...) {
    overlays.clear();
    std::error_code ignored;
    if (made_overlay_dir) std::filesystem::remove(o.overlay, ignored);  // only when empty
    throw;
  }
  for (const auto& note : inputs.notes) std::cout << "note: " << note << '\n';

  std::cout << describe_totals(experiment) << '\n';
  const std::string stated = describe(settings.experiment);
  if (!stated.empty()) std::cout << "stated: " << stated << '\n';
  if (!o.output.empty()) std::cout << "wrote " << o.output << '\n';
  if (!o.csv.empty()) std::cout << "wrote " << o.csv << '\n';
  if (!o.overlay.empty()) std::cout << "wrote " << overlays.size() << " overlay(s) to " << o.overlay << '\n';
}

}  // namespace

void add_scan_command(CLI::App& app) {
  auto o = std::make_shared<ScanOptions>();
  const ScanSettings defaults;  // for the help text
  CLI::App* sub =
      app.add_subcommand("scan", "Label scanned fragment images into per-fragment pixel masses (one experiment file)");
  sub->add_option("images", o->inputs, "Image files (PNG, TIFF, JPEG, BMP) or folders of them")->required();
  sub->add_option("-o,--output", o->output, "Experiment file to write (.h5)");
  sub->add_option("--csv", o->csv, "Fragment table to write (CSV)");
  sub->add_option("--overlay", o->overlay, "Folder for one QC overlay PNG per image");
  sub->add_option("--config", o->config, "TOML file of scan settings (see README)");
  sub->add_option("--set", o->set, "Override a setting KEY=VALUE (repeatable), e.g. --set threshold.offset=5");
  sub->add_option("--dpi", o->dpi, "Resolution of every image in dots per inch, overriding the files' own");
  sub->add_option("--foreground", o->foreground, "dark (default: fragments darker than the background) or bright");
  sub->add_option("--threshold", o->threshold,
                  "otsu (default), adaptive, or a fixed grey value T (dark fragments: grey < T; bright: grey > T)");
  sub->add_option(
      "--adaptive-block", o->adaptive_block,
      "Window side in px of the adaptive threshold (odd; default " + std::to_string(defaults.adaptive_block) + ")");
  sub->add_option(
      "--adaptive-offset", o->adaptive_offset,
      "Offset in grey levels of the adaptive threshold (default " + shortest_decimal(defaults.adaptive_offset) + ")");
  sub->add_option("--flat", o->flat, "Correct illumination by dividing by this blank scan");
  sub->add_flag("--background-correction", o->background,
                "Correct illumination by dividing by a background estimated from the image");
  sub->add_option("--background-radius", o->background_radius,
                  "Half-size in px of the background estimate's window (> half the largest fragment; default " +
                      std::to_string(defaults.background_radius) + ")");
  sub->add_option("--connectivity", o->connectivity, "8 (default) or 4");
  sub->add_flag("--no-fill-holes", o->no_fill_holes, "Leave holes inside fragments out of their mass");
  sub->add_flag("--exclude-border", o->exclude_border, "Leave fragments touching the image edge out of the sample");
  sub->add_option("--dust", o->dust,
                  "Fragments with fewer pixels are dust (counted, not in the sample; default " +
                      std::to_string(defaults.dust_px) + ": none)");
  sub->add_flag("--split", o->split, "Separate touching fragments (distance transform + watershed)");
  sub->add_option("--split-fraction", o->split_fraction,
                  "Marker level of --split as a fraction of the largest distance (default " +
                      shortest_decimal(defaults.split_peak_fraction) + ")");
  sub->add_option("--loading", o->loading, "How the eggs were broken: impact or explosion (stored for matching)");
  sub->add_option("--drop-height", o->drop_height, "Drop height of an impact experiment [m] (stored)");
  sub->add_option("--hole-diameter", o->hole_diameter, "Diameter of the filling hole of an explosion [mm] (stored)");
  sub->add_option("--egg-mass", o->egg_mass, "Mass of one egg's shell [g] (stored)");
  sub->add_option("--egg-length", o->egg_length, "Long axis of the eggs [mm] (stored)");
  sub->add_option("--egg-width", o->egg_width, "Short axis of the eggs [mm] (stored)");
  sub->add_option("--eggs", o->eggs, "Number of eggs scanned (stored)");
  sub->callback([o] { run_scan(*o); });
}

}  // namespace shellfrag::app
