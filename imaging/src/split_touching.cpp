// Separation of touching fragments: distance transform, markers at its peaks, watershed.
#include <opencv2/imgproc.hpp>

#include "pipeline_stages.hpp"

namespace shellfrag::imaging {
namespace {

// Splits object `label` inside its box; returns true when it was cut into several parts.
bool split_one(cv::Mat& labels, int& count, const ImageObject& object, double peak_fraction) {
  const cv::Rect box(object.bbox_x, object.bbox_y, object.bbox_w, object.bbox_h);
  cv::Mat region = labels(box);  // a view: writes go to `labels`
  // The object's mask with a one-pixel frame of background (watershed marks the frame).
  cv::Mat mask = cv::Mat::zeros(box.height + 2, box.width + 2, CV_8U);
  cv::Mat inner = mask(cv::Rect(1, 1, box.width, box.height));
  cv::compare(region, cv::Scalar(static_cast<double>(object.label)), inner, cv::CMP_EQ);
  cv::Mat distance;
  cv::distanceTransform(mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double largest = 0;
  cv::minMaxLoc(distance, nullptr, &largest);
  cv::Mat peaks;
  cv::compare(distance, peak_fraction * largest, peaks, cv::CMP_GE);
  cv::Mat markers;
  const int parts = cv::connectedComponents(peaks, markers, 8, CV_32S) - 1;
  if (parts < 2) return false;
  // Background marker parts + 1; unknown object pixels 0.
  const int outside = parts + 1;
  markers.setTo(outside, mask == 0);
  cv::Mat relief;
  distance.convertTo(relief, CV_8U, -255.0 / largest, 255.0);  // basins at the peaks
  cv::Mat relief3;
  cv::cvtColor(relief, relief3, cv::COLOR_GRAY2BGR);
  cv::watershed(relief3, markers);
  // Watershed lines (-1) and pixels flooded from outside go to a neighbouring part (a pixel
  // that none reaches stays with part 1).
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 1; y + 1 < mask.rows; ++y) {
      for (int x = 1; x + 1 < mask.cols; ++x) {
        if (mask.at<unsigned char>(y, x) == 0) continue;
        std::int32_t& m = markers.at<std::int32_t>(y, x);
        if (m >= 1 && m <= parts) continue;
        for (const auto& [dy, dx] : {std::pair{-1, 0}, std::pair{0, -1}, std::pair{0, 1}, std::pair{1, 0},
                                     std::pair{-1, -1}, std::pair{-1, 1}, std::pair{1, -1}, std::pair{1, 1}}) {
          const std::int32_t n = markers.at<std::int32_t>(y + dy, x + dx);
          if (n >= 1 && n <= parts && mask.at<unsigned char>(y + dy, x + dx) != 0) {
            m = n;
            changed = true;
            break;
          }
        }
      }
    }
  }
  const int first_new = count + 1;
  count += parts - 1;
  for (int y = 0; y < box.height; ++y) {
    auto* row = region.ptr<std::int32_t>(y);
    const auto* m = markers.ptr<std::int32_t>(y + 1) + 1;
    for (int x = 0; x < box.width; ++x) {
      if (row[x] != object.label || m[x] <= 1 || m[x] > parts) continue;  // part 1 keeps the label
      row[x] = first_new + m[x] - 2;
    }
  }
  return true;
}

}  // namespace

std::int64_t split_touching(cv::Mat& labels, int& count, const std::vector<ImageObject>& objects,
                            double peak_fraction) {
  std::int64_t split = 0;
  for (const ImageObject& object : objects) {
    if (object.area_px >= 2 && split_one(labels, count, object, peak_fraction)) ++split;
  }
  return split;
}

}  // namespace shellfrag::imaging
