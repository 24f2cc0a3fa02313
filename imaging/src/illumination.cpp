// Illumination correction: divide by the shading, measured (flat) or estimated (background).
#include <opencv2/imgproc.hpp>

#include "pipeline_stages.hpp"

namespace shellfrag::imaging {

cv::Mat correct_illumination(const cv::Mat& grey, Illumination method, Foreground foreground, int radius,
                             const cv::Mat* flat, int max_value) {
  if (method == Illumination::none) return grey;
  cv::Mat shading;
  if (method == Illumination::flat) {
    shading = *flat;
  } else {
    // Closing removes dark objects, opening bright ones, narrower than the square.
    const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1});
    const int op = foreground == Foreground::dark ? cv::MORPH_CLOSE : cv::MORPH_OPEN;
    cv::morphologyEx(grey, shading, op, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
  }
  cv::Mat s;
  shading.convertTo(s, CV_32F);
  cv::max(s, 1.0, s);  // an estimated background of 0 (black bright-foreground scans)
  const double level = cv::mean(s)[0];
  cv::Mat ratio;
  grey.convertTo(ratio, CV_32F);
  cv::divide(ratio, s, ratio, level);
  cv::min(ratio, static_cast<double>(max_value), ratio);
  cv::Mat corrected;
  ratio.convertTo(corrected, CV_16U);  // rounds to nearest, saturates at 0
  return corrected;
}

}  // namespace shellfrag::imaging
