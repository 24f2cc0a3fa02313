// The O(1) square closing/opening against OpenCV's morphologyEx (the reference).
#include "../../imaging/src/square_filter.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace shellfrag::imaging {
namespace {

TEST(SquareFilter, EqualsOpenCvMorphologyWithReplicatedBorder) {
  cv::Mat image(37, 53, CV_16U);
  cv::theRNG().state = 99;
  cv::randu(image, 0, 65536);
  for (const int r : {0, 1, 2, 5, 17, 40}) {
    const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1});
    cv::Mat closed, opened;
    cv::morphologyEx(image, closed, cv::MORPH_CLOSE, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
    cv::morphologyEx(image, opened, cv::MORPH_OPEN, square, {-1, -1}, 1, cv::BORDER_REPLICATE);
    EXPECT_EQ(cv::countNonZero(square_closing(image, r) != closed), 0) << "r = " << r;
    EXPECT_EQ(cv::countNonZero(square_opening(image, r) != opened), 0) << "r = " << r;
  }
}

}  // namespace
}  // namespace shellfrag::imaging
