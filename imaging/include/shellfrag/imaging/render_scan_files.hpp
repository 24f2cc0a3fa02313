#pragma once
// The files of `shellfrag render-scan`: a run rendered (render_scan.hpp) into the PNG page,
// marked synthetic in its own comment, and the ground-truth file beside it (scan_truth.hpp),
// written together, all or none.
#include <cstdint>
#include <string>

#include "shellfrag/imaging/render_scan.hpp"
#include "shellfrag/imaging/shell_geometry.hpp"

namespace shellfrag::imaging {

struct RenderRequest {
  std::string run;         // run file of shellfrag simulate
  std::string image_file;  // the PNG (named -o)
  std::string truth_file;  // "": default_truth_path(image_file) (named --truth)
  int compression = 6;     // PNG compression level 0-9
  RenderSettings settings;
  std::string command;  // the command line, stored in both files
};

struct RenderedFiles {
  RenderedScan scan;
  ShellGeometry shell;     // the run as read
  std::string truth_file;  // the truth file written
};

// "scan.png" -> "scan.truth.h5"
std::string default_truth_path(const std::string& image_file);

// The settings as TOML, stored in the truth file.
std::string render_settings_toml(const RenderSettings& settings);

// UsageError for a wrong extension, an output that would overwrite the run or settings out of
// range (validate), all before the run is read; InputError from reading, rendering, writing.
// `progress` (may be empty) is told each stage: reading, rendering (render_scan's), writing.
RenderedFiles render_scan_to_files(const RenderRequest& request, const RenderProgress& progress);

// The pieces' pixels in all, and those of the pieces below the dust cut-off (kept in the total).
struct PieceTotals {
  std::int64_t total_px = 0;
  std::int64_t below_dust = 0, below_dust_px = 0;
  std::int64_t hole_px = 0;  // background enclosed by pieces (not mass)
};
PieceTotals piece_totals(const RenderedScan& scan, std::int64_t dust_px);

}  // namespace shellfrag::imaging
