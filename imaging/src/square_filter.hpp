#pragma once
// Inside imaging/ only: morphological closing and opening by a (2r+1) x (2r+1) square,
// windows clipped at the image edge (the same as OpenCV's morphologyEx with a rectangle and
// BORDER_REPLICATE), in O(1) per pixel whatever r (van Herk 1992, Gil & Werman 1993): the
// background estimate of illumination.cpp uses squares of 100-200 px, where OpenCV's O(r)
// filters take seconds on an A4 scan. Max and min are separable: rows, transpose, rows.
#include <opencv2/core.hpp>

namespace shellfrag::imaging {

// `image` CV_16U, one channel; r >= 0. Return new CV_16U images.
cv::Mat square_closing(const cv::Mat& image, int r);  // max filter, then min filter
cv::Mat square_opening(const cv::Mat& image, int r);  // min filter, then max filter

}  // namespace shellfrag::imaging
