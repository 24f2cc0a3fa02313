#pragma once
// The ground truth of a rendered scan (render_scan.hpp), written beside the image as HDF5
// through compare's h5.hpp. Synthetic data: every file says so (root @synthetic = "true",
// provenance synthetic = true).
//
//   /              @written_by, @shellfrag_kind = "synthetic scan truth", @synthetic = "true",
//                  @command, @settings (the resolved options as TOML), @image (file name),
//                  @run_file, @run_written_by, @run_seed, @width, @height, @dpi,
//                  @page_width_mm, @page_height_mm, @page_grown (0/1), @shell_diameter_mm,
//                  @planar_to_sphere_area, @max_angular_radius_deg, @dust_px
//   /fragments     mass sample in px (mass_sample_hdf5.hpp): the true pixel mass of every piece
//                  with area_px >= dust_px (what `scan --no-fill-holes --dust dust_px` keeps;
//                  scan's default fills holes and measures area_px + hole_px), in piece order; total_mass = every piece
//                  pixel (below the cut-off included; dust specks are not shell and are left out); resolution_limit =
//                  dust_px; beside `mass`: `piece` (row in /pieces)
//   /pieces        one entry per fragment of the run: fragment, node_count, sim_mass [kg],
//                  sphere_area_mm2, planar_area_mm2, angular_radius_deg, area_px, hole_px,
//                  cx, cy, bbox_x, bbox_y, bbox_w, bbox_h, below_dust (0/1)
//   /dust_specks   area_px of every speck drawn (empty without specks)
#include <filesystem>
#include <string>

#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/imaging/render_scan.hpp"

namespace shellfrag::imaging {

struct TruthInfo {
  std::string command;        // shell-quoted command line
  std::string settings_toml;  // the options used
  std::string image_file;     // the PNG written
  std::string run_sha256;     // SHA-256 of the run file read (it may be a temporary file)
};

// The mass sample of /fragments described above.
MassSample truth_sample(const RenderedScan& scan, const RenderSettings& settings, const ShellGeometry& shell);

// Writes the layout to `path` (an AtomicFile's temp_path(); `display_name` for messages).
void write_scan_truth(const RenderedScan& scan, const RenderSettings& settings, const ShellGeometry& shell,
                      const TruthInfo& info, const std::filesystem::path& path, const std::string& display_name);

}  // namespace shellfrag::imaging
