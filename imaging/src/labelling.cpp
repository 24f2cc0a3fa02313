// Connected-component labelling with holes filled into the enclosing object.
#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "pipeline_stages.hpp"

namespace shellfrag::imaging {

std::int64_t label_objects(const cv::Mat& mask, int connectivity, bool fill_holes, cv::Mat& labels, int& count) {
  cv::Mat stats, centroids;
  // BBDT (8-way; SAUF for 4-way): with statistics about twice as fast here as the default
  // Spaghetti of OpenCV 4.6 (bench_scan). The partition is the same for every algorithm.
  count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, connectivity, CV_32S, cv::CCL_BBDT) - 1;
  if (!fill_holes) return 0;
  // The holes of object L are the parts of its complement (taken with the other
  // connectivity, 8 <-> 4, so that the two are topologically consistent) that cannot reach
  // the outside of its bounding box. Working inside each box keeps the cost near the
  // objects' area. Smaller boxes first: an object lying in a hole of another has the
  // smaller box, so it fills its own holes before the enclosing one fills the rest.
  std::vector<int> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 1);
  const auto box_area = [&](int l) {
    return static_cast<std::int64_t>(stats.at<int>(l, cv::CC_STAT_WIDTH)) * stats.at<int>(l, cv::CC_STAT_HEIGHT);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return box_area(a) < box_area(b); });
  const int hole_connectivity = connectivity == 8 ? 4 : 8;
  std::int64_t filled = 0;
  cv::Mat outside;
  for (const int l : order) {
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
    if (box.width < 3 || box.height < 3) continue;  // too thin to enclose anything
    cv::Mat region = labels(box);                   // a view: writes go to `labels`
    // 255 = not L, with a one-pixel frame of "outside"; flooding the frame leaves the holes.
    outside.create(box.height + 2, box.width + 2, CV_8U);
    outside.setTo(255);
    cv::Mat inner = outside(cv::Rect(1, 1, box.width, box.height));
    cv::compare(region, cv::Scalar(l), inner, cv::CMP_NE);
    cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(0), nullptr, cv::Scalar(), cv::Scalar(), hole_connectivity);
    for (int y = 0; y < box.height; ++y) {
      const auto* hole = inner.ptr<unsigned char>(y);
      auto* row = region.ptr<std::int32_t>(y);
      for (int x = 0; x < box.width; ++x) {
        if (hole[x] != 0 && row[x] == 0) {
          row[x] = l;
          ++filled;
        }
      }
    }
  }
  return filled;
}

}  // namespace shellfrag::imaging
