// shellfrag convert IN -o OUT: a mass sample from any format into any other, with the
// metadata a plain list lacks (unit, total mass, resolution limit) given on the command line.
#include <iostream>
#include <memory>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/compare/sample_conversion.hpp"

namespace shellfrag::app {
namespace {

void run_convert(SampleConversion conversion) {
  conversion.command = command_line();
  const ConvertedSample written = convert_sample(conversion);
  std::cout << "wrote " << conversion.output << " (" << format_name(written.format) << ", " << written.masses
            << " masses)\n";
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto options = std::make_shared<SampleConversion>();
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
