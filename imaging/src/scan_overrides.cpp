#include "shellfrag/imaging/scan_overrides.hpp"

#include <cmath>
#include <tuple>

#include "shellfrag/core/backslash_quoted.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/whole_number.hpp"
#include "shellfrag/imaging/image_resolution.hpp"

namespace shellfrag::imaging {

// The text values of the options go into the configuration as TOML basic strings (backslash_quoted).
Config scan_config(const ScanOverrides& o) {
  Config config = o.config_file.empty() ? Config::empty("command line") : Config::from_file(o.config_file);
  if (o.dpi) {
    if (!dpi_problem(*o.dpi).empty()) {
      throw UsageError("--dpi " + shortest_decimal(*o.dpi) + ": out of range, allowed " + dpi_range_text());
    }
    config.set("dpi=" + shortest_decimal(*o.dpi), "--dpi " + shortest_decimal(*o.dpi));
  }
  if (o.foreground) config.set("foreground=" + backslash_quoted(*o.foreground), "--foreground " + *o.foreground);
  if (o.threshold) {
    if (*o.threshold == "otsu" || *o.threshold == "adaptive") {
      config.set("threshold.method=" + backslash_quoted(*o.threshold), "--threshold " + *o.threshold);
    } else {
      const double t = parse_whole_number(*o.threshold).value_or(NAN);
      if (!std::isfinite(t)) {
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
    config.set("illumination.flat=" + backslash_quoted(*o.flat));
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
  if (o.loading) config.set("experiment.loading=" + backslash_quoted(*o.loading), "--loading " + *o.loading);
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

}  // namespace shellfrag::imaging
