// scan(): one image (a file or a 2-D array of grey values) -> its fragment table, the pipeline
// of `shellfrag scan` (imaging/scan_image) with the same settings keys.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "config_assignments.hpp"
#include "numpy_arrays.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/scan_image.hpp"
#include "shellfrag/imaging/scan_settings.hpp"

namespace shellfrag::python {
namespace {

using imaging::GreyImage;
using imaging::ImageObject;
using imaging::ImageScan;
using imaging::ObjectKind;

// A 2-D array of grey values: uint8 (8-bit) or uint16 (16-bit), row-major after forcecast.
GreyImage grey_image_of(const py::array& array) {
  if (array.ndim() != 2) {
    throw InputError("image: expected a 2-D array of grey values, got " + std::to_string(array.ndim()) + "-D");
  }
  GreyImage image;
  image.height = static_cast<int>(array.shape(0));
  image.width = static_cast<int>(array.shape(1));
  if (image.width < 1 || image.height < 1) throw InputError("image: the array is empty");
  if (py::isinstance<py::array_t<std::uint8_t>>(array)) {
    image.bit_depth = 8;
  } else if (py::isinstance<py::array_t<std::uint16_t>>(array)) {
    image.bit_depth = 16;
  } else {
    throw InputError("image: expected grey values of dtype uint8 or uint16, got " +
                     std::string(py::str(array.dtype())));
  }
  const auto values = py::array_t<std::uint16_t, py::array::c_style | py::array::forcecast>::ensure(array);
  image.values.assign(values.data(), values.data() + values.size());
  return image;
}

py::dict scan_dict(ImageScan&& scan, bool with_labels) {
  std::vector<ImageObject> fragments;  // the sample, as the CSV lists it
  for (const auto& o : scan.objects) {
    if (o.kind == ObjectKind::fragment) fragments.push_back(o);
  }
  const double pixel_mm2 =
      scan.resolution ? scan.resolution->pixel_area_mm2() : std::numeric_limits<double>::quiet_NaN();
  py::dict table;
  table["label"] = column<std::int64_t>(fragments, [](const ImageObject& o) { return o.label; });
  table["area_px"] = column<std::int64_t>(fragments, [](const ImageObject& o) { return o.area_px; });
  table["area_mm2"] =
      column<double>(fragments, [&](const ImageObject& o) { return static_cast<double>(o.area_px) * pixel_mm2; });
  table["cx"] = column<double>(fragments, [](const ImageObject& o) { return o.cx; });
  table["cy"] = column<double>(fragments, [](const ImageObject& o) { return o.cy; });
  table["bbox_x"] = column<std::int32_t>(fragments, [](const ImageObject& o) { return o.bbox_x; });
  table["bbox_y"] = column<std::int32_t>(fragments, [](const ImageObject& o) { return o.bbox_y; });
  table["bbox_w"] = column<std::int32_t>(fragments, [](const ImageObject& o) { return o.bbox_w; });
  table["bbox_h"] = column<std::int32_t>(fragments, [](const ImageObject& o) { return o.bbox_h; });
  table["perimeter_px"] = column<std::int64_t>(fragments, [](const ImageObject& o) { return o.perimeter_px; });
  table["eq_diameter_px"] = column<double>(fragments, [](const ImageObject& o) { return o.eq_diameter_px; });
  // as bool (std::vector<bool> has no data() to hand over)
  table["touches_border"] = column<std::uint8_t>(fragments, [](const ImageObject& o) {
                              return o.touches_border;
                            }).attr("astype")(py::dtype::of<bool>());

  py::dict d;
  d["fragments"] = table;
  d["width"] = scan.width;
  d["height"] = scan.height;
  d["bit_depth"] = scan.bit_depth;
  d["dpi"] = scan.resolution ? py::make_tuple(scan.resolution->dpi_x, scan.resolution->dpi_y) : py::object(py::none());
  d["threshold_method"] = std::string(imaging::name_of(scan.threshold_method));
  d["threshold"] = scan.threshold ? py::object(py::float_(*scan.threshold)) : py::object(py::none());
  d["foreground_px"] = scan.foreground_px;
  d["hole_px"] = scan.hole_px;
  d["total_px"] = scan.total_px();
  d["dust_count"] = scan.count(ObjectKind::dust);
  d["dust_px"] = scan.pixels(ObjectKind::dust);
  d["border_count"] = scan.count(ObjectKind::border);
  d["border_px"] = scan.pixels(ObjectKind::border);
  d["objects_split"] = scan.objects_split;
  d["comment"] = scan.comment;
  d["labels"] =
      with_labels ? py::object(to_numpy(std::move(scan.labels), {scan.height, scan.width})) : py::object(py::none());
  return d;
}

}  // namespace

void add_scan(py::module_& m) {
  m.def(
      "scan_image",
      [](const py::object& image, const std::vector<std::string>& assignments, bool labels, const std::string& name) {
        Config config = Config::empty("scan settings");
        apply_assignments(config, assignments);
        const imaging::ScanSettings settings = imaging::read_scan_settings(config);
        std::optional<GreyImage> grey;
        std::string path;
        if (py::isinstance<py::array>(image)) {
          grey = grey_image_of(image.cast<py::array>());
        } else {
          path = py::str(image);
        }
        ImageScan scan;
        {
          py::gil_scoped_release unlocked;
          if (!grey) {
            grey = imaging::read_grey_image(
                path, settings.dpi ? imaging::FileResolution::ignore : imaging::FileResolution::read);
          }
          std::optional<GreyImage> flat;  // the blank scan of illumination.method = "flat"
          if (settings.illumination == imaging::Illumination::flat) {
            flat = imaging::read_grey_image(settings.flat_file, imaging::FileResolution::ignore);
          }
          scan = imaging::scan_image(*grey, settings, flat ? &*flat : nullptr, path.empty() ? name : path);
          if (!path.empty()) scan.comment = imaging::read_image_comment(path);
        }
        return scan_dict(std::move(scan), labels);
      },
      py::arg("image"), py::arg("assignments"), py::arg("labels"), py::arg("name"),
      "One image's fragments (see shellfrag.scan).");
}

}  // namespace shellfrag::python
