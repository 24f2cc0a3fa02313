#include "shellfrag/compare/mass_sample_hdf5.hpp"

#include "mass_check.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

void write_mass_sample(h5::Group& group, const MassSample& sample) {
  group.write("mass", std::span<const double>(sample.masses));
  group.set_attribute("unit", std::string_view(sample.unit));
  group.set_attribute("total_mass", sample.total_mass);
  group.set_attribute("resolution_limit", sample.resolution_limit);
  h5::Group provenance = group.create_group("provenance");
  for (const auto& [key, value] : sample.provenance) provenance.set_attribute(key, std::string_view(value));
}

MassSample read_mass_sample(const h5::Group& group, bool* total_mass_stated) {
  const std::string where = group.file_name() + ":" + group.path() + "/mass";
  if (!group.has("mass")) throw InputError(where + ": no dataset 'mass' (not a fragment-mass sample?)");
  if (group.shape("mass").size() != 1) throw InputError(where + ": dataset must be one-dimensional");
  MassSample sample;
  sample.masses = group.read_doubles("mass");
  for (std::size_t i = 0; i < sample.masses.size(); ++i) {
    const std::string problem = mass_problem(sample.masses[i]);
    if (!problem.empty()) {
      throw InputError(where + "[" + std::to_string(i) + "] = " + shortest_decimal(sample.masses[i]) + " " + problem);
    }
  }
  sample.unit = group.string_attribute("unit").value_or("");
  const auto total = group.number_attribute("total_mass");
  sample.total_mass = total.value_or(sum_of_masses(sample.masses));
  if (total_mass_stated != nullptr) *total_mass_stated = total.has_value();
  sample.resolution_limit = group.number_attribute("resolution_limit").value_or(0.0);
  if (group.has("provenance")) {
    const h5::Group provenance = group.open_group("provenance");
    for (const auto& key : provenance.attribute_names()) {
      sample.provenance.emplace_back(key, provenance.string_attribute(key).value_or(""));
    }
  }
  validate(sample, group.file_name() + ":" + group.path());
  return sample;
}

}  // namespace shellfrag
