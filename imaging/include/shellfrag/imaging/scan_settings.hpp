#pragma once
// What a user sets for `shellfrag scan`: a validated struct, read from a TOML configuration
// (core's Config: unknown keys rejected with the nearest known one), with command-line
// options applied as overrides. The keys, their defaults and ranges:
//
//   foreground              "dark" (fragments darker than the paper's white background) | "bright"
//   dpi                     resolution for every image, overriding the files' metadata; absent:
//                           the metadata's, else areas stay in pixels. [1, 100000]
//   dust                    fragments with fewer pixels are dust: dropped from the sample,
//                           counted and kept in the total mass. integer [0, 2^40]; 0 = no cut
//   illumination.method     "none" | "flat" (divide by a blank scan) | "background" (divide by
//                           a background estimated from the image itself)
//   illumination.flat       the blank scan for "flat" (same size as every image)
//   illumination.radius     half-size in px of the square structuring element of the
//                           background estimate; must exceed half the largest fragment. [1, 10000]
//   threshold.method        "otsu" | "fixed" | "adaptive"
//   threshold.value         for "fixed": dark foreground = grey < value, bright = grey > value;
//                           [0, 65535]. With an illumination correction, "grey" is the
//                           corrected value (background near mean(S), see illumination.cpp)
//   threshold.block         for "adaptive": side in px of the square window of the local
//                           mean (odd). [3, 100001]
//   threshold.offset        for "adaptive": dark = grey < local mean - offset, bright =
//                           grey > local mean + offset, in grey levels. [0, 65535]
//   labelling.connectivity  8 | 4 (pixels that share only a corner join under 8)
//   labelling.fill_holes    true: background enclosed by a fragment counts toward its mass
//   labelling.exclude_border  true: fragments touching the image edge leave the sample
//                           (counted and kept in the total mass, like dust)
//   split.enabled           separate touching fragments (distance transform + watershed)
//   split.peak_fraction     a marker is where the distance to the background reaches this
//                           fraction of the object's largest distance. (0, 1)
//   experiment.*            what the lab records (loading, drop height or hole diameter, egg
//                           mass and size, number of eggs): experiment_metadata.hpp
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "shellfrag/core/config.hpp"
#include "shellfrag/imaging/experiment_metadata.hpp"

namespace shellfrag::imaging {

enum class Foreground { dark, bright };
enum class Illumination { none, flat, background };
enum class ThresholdMethod { otsu, fixed, adaptive };

std::string_view name_of(Foreground f);
std::string_view name_of(Illumination i);
std::string_view name_of(ThresholdMethod t);

struct ScanSettings {
  Foreground foreground = Foreground::dark;
  std::optional<double> dpi;
  std::int64_t dust_px = 0;
  Illumination illumination = Illumination::none;
  std::filesystem::path flat_file;
  int background_radius = 50;
  ThresholdMethod threshold = ThresholdMethod::otsu;
  double threshold_value = 128;
  int adaptive_block = 51;
  double adaptive_offset = 10;
  int connectivity = 8;
  bool fill_holes = true;
  bool exclude_border = false;
  bool split = false;
  double split_peak_fraction = 0.6;
  ExperimentMetadata experiment;  // stored in the experiment file, not used by the scan itself
};

// Reads every key above from `config` (defaults for absent ones), then config.finish():
// InputError naming the source, key, value and allowed range or choices.
ScanSettings read_scan_settings(Config& config);

}  // namespace shellfrag::imaging
