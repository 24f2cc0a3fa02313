// shellfrag convert IN -o OUT: a mass sample from any format into any other, with the
// metadata a plain list lacks (unit, total mass, resolution limit) given on the command line.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::app {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  SampleReadOptions read;
  std::string output_group = "/fragments";
  std::optional<std::string> unit;
  std::optional<double> total_mass;
  std::optional<double> resolution_limit;
  std::vector<std::string> provenance;  // "key=value"
};

void set_provenance(Provenance& provenance, const std::string& key, const std::string& value) {
  for (auto& [k, v] : provenance) {
    if (k == key) {
      v = value;
      return;
    }
  }
  provenance.emplace_back(key, value);
}

void run_convert(const ConvertOptions& options) {
  const SampleFormat output_format = output_format_for(options.output);  // usage error first
  refuse_overwriting_inputs({{"input", options.input}}, {{"-o", options.output}});
  SampleFile file = read_mass_sample(options.input, options.read);
  MassSample& sample = file.sample;
  if (options.unit) sample.unit = *options.unit;
  if (options.total_mass) {
    const double sum = sum_of_masses(sample.masses);
    if (!std::isfinite(*options.total_mass) || !total_mass_covers(*options.total_mass, sum)) {
      throw UsageError("--total-mass " + shortest_decimal(*options.total_mass) +
                       ": must be finite and at least the sum of the masses in " + options.input + " (" +
                       shortest_decimal(sum) + ")");
    }
    sample.total_mass = *options.total_mass;
  }
  if (options.resolution_limit) {
    if (!std::isfinite(*options.resolution_limit) || *options.resolution_limit < 0) {
      throw UsageError("--resolution-limit " + shortest_decimal(*options.resolution_limit) +
                       ": must be finite and >= 0");
    }
    sample.resolution_limit = *options.resolution_limit;
  }
  // Keep the whole chain when a converted file is converted again: "b.h5 (hdf5) <- a.txt (text)".
  std::string source = options.input + " (" + std::string(format_name(file.format)) + ")";
  for (const auto& [key, value] : sample.provenance) {
    if (key == "converted_from") source += " <- " + value;
  }
  set_provenance(sample.provenance, "converted_from", source);
  set_provenance(sample.provenance, "command", command_line());
  for (const auto& assignment : options.provenance) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError("--provenance '" + assignment + "': expected key=value");
    }
    set_provenance(sample.provenance, assignment.substr(0, eq), assignment.substr(eq + 1));
  }
  write_mass_sample(sample, options.output, output_format, options.output_group);
  std::cout << "wrote " << options.output << " (" << format_name(output_format) << ", " << sample.masses.size()
            << " masses)\n";
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* sub =
      app.add_subcommand("convert", "Convert a mass sample between HDF5 (.h5), CSV (.csv) and plain text (.txt)");
  sub->add_option("input", options->input, "Mass sample to read (HDF5, CSV with a mass column, or text)")->required();
  sub->add_option("-o,--output", options->output, "File to write; the extension picks the format")->required();
  sub->add_option("--unit", options->unit, "Unit of the masses (px, mm2, kg, ...)");
  sub->add_option("--total-mass", options->total_mass, "Mass of the whole body, dust included, in the unit");
  sub->add_option("--resolution-limit", options->resolution_limit,
                  "Smallest resolved mass (dust cut-off, one node's mass), in the unit");
  sub->add_option("--provenance", options->provenance, "Add provenance KEY=VALUE (repeatable)");
  sub->add_option("--group", options->read.hdf5_group, "HDF5 group to read the sample from")->capture_default_str();
  sub->add_option("--output-group", options->output_group, "HDF5 group to write the sample to")->capture_default_str();
  sub->add_option("--column", options->read.csv_column, "CSV column holding the masses")->capture_default_str();
  sub->callback([options] { run_convert(*options); });
}

}  // namespace shellfrag::app
