#pragma once
// Reading an experiment back: the file `shellfrag scan -o` writes (layout in experiment.hpp),
// or any other mass sample (HDF5, CSV, text) as an experiment without images. The one reader
// of that layout, for the report, `shellfrag match` and Python.
#include <cstdint>
#include <string>
#include <vector>

#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/imaging/experiment_metadata.hpp"

namespace shellfrag::imaging {

// One scanned image of the experiment as its file states it.
struct ScannedImageRecord {
  std::string name;  // unique in the experiment (its overlay is NAME.overlay.png)
  std::string file;  // as scan was given it
  std::int64_t fragments = 0, dust_count = 0;
  double dpi = 0;              // 0 when the image had none
  std::vector<double> masses;  // its fragments' pixel masses (/images/NAME/area_px); empty if not stored
  double total_px = 0;         // its total mass, dust included (@total_px); 0 if not stored
};

struct ExperimentRecord {
  MassSample sample;                       // /fragments, or the whole sample of another file
  std::vector<ScannedImageRecord> images;  // in scan order; empty for a plain mass sample
  std::string written_by;                  // the shellfrag version; empty for a foreign file
  std::string command;                     // the scan's command line, when stored
  std::string settings;                    // the scan settings (TOML), when stored
  bool synthetic = false;                  // a render-scan page, or a sample marked synthetic
  ExperimentMetadata metadata;             // what the lab stated (unstated for a plain sample)
};

// InputError naming the file when it cannot be read as a mass sample.
ExperimentRecord read_experiment_file(const std::string& path);

}  // namespace shellfrag::imaging
