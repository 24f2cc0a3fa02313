#pragma once
// The image files of an experiment from what the user named: files and folders.
#include <filesystem>
#include <string>
#include <vector>

namespace shellfrag::imaging {

struct ImageInputs {
  std::vector<std::filesystem::path> files;  // in the order given; a folder's sorted by name
  std::vector<std::string> notes;            // "skipped 2 non-image files in scans/"
};

// True for the extensions scan reads: .png .tif .tiff .jpg .jpeg .bmp (any case).
bool has_image_extension(const std::filesystem::path& path);

// A named file is used as it is (and rejected later if it is not an image). A folder
// contributes its regular files with an image extension, not recursing, sorted by file name
// (byte order) so that a run is reproducible; hidden files (".name") and other files are
// skipped and counted in `notes`. InputError for a missing path, a folder without images, or
// a file named twice (its fragments would be counted twice).
ImageInputs collect_image_inputs(const std::vector<std::string>& arguments);

}  // namespace shellfrag::imaging
