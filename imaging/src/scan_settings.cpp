#include "shellfrag/imaging/scan_settings.hpp"

#include "shellfrag/core/enum_names.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/image_resolution.hpp"

namespace shellfrag::imaging {
namespace {

constexpr EnumNames<Foreground, 2> foreground_names{{{"dark", Foreground::dark}, {"bright", Foreground::bright}}};
constexpr EnumNames<Illumination, 3> illumination_names{
    {{"none", Illumination::none}, {"flat", Illumination::flat}, {"background", Illumination::background}}};
constexpr EnumNames<ThresholdMethod, 3> threshold_names{
    {{"otsu", ThresholdMethod::otsu}, {"fixed", ThresholdMethod::fixed}, {"adaptive", ThresholdMethod::adaptive}}};

}  // namespace

std::string_view name_of(Foreground f) { return name_in(foreground_names, f); }
std::string_view name_of(Illumination i) { return name_in(illumination_names, i); }
std::string_view name_of(ThresholdMethod t) { return name_in(threshold_names, t); }

ScanSettings read_scan_settings(Config& config) {
  ScanSettings s;
  s.foreground = config.choose("foreground", foreground_names, s.foreground);
  if (config.contains("dpi")) {
    s.dpi = config.number("dpi", 0.0, NumberRange::closed(min_dpi, max_dpi));
  }
  s.dust_px = config.integer("dust", s.dust_px, 0, std::int64_t{1} << 40);

  s.illumination = config.choose("illumination.method", illumination_names, s.illumination);
  if (s.illumination == Illumination::flat) {
    s.flat_file = config.text("illumination.flat", "");
    if (s.flat_file.empty()) {
      throw InputError(config.source() + ": illumination.method = 'flat' needs illumination.flat (--flat FILE)");
    }
  } else if (config.contains("illumination.flat")) {
    (void)config.text("illumination.flat", "");
    throw InputError(config.source() + ": illumination.flat is given but illumination.method is '" +
                     std::string(name_of(s.illumination)) + "' (use 'flat')");
  }
  s.background_radius = static_cast<int>(config.integer("illumination.radius", s.background_radius, 1, 10000));

  s.threshold = config.choose("threshold.method", threshold_names, s.threshold);
  s.threshold_value = config.number("threshold.value", s.threshold_value, NumberRange::closed(0, 65535));
  s.adaptive_block = static_cast<int>(config.integer("threshold.block", s.adaptive_block, 3, 100001));
  if (s.adaptive_block % 2 == 0) {
    throw InputError(config.source() + ": key 'threshold.block' = " + std::to_string(s.adaptive_block) +
                     " must be odd (the window is centred on the pixel)");
  }
  s.adaptive_offset = config.number("threshold.offset", s.adaptive_offset, NumberRange::closed(0, 65535));

  s.connectivity = static_cast<int>(config.integer("labelling.connectivity", s.connectivity, 4, 8));
  if (s.connectivity != 4 && s.connectivity != 8) {
    throw InputError(config.source() + ": key 'labelling.connectivity' = " + std::to_string(s.connectivity) +
                     " must be 4 or 8");
  }
  s.fill_holes = config.boolean("labelling.fill_holes", s.fill_holes);
  s.exclude_border = config.boolean("labelling.exclude_border", s.exclude_border);
  s.split = config.boolean("split.enabled", s.split);
  s.split_peak_fraction = config.number("split.peak_fraction", s.split_peak_fraction, {0.0, 1.0, true, true});
  s.experiment = read_experiment_metadata(config);
  config.finish();
  return s;
}

}  // namespace shellfrag::imaging
