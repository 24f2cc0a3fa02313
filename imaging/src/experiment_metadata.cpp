#include "shellfrag/imaging/experiment_metadata.hpp"

#include <array>
#include <span>
#include <string>
#include <utility>

#include "shellfrag/core/enum_names.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::imaging {
namespace {

// (A file may say "unstated"; a configuration states one of the others.)
constexpr EnumNames<Loading, 3> loading_names{
    {{"unstated", Loading::unstated}, {"impact", Loading::impact}, {"explosion", Loading::explosion}}};
constexpr std::span<const EnumNames<Loading, 3>::value_type> stated_loadings = std::span(loading_names).subspan<1>();

std::optional<double> optional_number(Config& config, std::string_view key, double lo, double hi) {
  if (!config.contains(key)) return std::nullopt;
  return config.number(key, 0.0, {lo, hi, true, false});  // (lo, hi]
}

// The optional number attributes, by name and member (one table for writing and reading).
constexpr std::array<std::pair<std::string_view, std::optional<double> ExperimentMetadata::*>, 5> number_attributes{{
    {"drop_height_m", &ExperimentMetadata::drop_height_m},
    {"hole_diameter_mm", &ExperimentMetadata::hole_diameter_mm},
    {"egg_mass_g", &ExperimentMetadata::egg_mass_g},
    {"egg_length_mm", &ExperimentMetadata::egg_length_mm},
    {"egg_width_mm", &ExperimentMetadata::egg_width_mm},
}};

}  // namespace

std::string_view name_of(Loading loading) { return name_in(loading_names, loading); }

std::string describe(const ExperimentMetadata& m) {
  std::string out = m.loading == Loading::unstated ? "" : std::string(name_of(m.loading));
  const auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (m.drop_height_m) add("drop height " + shortest_decimal(*m.drop_height_m) + " m");
  if (m.hole_diameter_mm) add("hole diameter " + shortest_decimal(*m.hole_diameter_mm) + " mm");
  if (m.egg_mass_g) add("egg mass " + shortest_decimal(*m.egg_mass_g) + " g");
  if (m.egg_length_mm) add("egg length " + shortest_decimal(*m.egg_length_mm) + " mm");
  if (m.egg_width_mm) add("egg width " + shortest_decimal(*m.egg_width_mm) + " mm");
  if (m.eggs) add(std::to_string(*m.eggs) + (*m.eggs == 1 ? " egg" : " eggs"));
  return out;
}

ExperimentMetadata read_experiment_metadata(Config& config) {
  ExperimentMetadata m;
  if (config.contains("experiment.loading")) {
    m.loading = config.choose("experiment.loading", stated_loadings, Loading::impact);
  }
  m.drop_height_m = optional_number(config, "experiment.drop_height", 0, 100);
  m.hole_diameter_mm = optional_number(config, "experiment.hole_diameter", 0, 100);
  m.egg_mass_g = optional_number(config, "experiment.egg_mass", 0, 1000);
  m.egg_length_mm = optional_number(config, "experiment.egg_length", 0, 500);
  m.egg_width_mm = optional_number(config, "experiment.egg_width", 0, 500);
  if (config.contains("experiment.eggs")) m.eggs = config.integer("experiment.eggs", 1, 1, 1000000);

  const std::string& source = config.source();
  if (m.drop_height_m && m.hole_diameter_mm) {
    throw InputError(source +
                     ": experiment.drop_height and experiment.hole_diameter exclude each other "
                     "(an impact is dropped, an explosion is filled through a hole)");
  }
  if (m.drop_height_m && m.loading == Loading::explosion) {
    throw InputError(source + ": experiment.drop_height is given but experiment.loading is 'explosion'");
  }
  if (m.hole_diameter_mm && m.loading == Loading::impact) {
    throw InputError(source + ": experiment.hole_diameter is given but experiment.loading is 'impact'");
  }
  if (m.drop_height_m) m.loading = Loading::impact;
  if (m.hole_diameter_mm) m.loading = Loading::explosion;
  if (m.egg_length_mm && m.egg_width_mm && *m.egg_width_mm > *m.egg_length_mm) {
    throw InputError(source + ": experiment.egg_width = " + shortest_decimal(*m.egg_width_mm) +
                     " mm is above experiment.egg_length = " + shortest_decimal(*m.egg_length_mm) + " mm");
  }
  return m;
}

void write_experiment_metadata(h5::Group& root, const ExperimentMetadata& m) {
  root.set_attribute("loading", name_of(m.loading));
  for (const auto& [name, member] : number_attributes) {
    if (m.*member) root.set_attribute(name, *(m.*member));
  }
  if (m.eggs) root.set_attribute("eggs", *m.eggs);
}

ExperimentMetadata read_experiment_metadata(const h5::Group& root) {
  ExperimentMetadata m;
  const std::string loading = root.string_attribute("loading").value_or("unstated");
  m.loading = value_in(loading_names, loading).value_or(Loading::unstated);
  for (const auto& [name, member] : number_attributes) m.*member = root.number_attribute(name);
  if (const auto eggs = root.number_attribute("eggs")) m.eggs = static_cast<std::int64_t>(*eggs);
  return m;
}

}  // namespace shellfrag::imaging
