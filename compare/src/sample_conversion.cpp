#include "shellfrag/compare/sample_conversion.hpp"

#include <cmath>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

void set_provenance(Provenance& provenance, const std::string& key, const std::string& value) {
  for (auto& [k, v] : provenance) {
    if (k == key) {
      v = value;
      return;
    }
  }
  provenance.emplace_back(key, value);
}

ConvertedSample convert_sample(const SampleConversion& c) {
  const SampleFormat output_format = output_format_for(c.output);  // usage error first
  refuse_overwriting_inputs({{"input", c.input}}, {{"-o", c.output}});
  SampleFile file = read_mass_sample(c.input, c.read);
  MassSample& sample = file.sample;
  if (c.unit) sample.unit = *c.unit;
  if (c.total_mass) {
    const double sum = sum_of_masses(sample.masses);
    if (!std::isfinite(*c.total_mass) || !total_mass_covers(*c.total_mass, sum)) {
      throw UsageError("--total-mass " + shortest_decimal(*c.total_mass) +
                       ": must be finite and at least the sum of the masses in " + c.input + " (" +
                       shortest_decimal(sum) + ")");
    }
    sample.total_mass = *c.total_mass;
  }
  if (c.resolution_limit) {
    if (!std::isfinite(*c.resolution_limit) || *c.resolution_limit < 0) {
      throw UsageError("--resolution-limit " + shortest_decimal(*c.resolution_limit) + ": must be finite and >= 0");
    }
    sample.resolution_limit = *c.resolution_limit;
  }
  // Keep the whole chain when a converted file is converted again: "b.h5 (hdf5) <- a.txt (text)".
  std::string source = c.input + " (" + std::string(format_name(file.format)) + ")";
  for (const auto& [key, value] : sample.provenance) {
    if (key == "converted_from") source += " <- " + value;
  }
  set_provenance(sample.provenance, "converted_from", source);
  set_provenance(sample.provenance, "command", c.command);
  for (const auto& assignment : c.provenance) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("--provenance '" + assignment + "': expected key=value");
    }
    set_provenance(sample.provenance, assignment.substr(0, eq), assignment.substr(eq + 1));
  }
  write_mass_sample(sample, c.output, output_format, c.output_group);
  return {output_format, sample.masses.size()};
}

}  // namespace shellfrag
