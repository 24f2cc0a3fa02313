#pragma once
// The scan settings stated beside the TOML file (the options of `shellfrag scan`), each absent
// unless given, and the configuration they make: the file (or nothing), then these, then the
// --set assignments, so that the resolved settings name where every value came from.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shellfrag/core/config.hpp"

namespace shellfrag::imaging {

struct ScanOverrides {
  std::string config_file;       // "": no file, every value from the defaults and overrides
  std::vector<std::string> set;  // KEY=VALUE, applied last
  std::optional<double> dpi;
  std::optional<std::string> foreground;
  std::optional<std::string> threshold;  // "otsu", "adaptive" or a fixed grey value
  std::optional<std::string> flat;       // blank scan of the flat-field correction
  std::optional<int> adaptive_block, background_radius, connectivity;
  std::optional<double> adaptive_offset, split_fraction;
  std::optional<std::int64_t> dust;
  bool background = false, no_fill_holes = false, exclude_border = false, split = false;
  // What the lab states about the experiment (experiment.* keys, experiment_metadata.hpp).
  std::optional<std::string> loading;
  std::optional<double> drop_height, hole_diameter, egg_mass, egg_length, egg_width;
  std::optional<std::int64_t> eggs;
};

// The configuration of a scan (read_scan_settings reads it). UsageError, naming the option,
// for a --dpi out of range, a --threshold that is no method or number, and --flat together
// with --background-correction; the keys' own ranges are checked by read_scan_settings.
Config scan_config(const ScanOverrides& o);

}  // namespace shellfrag::imaging
