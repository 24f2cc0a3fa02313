#pragma once
// Many scanned images of one experiment (the paper pools 10-20 eggs per curve) -> one
// experiment file and one fragment table.
//
// HDF5 layout (README "Scanning fragment images"; written through compare's h5.hpp):
//   /                 attributes written_by, shellfrag_kind = "experiment", command,
//                     settings (the resolved TOML), images (count), loading and what else
//                     the lab stated (experiment_metadata.hpp)
//   /fragments        pooled mass sample in px (mass_sample_hdf5.hpp): one mass per
//                     fragment of every image; total_mass = every object pixel of every
//                     image, dust and excluded border objects included; resolution_limit =
//                     the dust cut-off (px). Beside `mass`: `image` (index into /images, in
//                     input order) and `label`, so that each mass leads back to its object.
//   /fragments_mm2    the same in mm^2, only when every image has a resolution;
//                     resolution_limit = the largest dust cut-off in mm^2 over the images.
//   /images/NAME      one group per image (NAME = file name, "-2", "-3"... appended when two
//                     inputs share one): attributes file, index, width, height, bit_depth,
//                     dpi_x, dpi_y, resolution_source ("none" without), foreground,
//                     illumination, threshold_method, threshold (the value used; absent for
//                     adaptive), connectivity, objects, fragments, dust_count, dust_px,
//                     border_count (touching the edge), border_excluded, border_excluded_px,
//                     foreground_px, hole_px, objects_split, total_px, settings; datasets of the
//                     fragment table (one entry per fragment of the sample): label, area_px,
//                     area_mm2 (only with a resolution), cx, cy, bbox_x, bbox_y, bbox_w,
//                     bbox_h, perimeter_px, eq_diameter_px, touches_border (0/1); and
//                     dust_area_px (one entry per dust object).
//
// CSV: this header, one row per fragment of the sample, images in input order:
//   image,label,area_px,area_mm2,cx,cy,bbox_x,bbox_y,bbox_w,bbox_h,perimeter_px,
//   eq_diameter_px,touches_border
// `image` is the image's NAME; area_mm2 is an empty field when the image has no resolution
// (never "nan"); touches_border is 0 or 1; numbers in shortest round-trip decimal.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/imaging/scan_image.hpp"
#include "shellfrag/imaging/scan_settings.hpp"

namespace shellfrag::imaging {

struct ScannedImage {
  std::string file;  // as the user named it
  std::string name;  // unique among the experiment's images
  ImageScan scan;    // its label image may have been dropped (labels.clear()) to save memory
};

struct Experiment {
  ScanSettings settings;
  std::string settings_toml;  // the resolved configuration (Config::resolved())
  std::string command;        // the command line that ran the scan
  std::vector<ScannedImage> images;

  // Appends an image, giving it a unique name.
  void add(std::string file, ImageScan scan);
  [[nodiscard]] bool every_image_has_resolution() const;
};

// The pooled sample in px, or in mm^2 (InputError unless every image has a resolution).
MassSample pooled_sample(const Experiment& experiment, bool in_mm2);

// Writes the HDF5 layout above to `path` (give an AtomicFile's temp_path(); `display_name`
// is the final name, used in messages).
void write_experiment_hdf5(const Experiment& experiment, const std::filesystem::path& path,
                           const std::string& display_name);

// The CSV fragment table described above.
void write_fragment_csv(const Experiment& experiment, std::ostream& out);

}  // namespace shellfrag::imaging
