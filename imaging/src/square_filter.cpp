#include "square_filter.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace shellfrag::imaging {
namespace {

struct Max {
  static constexpr std::uint16_t identity = 0;
  std::uint16_t operator()(std::uint16_t a, std::uint16_t b) const { return std::max(a, b); }
};
struct Min {
  static constexpr std::uint16_t identity = 0xFFFF;
  std::uint16_t operator()(std::uint16_t a, std::uint16_t b) const { return std::min(a, b); }
};

// Running extreme of every row of `in` over [x - r, x + r] into `out`. The row is padded
// with r identity values on each side; in blocks of k = 2r + 1, g holds prefix and h
// suffix extremes, and each window, spanning at most two blocks, is op(h[x], g[x + 2r]).
template <typename Op>
void rows(const cv::Mat& in, cv::Mat& out, int r, Op op) {
  const int n = in.cols, m = n + 2 * r, k = 2 * r + 1;
  std::vector<std::uint16_t> p(static_cast<std::size_t>(m), Op::identity), g(p.size()), h(p.size());
  out.create(in.size(), CV_16U);
  for (int y = 0; y < in.rows; ++y) {
    const auto* src = in.ptr<std::uint16_t>(y);
    std::copy(src, src + n, p.begin() + r);
    for (int b = 0; b < m; b += k) {
      const int e = std::min(b + k, m);
      g[b] = p[b];
      for (int i = b + 1; i < e; ++i) g[i] = op(g[i - 1], p[i]);
      h[e - 1] = p[e - 1];
      for (int i = e - 2; i >= b; --i) h[i] = op(h[i + 1], p[i]);
    }
    auto* dst = out.ptr<std::uint16_t>(y);
    for (int x = 0; x < n; ++x) dst[x] = op(h[x], g[x + 2 * r]);
  }
}

// second(first(image)), each over the square: rows of the image, then rows of the
// transpose for both, and back.
template <typename First, typename Second>
cv::Mat compose(const cv::Mat& image, int r) {
  cv::Mat a, t, b, out;
  rows(image, a, r, First{});
  cv::transpose(a, t);
  rows(t, b, r, First{});   // transposed first(image)
  rows(b, t, r, Second{});  // transposed, second over the original columns
  cv::transpose(t, a);
  rows(a, out, r, Second{});
  return out;
}

}  // namespace

cv::Mat square_closing(const cv::Mat& image, int r) { return compose<Max, Min>(image, r); }
cv::Mat square_opening(const cv::Mat& image, int r) { return compose<Min, Max>(image, r); }

}  // namespace shellfrag::imaging
