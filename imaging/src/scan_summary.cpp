#include "shellfrag/imaging/scan_summary.hpp"

#include <sstream>

#include "shellfrag/core/number_text.hpp"

namespace shellfrag::imaging {

std::string describe_scan(const std::string& name, const ImageScan& s) {
  std::ostringstream line;
  line << name << ": " << s.width << " x " << s.height << " px, " << s.bit_depth << "-bit, ";
  if (s.resolution) {
    line << shortest_decimal(s.resolution->dpi_x);
    if (s.resolution->dpi_y != s.resolution->dpi_x) line << " x " << shortest_decimal(s.resolution->dpi_y);
    line << " dpi (" << s.resolution->source << ")";
  } else {
    line << "no resolution (areas in px only)";
  }
  line << "; threshold " << name_of(s.threshold_method);
  if (s.threshold) {
    line << ' ' << shortest_decimal(*s.threshold);
  } else if (s.threshold_method == ThresholdMethod::otsu) {
    line << " (one grey level: no foreground)";
  }
  line << "; " << s.count(ObjectKind::fragment) << " fragments, " << s.count(ObjectKind::dust) << " dust ("
       << s.pixels(ObjectKind::dust) << " px)";
  if (s.count(ObjectKind::border) > 0) {
    line << ", " << s.count(ObjectKind::border) << " excluded at the border (" << s.pixels(ObjectKind::border)
         << " px)";
  }
  if (s.objects_split > 0) line << ", " << s.objects_split << " objects split";
  line << "; total " << s.total_px() << " px";
  return line.str();
}

std::string describe_totals(const Experiment& experiment) {
  std::ostringstream line;
  const MassSample px = pooled_sample(experiment, false);
  line << "experiment: " << experiment.images.size() << " image(s), " << px.masses.size() << " fragments, total "
       << shortest_decimal(px.total_mass) << " px (dust and excluded objects included)";
  if (experiment.every_image_has_resolution()) {
    line << ", " << shortest_decimal(pooled_sample(experiment, true).total_mass) << " mm2";
  } else {
    line << "; no mm2 sample: not every image has a resolution (give --dpi)";
  }
  return line.str();
}

}  // namespace shellfrag::imaging
