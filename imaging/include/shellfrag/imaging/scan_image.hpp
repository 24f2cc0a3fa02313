#pragma once
// One scanned image -> its fragments: the pipeline of `shellfrag scan`, callable as a library
// (image + settings in, per-image result out). Stages, each in its own file:
//
//   grey values (grey_image.hpp: BT.601 luma for colour)
//   -> illumination correction, optional (illumination.cpp)
//   -> threshold -> foreground mask (foreground_mask.cpp; threshold.hpp for Otsu)
//   -> labelling: connected components, holes filled into their fragment (labelling.cpp)
//   -> optional split of touching fragments (split_touching.cpp)
//   -> measurement per object (object_measure.cpp) and classification: dust, border, fragment.
//
// Areas are exact pixel counts (never contour areas). A fragment's mass in the paper is its
// pixel count (Wittel et al. 2005, "Experiments").
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/image_resolution.hpp"
#include "shellfrag/imaging/scan_settings.hpp"

namespace shellfrag::imaging {

enum class ObjectKind {
  fragment,  // in the sample
  dust,      // fewer pixels than the dust cut-off: counted, not in the sample
  border,    // touches the image edge and labelling.exclude_border is on: counted, not in the sample
};
std::string_view name_of(ObjectKind kind);

// One connected object of the label image. Coordinates in pixels, x = column, y = row, the
// centre of pixel (x, y) at (x, y).
struct ImageObject {
  std::int64_t label = 0;                              // 1..n, in the order of the objects' first pixel in raster order
  std::int64_t area_px = 0;                            // number of pixels (holes included when filled)
  double cx = 0, cy = 0;                               // centroid: mean x and mean y of its pixels
  int bbox_x = 0, bbox_y = 0, bbox_w = 0, bbox_h = 0;  // smallest enclosing axis-aligned box
  // Number of pixel edges between the object and anything else (other objects, background,
  // outside of the image): the length of its digital boundary in pixel units. For a w x h
  // rectangle 2 (w + h); for a digital disc about 4/pi times the Euclidean perimeter.
  std::int64_t perimeter_px = 0;
  double eq_diameter_px = 0;  // diameter of the disc of the same area: sqrt(4 area / pi)
  bool touches_border = false;
  ObjectKind kind = ObjectKind::fragment;
};

struct ImageScan {
  int width = 0, height = 0, bit_depth = 8;
  std::optional<Resolution> resolution;  // used for mm^2 (settings.dpi, else the file's)
  std::string comment;                   // the image file's comment (read_image_comment; set by the caller)
  ThresholdMethod threshold_method = ThresholdMethod::otsu;
  // The value used, with the meaning of threshold.value (dark: grey < T is foreground;
  // bright: grey > T), on the corrected grey values when an illumination correction is on;
  // Otsu gives t + 0.5 for its level t. nullopt for adaptive (local) and for
  // Otsu on an image of one grey level (a blank page: no foreground).
  std::optional<double> threshold;
  Illumination illumination = Illumination::none;
  std::int64_t foreground_px = 0;                             // pixels on the foreground side of the threshold
  std::int64_t hole_px = 0;                                   // background pixels filled into fragments
  std::int64_t objects_split = 0;                             // objects the watershed cut into two or more
  std::vector<ImageObject> objects;                           // every object, objects[i].label == i + 1
  std::vector<std::int32_t> labels;                           // width * height, row-major; 0 background, else the label
  std::vector<std::pair<std::string, double>> stage_seconds;  // wall time per stage

  // Sums over the objects of one kind (count, pixels).
  [[nodiscard]] std::int64_t count(ObjectKind kind) const;
  [[nodiscard]] std::int64_t pixels(ObjectKind kind) const;
  // All object pixels, dust and excluded ones included: foreground_px + hole_px. The image's
  // total mass.
  [[nodiscard]] std::int64_t total_px() const { return foreground_px + hole_px; }
};

// Runs the pipeline. `flat` is the blank scan when settings.illumination is flat (then
// required, same size). `name` stands for the image in messages. InputError when the flat
// does not match or a fixed threshold lies outside the image's grey range.
ImageScan scan_image(const GreyImage& image, const ScanSettings& settings, const GreyImage* flat = nullptr,
                     const std::string& name = "image");

}  // namespace shellfrag::imaging

namespace shellfrag::imaging {

// The number of threads OpenCV may use in the stages above (1 for a single-core figure;
// results do not depend on it: labels are renumbered in raster order). With Debian's
// OpenCV (TBB backend) the count can be lowered once but not raised again in a process.
void set_image_threads(int threads);

}  // namespace shellfrag::imaging
