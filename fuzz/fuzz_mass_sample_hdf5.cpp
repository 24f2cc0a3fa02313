// libFuzzer harness: the HDF5 mass-sample reader (compare/mass_sample_hdf5 over io/h5),
// which `fit`, `info`, `convert` and `report` use on files from any tool. The input is the
// bytes of an HDF5 file; the seeds are files that shellfrag and h5py write.
//
// The harness reads in this process (`read_mass_sample` of an opened group, what the public
// reader does in its child process), so that libFuzzer sees the coverage. libhdf5's own crashes
// on corrupt files therefore end the input here; scripts/fuzz.sh runs this harness with
// -fork=1 -ignore_crashes=1 and replays every such input through the public reader with
// contained_read, which must turn each into a one-line error. After each input, accepted or
// refused, no HDF5 object may be left open: every handle of io/h5 closes on every path.
#include <hdf5.h>

#include <string>

#include "fuzz_support.hpp"
#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/io/h5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = shellfrag::fuzz::scratch_file("sample.h5", data, size);
  shellfrag::fuzz::expect_only_shellfrag_errors([&] {
    const shellfrag::h5::File file = shellfrag::h5::File::open_read(path);
    (void)file.string_attribute("written_by");
    bool stated = false;
    (void)shellfrag::read_mass_sample(file.open_group("/fragments"), &stated);
  });
  if (const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); open != 0) {
    shellfrag::fuzz::finding(std::to_string(open) + " HDF5 objects left open after reading the input");
  }
  return 0;
}
