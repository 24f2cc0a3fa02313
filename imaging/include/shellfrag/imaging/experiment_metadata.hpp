#pragma once
// What a lab records about an experiment beside its scans, so that the model's load can be
// matched to it: how the eggs were broken and what they were. `shellfrag scan` takes it as
// options or keys of its configuration and stores it in the experiment file. Keys, units and
// ranges (each optional):
//
//   experiment.loading        "impact" (eggs dropped or hit) | "explosion" (burst from inside,
//                             the paper's pressure loading); absent: unstated
//   experiment.drop_height    [m], impact only. (0, 100]
//   experiment.hole_diameter  [mm] of the hole the eggs were emptied and filled through,
//                             explosion only. (0, 100]
//   experiment.egg_mass       [g] of one egg's shell. (0, 1000]
//   experiment.egg_length     [mm], the long axis. (0, 500]
//   experiment.egg_width      [mm], the short axis, not above the length. (0, 500]
//   experiment.eggs           the number of eggs scanned. [1, 10^6]
//
// A drop height says impact and a hole diameter says explosion when the loading is unstated;
// one that contradicts the stated loading, or both together, are refused.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "shellfrag/core/config.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::imaging {

enum class Loading { unstated, impact, explosion };
std::string_view name_of(Loading loading);  // "unstated", "impact", "explosion"

struct ExperimentMetadata {
  Loading loading = Loading::unstated;
  std::optional<double> drop_height_m;
  std::optional<double> hole_diameter_mm;
  std::optional<double> egg_mass_g;
  std::optional<double> egg_length_mm;
  std::optional<double> egg_width_mm;
  std::optional<std::int64_t> eggs;
  friend bool operator==(const ExperimentMetadata&, const ExperimentMetadata&) = default;
};

// "impact, drop height 0.3 m, egg mass 6.1 g, 20 eggs": what is stated, empty when nothing is.
std::string describe(const ExperimentMetadata& metadata);

// The keys above from `config` (InputError naming source, key and range or the contradiction).
ExperimentMetadata read_experiment_metadata(Config& config);

// As root attributes of an experiment file: `loading` (always) and, when stated,
// `drop_height_m`, `hole_diameter_mm`, `egg_mass_g`, `egg_length_mm`, `egg_width_mm`, `eggs`.
void write_experiment_metadata(h5::Group& root, const ExperimentMetadata& metadata);
// Back from those attributes; a file without them (older, or not ours) reads as unstated.
ExperimentMetadata read_experiment_metadata(const h5::Group& root);

}  // namespace shellfrag::imaging
