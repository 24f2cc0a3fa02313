#include "shellfrag/match/shell_fractions.hpp"

#include <algorithm>
#include <cmath>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::match {

namespace {

ShellFractions divided(std::span<const double> masses, double total, double limit) {
  ShellFractions s;
  s.fractions.reserve(masses.size());
  for (const double m : masses) s.fractions.push_back(m / total);
  const double smallest = masses.empty() ? 0.0 : *std::min_element(masses.begin(), masses.end());
  s.resolution = (limit > 0 ? limit : smallest) / total;
  return s;
}

}  // namespace

ShellFractions shell_fractions(const MassSample& sample, const std::string& where) {
  if (!(sample.total_mass > 0) || !std::isfinite(sample.total_mass)) {
    throw InputError(where + ": the sample states no total mass (fractions of the shell need it)");
  }
  return divided(sample.masses, sample.total_mass, sample.resolution_limit);
}

std::vector<ShellFractions> experiment_shells(const imaging::ExperimentRecord& e, const std::string& path) {
  std::vector<ShellFractions> shells;
  const auto& images = e.images;
  if (!images.empty()) {
    if (e.metadata.eggs && static_cast<std::size_t>(*e.metadata.eggs) != images.size()) {
      throw InputError(path + ": states " + std::to_string(*e.metadata.eggs) + " eggs in " +
                       std::to_string(images.size()) +
                       " images; match needs one image per egg (which images make one egg is not recorded)");
    }
    for (const auto& image : images) {
      if (!(image.total_px > 0)) throw InputError(path + ": image " + image.name + " states no total_px");
      if (image.masses.empty() && image.fragments > 0) {
        throw InputError(path + ": image " + image.name + " lists " + std::to_string(image.fragments) +
                         " fragments but holds no masses (/images/" + image.name + "/area_px)");
      }
      shells.push_back(divided(image.masses, image.total_px, e.sample.resolution_limit));
    }
  } else {
    shells.push_back(shell_fractions(e.sample, path));
  }
  const bool any = std::any_of(shells.begin(), shells.end(), [](const auto& s) { return !s.fractions.empty(); });
  if (!any) throw InputError(path + ": the experiment holds no fragment");
  return shells;
}

double common_cut(std::span<const ShellFractions> a, std::span<const ShellFractions> b) {
  double cut = 0.0;
  for (const auto& s : a) cut = std::max(cut, s.resolution);
  for (const auto& s : b) cut = std::max(cut, s.resolution);
  return cut;
}

}  // namespace shellfrag::match
