#include "scanner_noise.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace shellfrag::imaging {

double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void blur_image(cv::Mat& grey, double sigma_px) {
  if (sigma_px <= 0) return;
  cv::GaussianBlur(grey, grey, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_REPLICATE);
}

void uneven_illumination(cv::Mat& grey, double drop, std::mt19937_64& rng) {
  if (drop <= 0) return;
  const double phi = 2 * std::numbers::pi * unit_uniform(rng);
  const double dx = std::cos(phi), dy = std::sin(phi);
  // s = (projection onto the direction - its minimum over the page) / its range.
  const double w = grey.cols - 1.0, h = grey.rows - 1.0;
  const double lo = std::min(0.0, dx * w) + std::min(0.0, dy * h);
  const double range = std::abs(dx) * w + std::abs(dy) * h;
  for (int y = 0; y < grey.rows; ++y) {
    auto* row = grey.ptr<float>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const double s = range > 0 ? (dx * x + dy * y - lo) / range : 0.0;
      row[x] = static_cast<float>(row[x] * (1.0 - drop * s));
    }
  }
}

void gaussian_noise(cv::Mat& grey, double sigma, std::mt19937_64& rng) {
  if (sigma <= 0) return;
  for (int y = 0; y < grey.rows; ++y) {
    auto* row = grey.ptr<float>(y);
    for (int x = 0; x < grey.cols; x += 2) {
      const double u1 = 1.0 - unit_uniform(rng);  // (0, 1]
      const double u2 = unit_uniform(rng);
      const double r = sigma * std::sqrt(-2.0 * std::log(u1));
      row[x] = static_cast<float>(row[x] + r * std::cos(2 * std::numbers::pi * u2));
      if (x + 1 < grey.cols) row[x + 1] = static_cast<float>(row[x + 1] + r * std::sin(2 * std::numbers::pi * u2));
    }
  }
}

}  // namespace shellfrag::imaging
