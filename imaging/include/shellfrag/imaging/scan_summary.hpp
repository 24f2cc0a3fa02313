#pragma once
// What `shellfrag scan` prints: one line per scanned image and one for the experiment's totals.
#include <string>

#include "shellfrag/imaging/experiment.hpp"
#include "shellfrag/imaging/scan_image.hpp"

namespace shellfrag::imaging {

// "NAME: W x H px, 8-bit, 600 dpi (file); threshold otsu 127; 12 fragments, 3 dust (40 px); total ... px"
std::string describe_scan(const std::string& name, const ImageScan& scan);

// "experiment: 3 image(s), 1955 fragments, total ... px (...), ... mm2" (or why there is no mm2 sample)
std::string describe_totals(const Experiment& experiment);

}  // namespace shellfrag::imaging
