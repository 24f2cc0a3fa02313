#include "shellfrag/imaging/grey_image.hpp"

#include <gtest/gtest.h>

#include "shellfrag/core/errors.hpp"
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
  try {
    read_grey_image(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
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
