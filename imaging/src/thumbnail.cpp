#include "shellfrag/imaging/thumbnail.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/grey_image.hpp"

namespace shellfrag::imaging {

Thumbnail png_thumbnail(const std::filesystem::path& image, int max_side) {
  if (max_side < 16) throw std::invalid_argument("png_thumbnail: max_side < 16");
  const std::string name = image.string();
  if (!looks_like_image(image)) throw InputError(name + ": no such image, or not one this build reads");
  std::ifstream in(image, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  cv::Mat raw;
  try {
    raw = cv::imdecode(bytes, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot decode image (" + e.msg + ")");
  }
  if (raw.empty()) throw InputError(name + ": cannot decode image (truncated or corrupt)");
  Thumbnail t;
  t.source_width = raw.cols;
  t.source_height = raw.rows;
  const double scale = std::min(1.0, static_cast<double>(max_side) / std::max(raw.cols, raw.rows));
  cv::Mat small;
  if (scale < 1.0) {
    const cv::Size size(std::max(1, static_cast<int>(std::lround(raw.cols * scale))),
                        std::max(1, static_cast<int>(std::lround(raw.rows * scale))));
    cv::resize(raw, small, size, 0, 0, cv::INTER_AREA);
  } else {
    small = raw;
  }
  t.width = small.cols;
  t.height = small.rows;
  if (!cv::imencode(".png", small, t.png, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    throw InputError(name + ": cannot encode the thumbnail");
  }
  return t;
}

}  // namespace shellfrag::imaging
