#pragma once
// Work on untrusted files run in a forked child process (io/h5 and compare's HDF5 sample reader).
//
// libhdf5 1.10 (Debian bookworm's) trusts what a file says: fuzz_mass_sample_hdf5 found a
// corrupt heap index that crashes it (SIGSEGV in H5HG_read), a corrupt string length that makes
// it allocate 4 GiB, a heap that makes it loop forever, and a corrupt object header that makes
// it use freed memory (H5O__msg_iterate_real). Such defects cannot be checked from outside the
// library, so a reader of files from other tools runs in a child, under a time limit and
// (without sanitizers) an address-space limit, and hands its result to the parent as bytes.
#include <functional>
#include <string>

namespace shellfrag {

// Runs `work` in a child and returns the bytes it returned. A shellfrag::Error thrown in the
// child is rethrown here as an InputError with the same message; a child that crashes, runs
// past the time limit or runs out of its memory gives InputError("WHAT: libhdf5 crashed on it
// (signal 11); a corrupt file?" and the like).
std::string run_isolated(const std::function<std::string()>& work, const std::string& what);

}  // namespace shellfrag
