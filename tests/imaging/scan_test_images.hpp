#pragma once
// Synthetic scans for the imaging tests: drawn with OpenCV, converted to GreyImage.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "shellfrag/imaging/grey_image.hpp"

namespace shellfrag::imaging::testing {

inline constexpr int paper = 230;  // background grey (white paper)
inline constexpr int shell = 40;   // fragment grey

// A w x h 8-bit page of `paper` grey.
inline cv::Mat page(int w, int h, int value = paper) { return {h, w, CV_8U, cv::Scalar(value)}; }

inline GreyImage to_grey(const cv::Mat& m) {
  GreyImage image;
  image.width = m.cols;
  image.height = m.rows;
  image.bit_depth = m.depth() == CV_16U ? 16 : 8;
  cv::Mat wide;
  m.convertTo(wide, CV_16U);
  image.values.assign(wide.begin<std::uint16_t>(), wide.end<std::uint16_t>());
  return image;
}

// Filled rectangle of w x h pixels with its top-left pixel at (x, y).
inline void square(cv::Mat& m, int x, int y, int w, int h, int value = shell) {
  cv::rectangle(m, cv::Rect(x, y, w, h), cv::Scalar(value), cv::FILLED);
}

}  // namespace shellfrag::imaging::testing
