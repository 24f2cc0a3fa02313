#include "shellfrag/imaging/scan_settings.hpp"

#include <array>
#include <utility>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/image_resolution.hpp"

namespace shellfrag::imaging {
namespace {

// Name <-> value, one table per choice.
template <typename E, std::size_t N>
using Names = std::array<std::pair<std::string_view, E>, N>;

constexpr Names<Foreground, 2> foreground_names{{{"dark", Foreground::dark}, {"bright", Foreground::bright}}};
constexpr Names<Illumination, 3> illumination_names{
    {{"none", Illumination::none}, {"flat", Illumination::flat}, {"background", Illumination::background}}};
constexpr Names<ThresholdMethod, 3> threshold_names{
    {{"otsu", ThresholdMethod::otsu}, {"fixed", ThresholdMethod::fixed}, {"adaptive", ThresholdMethod::adaptive}}};

template <typename E, std::size_t N>
std::string_view name_in(const Names<E, N>& names, E value) {
  for (const auto& [name, v] : names) {
    if (v == value) return name;
  }
  return "?";
}

template <typename E, std::size_t N>
E choose(Config& config, std::string_view key, const Names<E, N>& names, E fallback) {
  std::vector<std::string> allowed;
  for (const auto& [name, v] : names) allowed.emplace_back(name);
  const std::string chosen = config.choice(key, std::string(name_in(names, fallback)), allowed);
  for (const auto& [name, v] : names) {
    if (name == chosen) return v;
  }
  return fallback;
}

}  // namespace

std::string_view name_of(Foreground f) { return name_in(foreground_names, f); }
std::string_view name_of(Illumination i) { return name_in(illumination_names, i); }
std::string_view name_of(ThresholdMethod t) { return name_in(threshold_names, t); }

ScanSettings read_scan_settings(Config& config) {
  ScanSettings s;
  s.foreground = choose(config, "foreground", foreground_names, s.foreground);
  if (config.contains("dpi")) {
    s.dpi = config.number("dpi", 0.0, NumberRange::closed(min_dpi, max_dpi));
  }
  s.dust_px = config.integer("dust", s.dust_px, 0, std::int64_t{1} << 40);

  s.illumination = choose(config, "illumination.method", illumination_names, s.illumination);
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

  s.threshold = choose(config, "threshold.method", threshold_names, s.threshold);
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
