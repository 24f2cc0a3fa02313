#include "shellfrag/imaging/scan_image.hpp"

#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <opencv2/core.hpp>

#include "cv_image.hpp"
#include "pipeline_stages.hpp"
#include "shellfrag/core/enum_names.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/memory_budget.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::imaging {
namespace {

class StageClock {
 public:
  explicit StageClock(std::vector<std::pair<std::string, double>>& out) : out_(out) {}
  void lap(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    out_.emplace_back(stage, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }

 private:
  std::vector<std::pair<std::string, double>>& out_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Asks the kernel to back a large, not yet touched buffer with 2 MiB pages. Faulting in
// the 140 MB label image of an A4 scan page by page costs about 0.5 s in the VMs we run on
// (bench_scan), with huge pages a few hundredths. Only advice: ignored where unsupported.
void advise_huge_pages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace

std::string_view name_of(ObjectKind kind) {
  constexpr EnumNames<ObjectKind, 3> names{
      {{"fragment", ObjectKind::fragment}, {"dust", ObjectKind::dust}, {"border", ObjectKind::border}}};
  return name_in(names, kind);
}

std::int64_t ImageScan::count(ObjectKind kind) const {
  std::int64_t n = 0;
  for (const auto& o : objects) n += o.kind == kind ? 1 : 0;
  return n;
}

std::int64_t ImageScan::pixels(ObjectKind kind) const {
  std::int64_t n = 0;
  for (const auto& o : objects) n += o.kind == kind ? o.area_px : 0;
  return n;
}

ImageScan scan_image(const GreyImage& image, const ScanSettings& settings, const GreyImage* flat,
                     const std::string& name) {
  // The working set beyond the grey values: the illumination-corrected copy, the mask, the
  // 32-bit label image and OpenCV's buffers. Measured: `scan` of a 2622 x 2736 px page peaks
  // at 119 MB resident, about 16.5 bytes per pixel with the 2 of the grey values.
  constexpr double scan_bytes_per_pixel = 14.5;
  const double pixel_count = static_cast<double>(image.width) * static_cast<double>(image.height);
  require_memory(pixel_count * scan_bytes_per_pixel,
                 name + ": scanning " + std::to_string(image.width) + " x " + std::to_string(image.height) + " px");
  ImageScan scan;
  StageClock clock(scan.stage_seconds);
  scan.width = image.width;
  scan.height = image.height;
  scan.bit_depth = image.bit_depth;
  scan.threshold_method = settings.threshold;
  scan.illumination = settings.illumination;
  scan.resolution = image.resolution;
  if (settings.dpi) scan.resolution = Resolution{*settings.dpi, *settings.dpi, "--dpi"};
  const int max_value = (1 << image.bit_depth) - 1;
  if (settings.threshold == ThresholdMethod::fixed && settings.threshold_value > max_value) {
    throw InputError(name + ": threshold " + shortest_decimal(settings.threshold_value) + " lies outside the " +
                     std::to_string(image.bit_depth) + "-bit grey range [0, " + std::to_string(max_value) + "]");
  }

  cv::Mat grey = as_mat(image);
  cv::Mat flat_mat;
  if (settings.illumination == Illumination::flat) {
    if (flat == nullptr) throw InputError(name + ": illumination 'flat' needs a blank scan");
    if (flat->width != image.width || flat->height != image.height) {
      throw InputError(name + ": is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                       " px but the flat " + settings.flat_file.string() + " is " + std::to_string(flat->width) +
                       " x " + std::to_string(flat->height));
    }
    flat_mat = as_mat(*flat);
  }
  grey = correct_illumination(grey, settings.illumination, settings.foreground, settings.background_radius,
                              flat_mat.empty() ? nullptr : &flat_mat, max_value);
  clock.lap("illumination");

  cv::Mat mask = foreground_mask(grey, settings, max_value, scan.threshold);
  scan.foreground_px = cv::countNonZero(mask);
  clock.lap("threshold");

  // The label image lives in scan.labels; OpenCV writes into it in place.
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  scan.labels.reserve(pixels);
  advise_huge_pages(scan.labels.data(), pixels * sizeof(std::int32_t));
  scan.labels.assign(pixels, 0);
  cv::Mat labels(image.height, image.width, CV_32S, scan.labels.data());
  clock.lap("allocate labels");
  int count = 0;
  scan.hole_px = label_objects(mask, settings.connectivity, settings.fill_holes, labels, count);
  mask.release();
  clock.lap("label");

  scan.objects = measure_objects(labels, count);
  clock.lap("measure");
  if (settings.split) {
    scan.objects_split = split_touching(labels, count, scan.objects, settings.split_peak_fraction);
    if (scan.objects_split > 0) scan.objects = measure_objects(labels, count);
    clock.lap("split");
  }
  for (ImageObject& o : scan.objects) {
    if (o.area_px < settings.dust_px) {
      o.kind = ObjectKind::dust;
    } else if (o.touches_border && settings.exclude_border) {
      o.kind = ObjectKind::border;
    }
  }
  if (labels.data != reinterpret_cast<unsigned char*>(scan.labels.data())) {
    throw std::logic_error("scan_image: OpenCV reallocated the label image");
  }
  return scan;
}

}  // namespace shellfrag::imaging

namespace shellfrag::imaging {

void set_image_threads(int threads) { cv::setNumThreads(threads); }

}  // namespace shellfrag::imaging
