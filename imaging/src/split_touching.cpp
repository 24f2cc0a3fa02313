// Separation of touching fragments: distance transform, markers at its peaks, watershed.
// (cv::watershed floods by colour differences, not by a relief, so the flooding is our own.)
#include <opencv2/imgproc.hpp>
#include <queue>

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
  // Watershed by priority flooding (F. Meyer, 1991) of the negated distance: from the
  // markers, the unlabelled object pixel of largest distance next to a labelled one takes
  // that label, until every pixel of the object has one (no watershed lines, no pixel lost).
  // Ties go first-in first-out, so that the result does not depend on the queue.
  struct Item {
    float distance;
    std::int64_t order;
    int x, y;
    std::int32_t label;
    bool operator<(const Item& other) const {
      return distance != other.distance ? distance < other.distance : order > other.order;
    }
  };
  std::priority_queue<Item> queue;
  std::int64_t order = 0;
  const auto push_neighbours = [&](int x, int y, std::int32_t label) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || mask.at<unsigned char>(ny, nx) == 0 || markers.at<std::int32_t>(ny, nx) != 0) {
          continue;
        }
        queue.push({distance.at<float>(ny, nx), order++, nx, ny, label});
      }
    }
  };
  for (int y = 1; y + 1 < mask.rows; ++y) {
    for (int x = 1; x + 1 < mask.cols; ++x) {
      if (markers.at<std::int32_t>(y, x) > 0) push_neighbours(x, y, markers.at<std::int32_t>(y, x));
    }
  }
  while (!queue.empty()) {
    const Item item = queue.top();
    queue.pop();
    std::int32_t& m = markers.at<std::int32_t>(item.y, item.x);
    if (m != 0) continue;
    m = item.label;
    push_neighbours(item.x, item.y, item.label);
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
