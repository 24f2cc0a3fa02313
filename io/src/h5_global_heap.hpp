#pragma once
// Private to compare/src: a guard against a libhdf5 defect that hangs a reader.
//
// Variable-length strings (h5py's default for attributes) live in the file's global heap
// collections ("GCOL"). libhdf5 1.10 (Debian bookworm's) walks a collection's objects by
// their sizes without checking them (H5HG__cache_heap_deserialize): a free-space object of
// size 0 makes the walk loop forever, and a size past the collection's end makes it read
// beyond its buffer. Newer libhdf5 checks the overrun; found here by fuzz_mass_sample_hdf5.
// So before a variable-length string is read, the collections are walked here the same way.
#include <filesystem>
#include <string>

namespace shellfrag::h5 {

// "" when every global heap collection of the file walks to its end; otherwise what is wrong
// and where ("the global heap collection at byte 6200 holds an object of size 0").
std::string global_heap_damage(const std::filesystem::path& file);

}  // namespace shellfrag::h5
