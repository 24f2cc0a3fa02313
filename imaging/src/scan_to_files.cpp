#include "shellfrag/imaging/scan_to_files.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/image_inputs.hpp"
#include "shellfrag/imaging/overlay.hpp"
#include "shellfrag/imaging/scan_settings.hpp"

namespace shellfrag::imaging {
namespace {

// "egg1.png" -> "egg1.png.overlay.png" (the image's unique name, so overlays never collide).
std::string overlay_name(const std::string& image_name) { return image_name + ".overlay.png"; }

// The AtomicFile for an output file named by the user (none for ""): InputError now, not
// after the scan, when its folder is missing or the name is a folder (AtomicFile checks both).
std::unique_ptr<AtomicFile> destination(const std::string& path) {
  return path.empty() ? nullptr : std::make_unique<AtomicFile>(path);
}

}  // namespace

ScanResult scan_to_files(const ScanRequest& o, const ScannedImageCallback& on_image) {
  if (!o.experiment_file.empty()) {
    require_output_extension(o.experiment_file, "-o", "an experiment file is HDF5", {".h5", ".hdf5"});
  }
  Config config = scan_config(o.settings);
  ScanResult result;
  Experiment& experiment = result.experiment;
  experiment.settings = read_scan_settings(config);
  experiment.settings_toml = config.resolved();
  experiment.command = o.command;
  const ScanSettings& settings = experiment.settings;
  const ImageInputs inputs = collect_image_inputs(o.inputs);
  result.notes = inputs.notes;
  std::vector<NamedPath> read;
  for (const auto& file : inputs.files) read.push_back({"image", file});
  read.push_back({"--config", o.settings.config_file});
  if (settings.illumination == Illumination::flat) read.push_back({"--flat", settings.flat_file});
  refuse_overwriting_inputs(read, {{"-o", o.experiment_file}, {"--csv", o.csv_file}});

  std::optional<GreyImage> flat;
  if (settings.illumination == Illumination::flat) flat = read_grey_image(settings.flat_file, FileResolution::ignore);

  // All outputs are committed only when everything succeeded.
  std::unique_ptr<AtomicFile> h5_file = destination(o.experiment_file), csv_file = destination(o.csv_file);
  std::vector<std::unique_ptr<AtomicFile>> overlays;
  const bool made_overlay_dir = !o.overlay_dir.empty() && !std::filesystem::exists(o.overlay_dir);
  if (!o.overlay_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.overlay_dir, ec);
    if (ec) throw InputError(o.overlay_dir + ": cannot create overlay folder (" + ec.message() + ")");
  }
  try {
    for (const auto& file : inputs.files) {
      // A stated --dpi replaces the file's resolution, even an absurd one (the error says so).
      const GreyImage image = read_grey_image(file, settings.dpi ? FileResolution::ignore : FileResolution::read);
      ImageScan scan = scan_image(image, settings, flat ? &*flat : nullptr, file.string());
      scan.comment = read_image_comment(file);  // "synthetic: ..." on render-scan's pages
      experiment.add(file.string(), std::move(scan));
      ScannedImage& added = experiment.images.back();
      if (!o.overlay_dir.empty()) {
        overlays.push_back(
            std::make_unique<AtomicFile>(std::filesystem::path(o.overlay_dir) / overlay_name(added.name)));
        write_overlay(image, added.scan, overlays.back()->temp_path());
      }
      added.scan.labels = {};  // the label image is no longer needed
      if (on_image) on_image(file.string(), added.scan);
    }
    if (h5_file) write_experiment_hdf5(experiment, h5_file->temp_path(), o.experiment_file);
    if (csv_file) {
      std::ofstream out(csv_file->temp_path(), std::ios::binary);
      write_fragment_csv(experiment, out);
      out.flush();
      if (!out) throw InputError(o.csv_file + ": cannot write" + errno_reason());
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
    if (made_overlay_dir) std::filesystem::remove(o.overlay_dir, ignored);  // only when empty
    throw;
  }
  result.overlays = overlays.size();
  return result;
}

}  // namespace shellfrag::imaging
