#pragma once
// Reading and writing fragment-mass samples in three formats (README "Fragment-mass sample formats"):
//
//  hdf5  group /fragments (by default) holding dataset `mass` (float64, one per fragment) with
//        attributes `unit`, `total_mass`, `resolution_limit`; its subgroup `provenance` holds
//        one string attribute per provenance key. The root carries `written_by` and
//        `shellfrag_kind` = "mass_sample".
//  text  one number per line; blank lines and `#` comments ignored (also after a number).
//  csv   a header row naming a `mass` column (any other columns ignored), then one row per
//        fragment; `#` comment lines and blank lines ignored.
//
// Text and CSV take data from any source. The files shellfrag writes start with a comment
// header ("# shellfrag mass sample", then "# key: value" lines for written_by, unit,
// total_mass, resolution_limit and "provenance.KEY"), which the readers parse back, so every
// format round-trips the whole sample. Without that header, unit is empty, total_mass is the
// sum of the masses and resolution_limit is 0.
//
// Writers go through AtomicFile: the result appears under its name complete or not at all.
#include <filesystem>
#include <string>
#include <string_view>

#include "shellfrag/compare/mass_sample.hpp"

namespace shellfrag {

enum class SampleFormat { hdf5, text, csv };

std::string_view format_name(SampleFormat format);  // "hdf5", "text", "csv"

// The format to write to `path`, from its extension: .h5/.hdf5 -> hdf5, .csv -> csv,
// .txt/.dat -> text. UsageError for anything else, naming the extensions allowed.
SampleFormat output_format_for(const std::filesystem::path& path);

// The format of an existing file: HDF5 by its signature, otherwise csv for .csv, else text.
SampleFormat detect_format(const std::filesystem::path& path);

struct SampleReadOptions {
  std::string hdf5_group = "/fragments";  // where the sample sits in an HDF5 file
  std::string csv_column = "mass";        // the column holding the masses in a CSV file
};

struct SampleFile {
  MassSample sample;
  SampleFormat format = SampleFormat::text;
  std::string written_by;          // the shellfrag version that wrote it; empty if another tool
  bool total_mass_stated = false;  // false: the file gave none, total_mass = sum of masses
};

// Throws InputError naming the file, and the line (text, csv) or dataset (hdf5) at fault:
// missing file, non-numeric, NaN, infinite, zero or negative entries, truncated or corrupt
// HDF5, a CSV without the mass column.
SampleFile read_mass_sample(const std::filesystem::path& path, const SampleReadOptions& options = {});

// Validates, then writes atomically. `hdf5_group` is where the sample goes in an HDF5 file.
void write_mass_sample(const MassSample& sample, const std::filesystem::path& path, SampleFormat format,
                       std::string_view hdf5_group = "/fragments");

}  // namespace shellfrag
