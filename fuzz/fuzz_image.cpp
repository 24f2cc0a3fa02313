// libFuzzer harness: the image loader (imaging/grey_image) and the resolution parser
// (imaging/image_resolution) that every scan starts with. The input is the bytes of an image
// file (PNG, TIFF, JPEG, BMP seeds). parse_resolution reads the bytes themselves;
// read_grey_image reads them from a file, as `scan` does.
#include <span>

#include "fuzz_support.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/image_resolution.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shellfrag;
  fuzz::expect_only_shellfrag_errors([&] { (void)imaging::parse_resolution(std::span(data, size), "<fuzz>"); });
  const auto path = fuzz::scratch_file("image.bin", data, size);
  fuzz::expect_only_shellfrag_errors([&] {
    const imaging::GreyImage image = imaging::read_grey_image(path);
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.width <= 0 || image.height <= 0 || image.values.size() != pixels) {
      fuzz::finding("read_grey_image returned an image whose size does not match its values");
    }
    const unsigned limit = image.bit_depth == 16 ? 65535U : 255U;
    for (const auto v : image.values) {
      if (v > limit) fuzz::finding("a grey value exceeds the image's bit depth");
    }
  });
  return 0;
}
