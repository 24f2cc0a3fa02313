#include "shellfrag/imaging/grey_image.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::imaging {
namespace {

GreyImage gradient(int width, int height, int bit_depth) {
  GreyImage image{width, height, bit_depth, 1, {}};
  const int top = (1 << bit_depth) - 1;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.values.push_back(static_cast<std::uint16_t>((x * 7 + y * 131) % (top + 1)));
  }
  return image;
}

std::string read_error(const std::filesystem::path& path) {
  return testing::error_message_of<InputError>([&] { read_grey_image(path); });
}

TEST(GreyImage, LosslessFormatsRoundTripExactly) {
  testing::TempDir dir;
  for (const auto& [name, depth] : std::vector<std::pair<std::string, int>>{
           {"a.png", 8}, {"b.png", 16}, {"c.tif", 8}, {"d.tiff", 16}, {"e.bmp", 8}}) {
    const GreyImage original = gradient(37, 23, depth);
    write_grey_image(original, dir / name);
    const GreyImage back = read_grey_image(dir / name);
    EXPECT_EQ(back.width, 37) << name;
    EXPECT_EQ(back.height, 23) << name;
    EXPECT_EQ(back.bit_depth, depth) << name;
    EXPECT_EQ(back.values, original.values) << name;
  }
  EXPECT_EQ(dir.entry_count(), 5u);  // no temporary files left
}

TEST(GreyImage, MissingFileIsNamed) {
  testing::TempDir dir;
  EXPECT_NE(read_error(dir / "none.png").find("none.png: no such image file"), std::string::npos);
}

TEST(GreyImage, BytesThatAreNotAnImageAreRejected) {
  testing::TempDir dir;
  testing::write_file(dir / "fake.png", "this is text, not a PNG\n");
  testing::write_file(dir / "empty.png", "");
  EXPECT_NE(read_error(dir / "fake.png").find("fake.png: not an image"), std::string::npos)
      << read_error(dir / "fake.png");
  EXPECT_NE(read_error(dir / "empty.png").find("empty.png"), std::string::npos);
}

TEST(GreyImage, TruncatedPngIsRejected) {
  testing::TempDir dir;
  write_grey_image(gradient(200, 200, 8), dir / "full.png");
  const std::string bytes = testing::read_file(dir / "full.png");
  testing::write_file(dir / "cut.png", bytes.substr(0, bytes.size() / 3));
  const std::string message = read_error(dir / "cut.png");
  EXPECT_NE(message.find("cut.png"), std::string::npos) << message;
}

// A page with two dark pieces, as JPEG (baseline, and progressive with restart markers).
cv::Mat two_pieces() {
  cv::Mat m(48, 64, CV_8U, cv::Scalar(230));
  cv::circle(m, {20, 24}, 9, cv::Scalar(70), -1);
  cv::rectangle(m, {40, 10}, {56, 30}, cv::Scalar(70), -1);
  return m;
}

// OpenCV decodes a cut JPEG from memory without a word, padding it with grey (a truncated
// scan gave other fragments with exit 0): refused, whatever the cut; whole files are read.
TEST(GreyImage, TruncatedJpegIsRejected) {
  testing::TempDir dir;
  ASSERT_TRUE(cv::imwrite((dir / "base.jpg").string(), two_pieces(), {cv::IMWRITE_JPEG_QUALITY, 95}));
  ASSERT_TRUE(cv::imwrite((dir / "prog.jpg").string(), two_pieces(),
                          {cv::IMWRITE_JPEG_PROGRESSIVE, 1, cv::IMWRITE_JPEG_RST_INTERVAL, 1}));
  for (const std::string name : {"base.jpg", "prog.jpg"}) {
    EXPECT_EQ(read_grey_image(dir / name).width, 64) << name;
    const std::string bytes = testing::read_file(dir / name);
    for (const double keep : {0.3, 0.6, 0.9}) {
      const auto cut = dir / ("cut-" + name);
      testing::write_file(cut, bytes.substr(0, static_cast<std::size_t>(keep * static_cast<double>(bytes.size()))));
      const std::string message = read_error(cut);
      EXPECT_NE(message.find("truncated"), std::string::npos) << name << " cut at " << keep << ": " << message;
    }
    testing::write_file(dir / ("cut-" + name), bytes.substr(0, bytes.size() - 2));  // only the EOI marker gone
    EXPECT_NE(read_error(dir / ("cut-" + name)).find("truncated JPEG"), std::string::npos) << name;
  }
}

// Damage that keeps the end-of-image marker: libjpeg's own complaint (captured from its stderr)
// refuses the file.
TEST(GreyImage, CorruptJpegIsRejected) {
  testing::TempDir dir;
  ASSERT_TRUE(cv::imwrite((dir / "base.jpg").string(), two_pieces(), {cv::IMWRITE_JPEG_QUALITY, 95}));
  const std::string bytes = testing::read_file(dir / "base.jpg");
  ASSERT_EQ(bytes.substr(bytes.size() - 2), "\xFF\xD9");
  testing::write_file(dir / "extra.jpg", bytes.substr(0, bytes.size() - 2) + "\x12\x34\x56\x78\xFF\xD9");
  const std::string message = read_error(dir / "extra.jpg");
  EXPECT_NE(message.find("extra.jpg: truncated or corrupt JPEG (libjpeg: Corrupt JPEG data"), std::string::npos)
      << message;
}

// One image per file: the later pages of a multi-page TIFF are not silently dropped.
TEST(GreyImage, MultiPageTiffIsRejected) {
  testing::TempDir dir;
  const std::vector<cv::Mat> pages{two_pieces(), two_pieces()};
  ASSERT_TRUE(cv::imwritemulti((dir / "two.tif").string(), pages));
  EXPECT_NE(read_error(dir / "two.tif").find("two.tif: 2 pages; scan reads one image per file"), std::string::npos)
      << read_error(dir / "two.tif");
}

TEST(GreyImage, InconsistentImageIsNotWritten) {
  testing::TempDir dir;
  GreyImage bad = gradient(10, 10, 8);
  bad.values.pop_back();
  EXPECT_THROW(write_grey_image(bad, dir / "bad.png"), InputError);
  EXPECT_THROW(write_grey_image(gradient(4, 4, 8), dir / "bad.unknownext"), InputError);
  EXPECT_EQ(dir.entry_count(), 0u);
}

}  // namespace
}  // namespace shellfrag::imaging
