// Illumination correction: divide by the shading, measured (flat) or estimated (background).
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "pipeline_stages.hpp"
#include "square_filter.hpp"

namespace shellfrag::imaging {

cv::Mat correct_illumination(const cv::Mat& grey, Illumination method, Foreground foreground, int radius,
                             const cv::Mat* flat, int max_value) {
  if (method == Illumination::none) return grey;
  cv::Mat shading;
  if (method == Illumination::flat) {
    shading = *flat;
  } else {
    // Closing (max, then min) removes dark objects, opening bright ones, narrower than the square.
    shading = foreground == Foreground::dark ? square_closing(grey, radius) : square_opening(grey, radius);
  }
  // corrected = round(I * level / max(S, 1)), clipped; one pass, no floating-point images.
  const double level = cv::mean(shading)[0];
  cv::Mat corrected(grey.size(), CV_16U);
  for (int y = 0; y < grey.rows; ++y) {
    const auto* in = grey.ptr<std::uint16_t>(y);
    const auto* s = shading.ptr<std::uint16_t>(y);
    auto* out = corrected.ptr<std::uint16_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const double v = std::round(in[x] * level / std::max<double>(s[x], 1.0));
      out[x] = static_cast<std::uint16_t>(std::min<double>(v, max_value));
    }
  }
  return corrected;
}

}  // namespace shellfrag::imaging
