#pragma once
// Inside imaging/ only: GreyImage <-> cv::Mat, and PNG output of any OpenCV image.
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>

#include "shellfrag/imaging/grey_image.hpp"

namespace shellfrag::imaging {

// A CV_16U view of the image's values (no copy; valid while `image` lives, not to be written).
cv::Mat as_mat(const GreyImage& image);

// Encodes `image` (8/16-bit, 1, 3 or 4 channels) as PNG, adds a pHYs chunk when a
// resolution is given and a tEXt "Comment" chunk when `comment` is not empty, and writes it to
// `path` as it is (callers go through AtomicFile). `compression` -1 is OpenCV's fast default;
// 0..9 the zlib level (9: smallest file). InputError naming the file.
void write_png(const cv::Mat& image, const std::filesystem::path& path, const std::optional<Resolution>& resolution,
               int compression = -1, const std::string& comment = {});

}  // namespace shellfrag::imaging
