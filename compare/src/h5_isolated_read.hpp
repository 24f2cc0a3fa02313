#pragma once
// Private to compare/src: a variable-length string attribute read in a child process.
//
// libhdf5 1.10 (Debian bookworm's) trusts the descriptor of a variable-length string (length,
// global heap collection, index) that it reads from the file: a corrupt index reads past its
// heap table and crashes the process (SIGSEGV in H5HG_read), a corrupt length makes it
// allocate up to 4 GiB first (found by fuzz_mass_sample_hdf5; h5py writes every string
// attribute this way). Neither can be checked from outside the library, so the read runs in a
// forked child, under a time limit and (without sanitizers) an address-space limit; the
// parent gets the string through a pipe, or learns that the library failed on the file.
#include <hdf5.h>

#include <optional>
#include <string>

namespace shellfrag::h5 {

// The string, or nullopt with `failure` saying how the read failed ("libhdf5 crashed on it
// (signal 11)", "libhdf5 took longer than 10 s", "libhdf5 could not read it").
std::optional<std::string> read_variable_string_isolated(hid_t attribute, hid_t memory_type, std::string& failure);

}  // namespace shellfrag::h5
