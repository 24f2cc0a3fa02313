#pragma once
// A mass sample from any format into any other (shellfrag convert), with the metadata a plain
// list lacks (unit, total mass, resolution limit) given beside it, and provenance that keeps
// the whole chain when a converted file is converted again.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "shellfrag/compare/mass_sample_io.hpp"

namespace shellfrag {

struct SampleConversion {
  std::string input, output;  // the output's extension picks its format
  SampleReadOptions read;
  std::string output_group = "/fragments";
  std::optional<std::string> unit;
  std::optional<double> total_mass;        // at least the sum of the masses
  std::optional<double> resolution_limit;  // finite, >= 0
  std::vector<std::string> provenance;     // "key=value", added after converted_from and command
  std::string command;                     // the command line, stored as provenance
};

struct ConvertedSample {
  SampleFormat format = SampleFormat::hdf5;  // of the output
  std::size_t masses = 0;
};

// Reads, amends and writes the sample. UsageError (naming --total-mass, --resolution-limit,
// --provenance) for a bad value, an unknown output extension or an output that is the input;
// InputError from reading or writing.
ConvertedSample convert_sample(const SampleConversion& conversion);

// Sets `key` in place when present (keeping its position), else appends it.
void set_provenance(Provenance& provenance, const std::string& key, const std::string& value);

}  // namespace shellfrag
