#include "shellfrag/imaging/image_resolution.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "scan_test_images.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/scan_image.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::imaging {
namespace {

using Bytes = std::vector<unsigned char>;

void put16(Bytes& b, unsigned v, bool big) {
  if (big) {
    b.push_back(static_cast<unsigned char>(v >> 8));
    b.push_back(static_cast<unsigned char>(v));
  } else {
    b.push_back(static_cast<unsigned char>(v));
    b.push_back(static_cast<unsigned char>(v >> 8));
  }
}
void put32(Bytes& b, unsigned v, bool big) {
  put16(b, big ? v >> 16 : v & 0xFFFF, big);
  put16(b, big ? v & 0xFFFF : v >> 16, big);
}

// A TIFF header and one IFD holding only the resolution tags (enough for the parser).
Bytes tiff(bool big, unsigned xnum, unsigned xden, unsigned ynum, unsigned yden, int unit) {
  Bytes b;
  for (const char c : std::string(big ? "MM" : "II")) b.push_back(static_cast<unsigned char>(c));
  put16(b, 42, big);
  put32(b, 8, big);
  const unsigned entries = unit >= 0 ? 3 : 2;
  put16(b, entries, big);
  const unsigned data = 8 + 2 + 12 * entries + 4;
  auto entry = [&](unsigned tag, unsigned type, unsigned count, unsigned value) {
    put16(b, tag, big);
    put16(b, type, big);
    put32(b, count, big);
    put32(b, value, big);
  };
  entry(282, 5, 1, data);
  entry(283, 5, 1, data + 8);
  if (unit >= 0) {
    put16(b, 296, big);
    put16(b, 3, big);
    put32(b, 1, big);
    put16(b, static_cast<unsigned>(unit), big);
    put16(b, 0, big);
  }
  put32(b, 0, big);  // no next IFD
  put32(b, xnum, big);
  put32(b, xden, big);
  put32(b, ynum, big);
  put32(b, yden, big);
  return b;
}

Bytes jfif(int units, unsigned x, unsigned y) {
  Bytes b{0xFF, 0xD8, 0xFF, 0xE0};
  put16(b, 16, true);
  for (const char c : std::string("JFIF")) b.push_back(static_cast<unsigned char>(c));
  b.push_back(0);
  b.push_back(1);
  b.push_back(2);
  b.push_back(static_cast<unsigned char>(units));
  put16(b, x, true);
  put16(b, y, true);
  b.push_back(0);
  b.push_back(0);
  b.push_back(0xFF);
  b.push_back(0xDA);
  return b;
}

TEST(ImageResolution, TiffInBothByteOrdersAndUnits) {
  for (const bool big : {false, true}) {
    auto r = parse_resolution(tiff(big, 1200, 2, 300, 1, 2), "t.tif");
    ASSERT_TRUE(r.has_value());
    EXPECT_DOUBLE_EQ(r->dpi_x, 600);
    EXPECT_DOUBLE_EQ(r->dpi_y, 300);
    r = parse_resolution(tiff(big, 100, 1, 100, 1, 3), "t.tif");  // per cm
    ASSERT_TRUE(r.has_value());
    EXPECT_DOUBLE_EQ(r->dpi_x, 254);
    r = parse_resolution(tiff(big, 72, 1, 72, 1, -1), "t.tif");  // no unit tag: inch
    ASSERT_TRUE(r.has_value());
    EXPECT_DOUBLE_EQ(r->dpi_x, 72);
    EXPECT_FALSE(parse_resolution(tiff(big, 72, 1, 72, 1, 1), "t.tif").has_value());  // unit "none"
    EXPECT_THROW(parse_resolution(tiff(big, 0, 1, 72, 1, 2), "t.tif"), InputError);   // 0 dpi
  }
}

TEST(ImageResolution, JfifDensity) {
  EXPECT_DOUBLE_EQ(parse_resolution(jfif(1, 300, 300), "j.jpg")->dpi_x, 300);
  EXPECT_DOUBLE_EQ(parse_resolution(jfif(2, 100, 100), "j.jpg")->dpi_y, 254);
  EXPECT_FALSE(parse_resolution(jfif(0, 1, 1), "j.jpg").has_value());  // aspect ratio only
}

TEST(ImageResolution, TruncatedOrForeignBytesGiveNone) {
  Bytes t = tiff(true, 600, 1, 600, 1, 2);
  t.resize(20);
  EXPECT_FALSE(parse_resolution(t, "cut.tif").has_value());
  const Bytes text{'h', 'e', 'l', 'l', 'o'};
  EXPECT_FALSE(parse_resolution(text, "x").has_value());
  EXPECT_FALSE(parse_resolution(Bytes{}, "x").has_value());
}

TEST(ImageResolution, DpiRange) {
  EXPECT_EQ(dpi_problem(600), "");
  EXPECT_NE(dpi_problem(0), "");
  EXPECT_NE(dpi_problem(-3), "");
  EXPECT_NE(dpi_problem(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_NE(dpi_problem(std::numeric_limits<double>::infinity()), "");
  EXPECT_NE(dpi_problem(1e6), "");
}

TEST(ImageResolution, PngPhysWrittenAndReadBack) {
  ::shellfrag::testing::TempDir dir;
  GreyImage image = testing::to_grey(testing::page(20, 10));
  image.resolution = Resolution{600, 300, ""};
  write_grey_image(image, dir / "a.png");
  const GreyImage back = read_grey_image(dir / "a.png");
  ASSERT_TRUE(back.resolution.has_value());
  EXPECT_EQ(back.resolution->source, "PNG pHYs");
  EXPECT_NEAR(back.resolution->dpi_x, 600, 0.01);  // whole pixels per metre: 23622 -> 599.9988
  EXPECT_NEAR(back.resolution->dpi_y, 300, 0.01);
  EXPECT_EQ(back.values, image.values);
  image.resolution.reset();
  write_grey_image(image, dir / "b.png");
  EXPECT_FALSE(read_grey_image(dir / "b.png").resolution.has_value());
}

TEST(ImageResolution, SixteenBitTiffCarriesItsDpiAndScans) {
  ::shellfrag::testing::TempDir dir;
  cv::Mat m(60, 80, CV_16U, cv::Scalar(50000));
  cv::rectangle(m, cv::Rect(10, 10, 20, 15), cv::Scalar(8000), cv::FILLED);
  ASSERT_TRUE(cv::imwrite((dir / "s.tif").string(), m,
                          {cv::IMWRITE_TIFF_RESUNIT, 2, cv::IMWRITE_TIFF_XDPI, 1200, cv::IMWRITE_TIFF_YDPI, 600}));
  const GreyImage image = read_grey_image(dir / "s.tif");
  EXPECT_EQ(image.bit_depth, 16);
  ASSERT_TRUE(image.resolution.has_value());
  EXPECT_DOUBLE_EQ(image.resolution->dpi_x, 1200);
  EXPECT_DOUBLE_EQ(image.resolution->dpi_y, 600);
  const ImageScan scan = scan_image(image, ScanSettings{});
  ASSERT_EQ(scan.objects.size(), 1u);
  EXPECT_EQ(scan.objects[0].area_px, 300);
  // Non-square pixels: (25.4 / 1200) mm wide, (25.4 / 600) mm high.
  EXPECT_NEAR(300 * scan.resolution->pixel_area_mm2(), 300 * (25.4 / 1200) * (25.4 / 600), 1e-15);
  // write_grey_image stores it too.
  GreyImage copy = image;
  copy.resolution = Resolution{400, 400, ""};
  write_grey_image(copy, dir / "c.tiff");
  EXPECT_DOUBLE_EQ(read_grey_image(dir / "c.tiff").resolution->dpi_y, 400);
}

TEST(ImageResolution, AbsurdMetadataIsAnErrorNamingTheFile) {
  ::shellfrag::testing::TempDir dir;
  GreyImage image = testing::to_grey(testing::page(8, 8));
  image.resolution = Resolution{0.0254, 0.0254, ""};  // 1 pixel per metre
  write_grey_image(image, dir / "silly.png");
  const std::string message =
      shellfrag::testing::error_message_of<InputError>([&] { read_grey_image(dir / "silly.png"); });
  EXPECT_NE(message.find("silly.png: PNG pHYs states dpi 0.0254"), std::string::npos) << message;
}

// JPEG's block artefacts and sensor noise (sigma 12) stay far below the half contrast
// between shell and paper (95 grey levels, about 8 sigma from the Otsu level), so every
// fragment comes back with its exact drawn area and no noise speck becomes an object.
TEST(ScanImageJpeg, NoisyJpegAreasAreExact) {
  ::shellfrag::testing::TempDir dir;
  cv::Mat m = testing::page(300, 200);
  const std::vector<cv::Rect> boxes{{20, 20, 40, 30}, {100, 30, 60, 60}, {200, 100, 70, 50}, {30, 120, 25, 25}};
  for (const auto& r : boxes) cv::rectangle(m, r, cv::Scalar(testing::shell), cv::FILLED);
  cv::Mat noise(m.size(), CV_16S);
  cv::theRNG().state = 12345;
  cv::randn(noise, 0, 12);
  cv::Mat noisy;
  cv::add(m, noise, noisy, cv::noArray(), CV_8U);
  cv::Mat colour;  // the same scan slightly tinted (B - 20, R + 15), in colour JPEG
  cv::cvtColor(noisy, colour, cv::COLOR_GRAY2BGR);
  cv::add(colour, cv::Scalar(-20, 0, 15), colour);
  ASSERT_TRUE(cv::imwrite((dir / "n.jpg").string(), noisy, {cv::IMWRITE_JPEG_QUALITY, 70}));
  ASSERT_TRUE(cv::imwrite((dir / "c.jpg").string(), colour, {cv::IMWRITE_JPEG_QUALITY, 70}));
  for (const char* file : {"n.jpg", "c.jpg"}) {
    const GreyImage image = read_grey_image(dir / file);
    EXPECT_EQ(image.source_channels, file[0] == 'c' ? 3 : 1);
    const ImageScan scan = scan_image(image, ScanSettings{});
    ASSERT_EQ(scan.objects.size(), 4u) << file;
    for (std::size_t k = 0; k < boxes.size(); ++k) EXPECT_EQ(scan.objects[k].area_px, boxes[k].area()) << file << k;
  }
}

}  // namespace
}  // namespace shellfrag::imaging
