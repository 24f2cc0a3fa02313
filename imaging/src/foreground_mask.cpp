// Threshold -> foreground mask. Otsu (global, on the full 8- or 16-bit histogram), fixed,
// or adaptive (local mean over a square window minus/plus an offset).
#include <opencv2/imgproc.hpp>
#include <vector>

#include "pipeline_stages.hpp"
#include "shellfrag/imaging/threshold.hpp"

namespace shellfrag::imaging {
namespace {

std::vector<std::uint64_t> histogram(const cv::Mat& grey, int max_value) {
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(max_value) + 1, 0);
  for (int y = 0; y < grey.rows; ++y) {
    const auto* row = grey.ptr<std::uint16_t>(y);
    for (int x = 0; x < grey.cols; ++x) ++counts[row[x]];
  }
  return counts;
}

// Foreground where grey < T (dark) or grey > T (bright), for a real T.
cv::Mat compare_with(const cv::Mat& grey, double t, Foreground foreground) {
  cv::Mat mask;
  if (foreground == Foreground::dark) {
    // grey < T  <=>  grey <= ceil(T) - 1 for integer grey
    cv::compare(grey, cv::Scalar(std::ceil(t) - 1), mask, cv::CMP_LE);
  } else {
    cv::compare(grey, cv::Scalar(std::floor(t)), mask, cv::CMP_GT);
  }
  return mask;
}

}  // namespace

cv::Mat foreground_mask(const cv::Mat& grey, const ScanSettings& settings, int max_value,
                        std::optional<double>& threshold_used) {
  switch (settings.threshold) {
    case ThresholdMethod::otsu: {
      const auto counts = histogram(grey, max_value);
      const auto t = otsu_threshold(counts);
      if (!t) {  // one grey level: a blank page, all background
        threshold_used.reset();
        return cv::Mat::zeros(grey.size(), CV_8U);
      }
      threshold_used = *t + 0.5;  // between level t (dark side) and t + 1
      return compare_with(grey, *threshold_used, settings.foreground);
    }
    case ThresholdMethod::fixed:
      threshold_used = settings.threshold_value;
      return compare_with(grey, settings.threshold_value, settings.foreground);
    case ThresholdMethod::adaptive: {
      threshold_used.reset();
      cv::Mat g, mean;
      grey.convertTo(g, CV_32F);
      cv::boxFilter(g, mean, CV_32F, {settings.adaptive_block, settings.adaptive_block}, {-1, -1}, true,
                    cv::BORDER_REPLICATE);
      cv::Mat mask;
      if (settings.foreground == Foreground::dark) {
        cv::compare(g, mean - settings.adaptive_offset, mask, cv::CMP_LT);
      } else {
        cv::compare(g, mean + settings.adaptive_offset, mask, cv::CMP_GT);
      }
      return mask;
    }
  }
  return {};
}

}  // namespace shellfrag::imaging
