// Connected-component labelling with holes filled into the enclosing object.
#include <opencv2/imgproc.hpp>
#include <vector>

#include "pipeline_stages.hpp"

namespace shellfrag::imaging {

std::int64_t label_objects(const cv::Mat& mask, int connectivity, bool fill_holes, cv::Mat& labels, int& count) {
  count = cv::connectedComponents(mask, labels, connectivity, CV_32S) - 1;
  if (!fill_holes) return 0;
  cv::Mat background_mask;
  cv::bitwise_not(mask, background_mask);
  cv::Mat background;
  const int n = cv::connectedComponents(background_mask, background, connectivity == 8 ? 4 : 8, CV_32S);
  // Background components reaching the edge are the outside, not holes.
  std::vector<char> outside(static_cast<std::size_t>(n), 0);
  const int w = mask.cols, h = mask.rows;
  for (int x = 0; x < w; ++x) {
    outside[static_cast<std::size_t>(background.at<std::int32_t>(0, x))] = 1;
    outside[static_cast<std::size_t>(background.at<std::int32_t>(h - 1, x))] = 1;
  }
  for (int y = 0; y < h; ++y) {
    outside[static_cast<std::size_t>(background.at<std::int32_t>(y, 0))] = 1;
    outside[static_cast<std::size_t>(background.at<std::int32_t>(y, w - 1))] = 1;
  }
  // The enclosing object of a hole is the one just above the hole's first pixel in raster
  // order: that pixel's upper neighbour is foreground (a background one would belong to the
  // hole and come earlier), and objects inside the hole lie strictly below its top row.
  std::vector<std::int32_t> parent(static_cast<std::size_t>(n), -1);
  std::int64_t filled = 0;
  for (int y = 1; y < h - 1; ++y) {
    const auto* b = background.ptr<std::int32_t>(y);
    const auto* above = labels.ptr<std::int32_t>(y - 1);
    auto* l = labels.ptr<std::int32_t>(y);
    for (int x = 1; x < w - 1; ++x) {
      const auto k = static_cast<std::size_t>(b[x]);
      if (b[x] == 0 || outside[k] != 0) continue;
      if (parent[k] < 0) parent[k] = above[x];
      l[x] = parent[k];
      ++filled;
    }
  }
  return filled;
}

}  // namespace shellfrag::imaging
