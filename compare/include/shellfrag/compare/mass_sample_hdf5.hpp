#pragma once
// The HDF5 layout of a mass sample (see mass_sample_io.hpp), on an open group, so that run
// files and experiment files embed their `/fragments` sample with the same code.
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag {

// Writes dataset `mass`, the attributes and the `provenance` subgroup into `group`.
void write_mass_sample(h5::Group& group, const MassSample& sample);

// Reads what write_mass_sample wrote; missing attributes get the defaults of a foreign file
// (unit empty, total_mass = sum, resolution_limit 0). `total_mass_stated` tells which.
MassSample read_mass_sample(const h5::Group& group, bool* total_mass_stated = nullptr);

}  // namespace shellfrag
