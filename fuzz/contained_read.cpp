// Replays inputs on which fuzz_mass_sample_hdf5 crashed, hung or ran out of memory (libhdf5's
// own defects) through the public reader, `read_mass_sample(path)`, which reads HDF5 in a child
// process: each must end in a sample or one of shellfrag's errors, in this process.
//   Usage: contained_read FILE...   (prints one line per file; exit 0 when all are contained)
#include <cstdio>
#include <exception>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/errors.hpp"

int main(int argc, char** argv) {
  int escaped = 0;
  for (int k = 1; k < argc; ++k) {
    try {
      const auto sample = shellfrag::read_mass_sample(argv[k]);
      std::printf("contained (read, %zu masses): %s\n", sample.sample.masses.size(), argv[k]);
    } catch (const shellfrag::Error& e) {
      std::printf("contained (%s)\n", e.what());
    } catch (const std::exception& e) {
      std::printf("NOT CONTAINED (%s): %s\n", e.what(), argv[k]);
      ++escaped;
    }
  }
  return escaped == 0 ? 0 : 1;
}
