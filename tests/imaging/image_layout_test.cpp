// The image size and sample layout read from header bytes (imaging/src/image_layout), against
// images that OpenCV encodes in every format the loader reads.
#include "../../imaging/src/image_layout.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace shellfrag::imaging {
namespace {

std::vector<unsigned char> encoded(const std::string& extension, int rows, int cols, int type) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(extension, cv::Mat(rows, cols, type, cv::Scalar::all(100)), bytes)) << extension;
  return bytes;
}

void expect_layout(const std::vector<unsigned char>& bytes, std::uint64_t width, std::uint64_t height, int channels,
                   int bytes_per_sample) {
  const auto layout = read_image_layout(bytes);
  ASSERT_TRUE(layout.has_value());
  EXPECT_EQ(layout->width, width);
  EXPECT_EQ(layout->height, height);
  EXPECT_EQ(layout->channels, channels);
  EXPECT_EQ(layout->bytes_per_sample, bytes_per_sample);
}

TEST(ImageLayout, ReadsTheSizeOfEveryFormatFromItsHeader) {
  expect_layout(encoded(".png", 7, 13, CV_8UC1), 13, 7, 1, 1);
  expect_layout(encoded(".png", 7, 13, CV_16UC1), 13, 7, 1, 2);
  expect_layout(encoded(".png", 7, 13, CV_8UC3), 13, 7, 3, 1);
  expect_layout(encoded(".png", 7, 13, CV_8UC4), 13, 7, 4, 1);
  expect_layout(encoded(".tif", 9, 11, CV_8UC1), 11, 9, 1, 1);
  expect_layout(encoded(".tif", 9, 11, CV_16UC1), 11, 9, 1, 2);
  expect_layout(encoded(".tif", 9, 11, CV_8UC3), 11, 9, 3, 1);
  expect_layout(encoded(".jpg", 17, 23, CV_8UC1), 23, 17, 1, 1);
  expect_layout(encoded(".jpg", 17, 23, CV_8UC3), 23, 17, 3, 1);
  expect_layout(encoded(".bmp", 5, 6, CV_8UC3), 6, 5, 3, 1);
}

TEST(ImageLayout, UnknownOrDamagedHeadersGiveNothing) {
  const std::string text = "not an image";
  EXPECT_FALSE(read_image_layout(std::vector<unsigned char>(text.begin(), text.end())).has_value());
  std::vector<unsigned char> png = encoded(".png", 7, 13, CV_8UC1);
  png.resize(20);  // cut inside IHDR
  EXPECT_FALSE(read_image_layout(png).has_value());
  std::vector<unsigned char> jpeg = encoded(".jpg", 7, 13, CV_8UC1);
  jpeg.resize(4);
  EXPECT_FALSE(read_image_layout(jpeg).has_value());
}

TEST(ImageLayout, DecodeBytesCountTheImageItsGreyCopyAndTheValues) {
  // 100 x 10 px RGB, 8 bit: 3000 decoded + 1000 grey + 2000 values.
  EXPECT_DOUBLE_EQ(decode_bytes({100, 10, 3, 1}), 6000.0);
  // Grey 16 bit: no grey copy; 2000 decoded + 2000 values.
  EXPECT_DOUBLE_EQ(decode_bytes({100, 10, 1, 2}), 4000.0);
}

}  // namespace
}  // namespace shellfrag::imaging
