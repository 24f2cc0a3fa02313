// shellfrag scan IMAGE_OR_FOLDER...: scanned fragment images -> per-fragment pixel masses, one
// experiment file (HDF5), a fragment table (CSV) and QC overlays. Settings come from a TOML
// file (--config), --set KEY=VALUE and the options below, which override the file; the
// resolved settings are stored in every output. Nothing is written unless every image scans.
#include <iostream>
#include <memory>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/imaging/experiment_metadata.hpp"
#include "shellfrag/imaging/scan_settings.hpp"
#include "shellfrag/imaging/scan_summary.hpp"
#include "shellfrag/imaging/scan_to_files.hpp"

namespace shellfrag::app {
namespace {

using namespace shellfrag::imaging;

void run_scan(ScanRequest request) {
  request.command = command_line();
  const ScanResult result = scan_to_files(
      request, [](const std::string& file, const ImageScan& scan) { std::cout << describe_scan(file, scan) << '\n'; });
  for (const auto& note : result.notes) std::cout << "note: " << note << '\n';

  std::cout << describe_totals(result.experiment) << '\n';
  const std::string stated = describe(result.experiment.settings.experiment);
  if (!stated.empty()) std::cout << "stated: " << stated << '\n';
  if (!request.experiment_file.empty()) std::cout << "wrote " << request.experiment_file << '\n';
  if (!request.csv_file.empty()) std::cout << "wrote " << request.csv_file << '\n';
  if (!request.overlay_dir.empty()) {
    std::cout << "wrote " << result.overlays << " overlay(s) to " << request.overlay_dir << '\n';
  }
}

}  // namespace

void add_scan_command(CLI::App& app) {
  auto o = std::make_shared<ScanRequest>();
  const ScanSettings defaults;  // for the help text
  CLI::App* sub =
      app.add_subcommand("scan", "Label scanned fragment images into per-fragment pixel masses (one experiment file)");
  sub->add_option("images", o->inputs, "Image files (PNG, TIFF, JPEG, BMP) or folders of them")->required();
  sub->add_option("-o,--output", o->experiment_file, "Experiment file to write (.h5)");
  sub->add_option("--csv", o->csv_file, "Fragment table to write (CSV)");
  sub->add_option("--overlay", o->overlay_dir, "Folder for one QC overlay PNG per image");
  sub->add_option("--config", o->settings.config_file, "TOML file of scan settings (see README)");
  sub->add_option("--set", o->settings.set, "Override a setting KEY=VALUE (repeatable), e.g. --set threshold.offset=5");
  sub->add_option("--dpi", o->settings.dpi, "Resolution of every image in dots per inch, overriding the files' own");
  sub->add_option("--foreground", o->settings.foreground,
                  "dark (default: fragments darker than the background) or bright");
  sub->add_option("--threshold", o->settings.threshold,
                  "otsu (default), adaptive, or a fixed grey value T (dark fragments: grey < T; bright: grey > T)");
  sub->add_option(
      "--adaptive-block", o->settings.adaptive_block,
      "Window side in px of the adaptive threshold (odd; default " + std::to_string(defaults.adaptive_block) + ")");
  sub->add_option(
      "--adaptive-offset", o->settings.adaptive_offset,
      "Offset in grey levels of the adaptive threshold (default " + shortest_decimal(defaults.adaptive_offset) + ")");
  sub->add_option("--flat", o->settings.flat, "Correct illumination by dividing by this blank scan");
  sub->add_flag("--background-correction", o->settings.background,
                "Correct illumination by dividing by a background estimated from the image");
  sub->add_option("--background-radius", o->settings.background_radius,
                  "Half-size in px of the background estimate's window (> half the largest fragment; default " +
                      std::to_string(defaults.background_radius) + ")");
  sub->add_option("--connectivity", o->settings.connectivity, "8 (default) or 4");
  sub->add_flag("--no-fill-holes", o->settings.no_fill_holes, "Leave holes inside fragments out of their mass");
  sub->add_flag("--exclude-border", o->settings.exclude_border,
                "Leave fragments touching the image edge out of the sample");
  sub->add_option("--dust", o->settings.dust,
                  "Fragments with fewer pixels are dust (counted, not in the sample; default " +
                      std::to_string(defaults.dust_px) + ": none)");
  sub->add_flag("--split", o->settings.split, "Separate touching fragments (distance transform + watershed)");
  sub->add_option("--split-fraction", o->settings.split_fraction,
                  "Marker level of --split as a fraction of the largest distance (default " +
                      shortest_decimal(defaults.split_peak_fraction) + ")");
  sub->add_option("--loading", o->settings.loading,
                  "How the eggs were broken: impact or explosion (stored for matching)");
  sub->add_option("--drop-height", o->settings.drop_height, "Drop height of an impact experiment [m] (stored)");
  sub->add_option("--hole-diameter", o->settings.hole_diameter,
                  "Diameter of the filling hole of an explosion [mm] (stored)");
  sub->add_option("--egg-mass", o->settings.egg_mass, "Mass of one egg's shell [g] (stored)");
  sub->add_option("--egg-length", o->settings.egg_length, "Long axis of the eggs [mm] (stored)");
  sub->add_option("--egg-width", o->settings.egg_width, "Short axis of the eggs [mm] (stored)");
  sub->add_option("--eggs", o->settings.eggs, "Number of eggs scanned (stored)");
  sub->callback([o] { run_scan(*o); });
}

}  // namespace shellfrag::app
