// shellfrag info FILE: what a file holds (kind, format, count, unit, total mass, provenance).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "shellfrag/compare/mass_range.hpp"
#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::app {
namespace {

struct InfoOptions {
  std::string file;
  SampleReadOptions read;
};

std::string number(double x) { return significant(x, 10); }

std::string percent(double fraction) { return significant(100.0 * fraction, 4) + "%"; }

std::string with_unit(double x, const std::string& unit) { return unit.empty() ? number(x) : number(x) + " " + unit; }

void print_sample(const InfoOptions& options, const SampleFile& file) {
  const MassSample& s = file.sample;
  std::cout << "file: " << options.file << '\n';
  std::cout << "kind: fragment-mass sample (" << format_name(file.format);
  if (file.format == SampleFormat::hdf5) std::cout << ", group " << options.read.hdf5_group;
  std::cout << ")\n";
  std::cout << "written by: " << (file.written_by.empty() ? "(another tool)" : file.written_by) << '\n';
  std::cout << "count: " << s.masses.size() << '\n';
  std::cout << "unit: " << (s.unit.empty() ? "(not stated)" : s.unit) << '\n';
  std::cout << "total mass: " << with_unit(s.total_mass, s.unit)
            << (file.total_mass_stated ? "" : " (not stated in the file: sum of the masses)") << '\n';
  std::cout << "resolution limit: "
            << (s.resolution_limit > 0 ? with_unit(s.resolution_limit, s.unit) : std::string("(not stated)")) << '\n';
  if (!s.masses.empty()) {
    const MassRange m = mass_range(s.masses);
    std::cout << "masses: min " << number(m.min) << ", median " << number(m.median) << ", max " << number(m.max)
              << ", sum " << number(m.sum);
    if (s.total_mass > 0) std::cout << " (" << percent(m.sum / s.total_mass) << " of total)";
    std::cout << '\n';
    std::cout << "values: " << (is_integer_valued(s.masses) ? "integers (discrete data)" : "real (continuous data)")
              << '\n';
  }
  std::cout << "provenance:" << (s.provenance.empty() ? " (none)" : "") << '\n';
  for (const auto& [key, value] : s.provenance) std::cout << "  " << key << ": " << value << '\n';
}

void print_image(const std::string& path) {
  const imaging::GreyImage image = imaging::read_grey_image(path);
  std::cout << "file: " << path << '\n';
  std::cout << "kind: image, " << image.width << " x " << image.height << " px, " << image.bit_depth << "-bit, "
            << (image.source_channels == 1 ? "grey" : "colour (read as grey, BT.601 luma)") << '\n';
}

void run_info(const InfoOptions& options) {
  require_regular_file(options.file);
  // An HDF5 file is opened only by the sample reader, in its child process (libhdf5 crashes on
  // some corrupt files); its error names the groups there are when --group is wrong.
  if (!h5::has_hdf5_signature(options.file) && imaging::looks_like_image(options.file)) {
    print_image(options.file);
    return;
  }
  print_sample(options, read_mass_sample(options.file, options.read));
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Print what a file holds: a mass sample (HDF5, CSV, text) or an image");
  sub->add_option("file", options->file, "The file to describe")->required();
  sub->add_option("--group", options->read.hdf5_group, "HDF5 group holding the sample")->capture_default_str();
  sub->add_option("--column", options->read.csv_column, "CSV column holding the masses")->capture_default_str();
  sub->callback([options] { run_info(*options); });
}

}  // namespace shellfrag::app
