// libFuzzer harness: the text and CSV mass-sample readers (compare/mass_sample_text). The input
// is read as a text sample (one mass per line) and as a CSV (a `mass` column). A sample that is
// read must also survive its own round trip: written in the same format and read back, it
// gives the same masses (bit for bit), total, unit, resolution limit and provenance.
#include <string>

#include "fuzz_support.hpp"
#include "shellfrag/compare/mass_sample_io.hpp"

namespace {

using namespace shellfrag;

bool same_sample(const MassSample& a, const MassSample& b) {
  return a.masses == b.masses && a.total_mass == b.total_mass && a.unit == b.unit &&
         a.resolution_limit == b.resolution_limit && a.provenance == b.provenance;
}

void read_and_round_trip(const std::uint8_t* data, std::size_t size, const char* name, SampleFormat format) {
  const auto path = fuzz::scratch_file(name, data, size);
  fuzz::expect_only_shellfrag_errors([&] {
    const SampleFile first = read_mass_sample(path);
    if (first.format != format)
      fuzz::finding(std::string(name) + " was read as " + std::string(format_name(first.format)));
    const auto copy = fuzz::scratch_folder() / (std::string("again-") + name);
    write_mass_sample(first.sample, copy, format);
    const SampleFile second = read_mass_sample(copy);
    if (!same_sample(first.sample, second.sample)) {
      fuzz::finding(std::string(name) + ": the sample changed in its own round trip");
    }
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An input that starts with the HDF5 signature goes to the HDF5 reader (its own harness).
  static constexpr unsigned char hdf5_signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1A, '\n'};
  if (size >= 8 && std::equal(hdf5_signature, hdf5_signature + 8, data)) return 0;
  read_and_round_trip(data, size, "sample.txt", SampleFormat::text);
  read_and_round_trip(data, size, "sample.csv", SampleFormat::csv);
  return 0;
}
