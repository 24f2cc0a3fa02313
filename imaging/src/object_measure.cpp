// Area, centroid, box, boundary length of every object in one raster pass.
#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>

#include "pipeline_stages.hpp"

namespace shellfrag::imaging {
namespace {

struct Accumulator {
  std::int64_t area = 0, sum_x = 0, sum_y = 0, edges = 0;
  int min_x = INT_MAX, min_y = INT_MAX, max_x = -1, max_y = -1;
  std::int64_t first = -1;  // raster index of the first pixel
};

}  // namespace

std::vector<ImageObject> measure_objects(cv::Mat& labels, int count) {
  std::vector<Accumulator> acc(static_cast<std::size_t>(count) + 1);
  const int w = labels.cols, h = labels.rows;
  for (int y = 0; y < h; ++y) {
    const auto* row = labels.ptr<std::int32_t>(y);
    const auto* up = y > 0 ? labels.ptr<std::int32_t>(y - 1) : nullptr;
    const auto* down = y + 1 < h ? labels.ptr<std::int32_t>(y + 1) : nullptr;
    for (int x = 0; x < w; ++x) {
      const std::int32_t l = row[x];
      if (l == 0) continue;
      Accumulator& a = acc[static_cast<std::size_t>(l)];
      if (a.first < 0) a.first = static_cast<std::int64_t>(y) * w + x;
      ++a.area;
      a.sum_x += x;
      a.sum_y += y;
      a.min_x = std::min(a.min_x, x);
      a.max_x = std::max(a.max_x, x);
      a.min_y = std::min(a.min_y, y);
      a.max_y = std::max(a.max_y, y);
      a.edges += (x == 0 || row[x - 1] != l) + (x + 1 == w || row[x + 1] != l) + (up == nullptr || up[x] != l) +
                 (down == nullptr || down[x] != l);
    }
  }
  // Order by first pixel, renumber 1..n (the library's own order depends on its algorithm).
  std::vector<std::int32_t> order;
  for (int l = 1; l <= count; ++l) {
    if (acc[static_cast<std::size_t>(l)].area > 0) order.push_back(l);
  }
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return acc[static_cast<std::size_t>(a)].first < acc[static_cast<std::size_t>(b)].first;
  });
  std::vector<std::int32_t> renumber(static_cast<std::size_t>(count) + 1, 0);
  std::vector<ImageObject> objects;
  objects.reserve(order.size());
  bool identity = true;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Accumulator& a = acc[static_cast<std::size_t>(order[i])];
    renumber[static_cast<std::size_t>(order[i])] = static_cast<std::int32_t>(i + 1);
    identity = identity && order[i] == static_cast<std::int32_t>(i + 1);
    ImageObject o;
    o.label = static_cast<std::int64_t>(i + 1);
    o.area_px = a.area;
    o.cx = static_cast<double>(a.sum_x) / static_cast<double>(a.area);
    o.cy = static_cast<double>(a.sum_y) / static_cast<double>(a.area);
    o.bbox_x = a.min_x;
    o.bbox_y = a.min_y;
    o.bbox_w = a.max_x - a.min_x + 1;
    o.bbox_h = a.max_y - a.min_y + 1;
    o.perimeter_px = a.edges;
    o.eq_diameter_px = std::sqrt(4.0 * static_cast<double>(a.area) / std::numbers::pi);
    o.touches_border = a.min_x == 0 || a.min_y == 0 || a.max_x == w - 1 || a.max_y == h - 1;
    objects.push_back(o);
  }
  if (!identity || static_cast<int>(order.size()) != count) {
    for (int y = 0; y < h; ++y) {
      auto* row = labels.ptr<std::int32_t>(y);
      for (int x = 0; x < w; ++x) row[x] = renumber[static_cast<std::size_t>(row[x])];
    }
  }
  return objects;
}

}  // namespace shellfrag::imaging
