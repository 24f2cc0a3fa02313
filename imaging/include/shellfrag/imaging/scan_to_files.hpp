#pragma once
// A whole scan of `shellfrag scan`: every image labelled with the settings, and the experiment
// file (HDF5), the fragment table (CSV) and one QC overlay per image written together, all or
// none, so that a failure on the tenth image leaves no half experiment behind.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "shellfrag/imaging/experiment.hpp"
#include "shellfrag/imaging/scan_image.hpp"
#include "shellfrag/imaging/scan_overrides.hpp"

namespace shellfrag::imaging {

struct ScanRequest {
  std::vector<std::string> inputs;  // image files or folders of them
  ScanOverrides settings;
  std::string experiment_file, csv_file, overlay_dir;  // "": not written (named -o, --csv, --overlay)
  std::string command;                                 // the command line, stored in the experiment
};

struct ScanResult {
  Experiment experiment;           // the label images dropped
  std::vector<std::string> notes;  // what collecting the inputs skipped (collect_image_inputs)
  std::size_t overlays = 0;        // overlay images written
};

// Called after each image is scanned, with its file name (to print progress as it goes).
using ScannedImageCallback = std::function<void(const std::string& file, const ImageScan& scan)>;

// The destinations are checked before any image is read (a mistyped -o does not cost a whole
// scan); inputs are never overwritten. UsageError for a bad option, InputError for an
// unreadable image or unwritable output; an overlay folder made by this call is removed again
// when it fails.
ScanResult scan_to_files(const ScanRequest& request, const ScannedImageCallback& on_image);

}  // namespace shellfrag::imaging
