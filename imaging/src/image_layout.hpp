#pragma once
// Private to imaging/src: an image's size and sample layout read from its header bytes, before
// anything is decoded, so that the memory a decode needs is known (and refused) up front.
#include <cstdint>
#include <optional>
#include <span>

namespace shellfrag::imaging {

struct ImageLayout {
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  int channels = 1;          // as OpenCV decodes it: palette -> 3, grey with alpha -> 4
  int bytes_per_sample = 1;  // 1 (up to 8 bits) or 2 (16 bits)
};

// PNG IHDR, TIFF first IFD, JPEG SOFn, BMP BITMAPINFOHEADER; nullopt for other formats or a
// header too damaged to read (the decoder then reports the damage itself).
std::optional<ImageLayout> read_image_layout(std::span<const unsigned char> bytes);

// Bytes that read_grey_image holds at its peak for such an image: the decoded image, its grey
// conversion when it has colour, and the 16-bit grey values handed back.
double decode_bytes(const ImageLayout& layout);

}  // namespace shellfrag::imaging
