#include "image_layout.hpp"

#include <array>
#include <cstdlib>
#include <utility>

#include "byte_reader.hpp"

namespace shellfrag::imaging {
namespace {

// IHDR follows the signature: width, height, bit depth, colour type.
std::optional<ImageLayout> png_layout(ByteReader b) {
  if (!b.has(12, 4) || std::memcmp(b.data.data() + 12, "IHDR", 4) != 0) return std::nullopt;
  ImageLayout layout{b.u32(16), b.u32(20), 1, b.u8(24) == 16 ? 2 : 1};
  switch (b.u8(25)) {
    case 2:  // RGB
    case 3:  // palette, decoded to BGR
      layout.channels = 3;
      break;
    case 4:  // grey + alpha, decoded to BGRA
    case 6:  // RGBA
      layout.channels = 4;
      break;
    default:
      break;
  }
  if (!b.ok) return std::nullopt;
  return layout;
}

// First IFD: ImageWidth (256), ImageLength (257), BitsPerSample (258), SamplesPerPixel (277),
// each SHORT or LONG; a BitsPerSample list is read by its first value.
std::optional<ImageLayout> tiff_layout(ByteReader b) {
  b.big_endian = b.data[0] == 'M';
  const std::size_t ifd = b.u32(4);
  const std::uint32_t entries = b.u16(ifd);
  if (!b.ok) return std::nullopt;
  ImageLayout layout;
  std::array<bool, 4> seen{};  // width, height, bits per sample, samples per pixel
  for (std::uint32_t i = 0; i < entries && b.ok; ++i) {
    const std::size_t entry = ifd + 2 + 12 * std::size_t{i};
    const std::uint32_t tag = b.u16(entry);
    const std::uint32_t type = b.u16(entry + 2);
    const std::uint32_t count = b.u32(entry + 4);
    if (type != 3 && type != 4) continue;
    const std::size_t size = type == 3 ? 2 : 4;
    const std::size_t at = count * size <= 4 ? entry + 8 : b.u32(entry + 8);
    const std::uint32_t value = type == 3 ? b.u16(at) : b.u32(at);
    // The first of duplicate tags counts, as in libtiff (fuzz_image: a second ImageWidth of 0
    // hid a 38160 x 18700 px image from this check).
    const auto first = [&](int k) { return !std::exchange(seen[k], true); };
    if (tag == 256 && first(0)) layout.width = value;
    if (tag == 257 && first(1)) layout.height = value;
    if (tag == 258 && first(2)) layout.bytes_per_sample = value > 8 ? 2 : 1;
    if (tag == 277 && first(3)) layout.channels = value >= 3 ? (value >= 4 ? 4 : 3) : 1;
  }
  if (!b.ok || layout.width == 0 || layout.height == 0) return std::nullopt;
  return layout;
}

// The frame header SOFn (C0-CF but C4 DHT, C8 JPG, CC DAC): precision, height, width, components.
std::optional<ImageLayout> jpeg_layout(ByteReader b) {
  for (std::size_t at = 2; b.has(at, 4) && b.data[at] == 0xFF;) {
    const std::uint32_t marker = b.data[at + 1];
    if (marker == 0xDA || marker == 0xD9) break;
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      const ImageLayout layout{b.u16(at + 7), b.u16(at + 5), b.u8(at + 9) >= 3 ? 3 : 1, b.u8(at + 4) > 8 ? 2 : 1};
      if (!b.ok) return std::nullopt;
      return layout;
    }
    at += 2 + std::size_t{b.u16(at + 2)};
  }
  return std::nullopt;
}

// BITMAPINFOHEADER: width and height (signed, a negative height is top-down), bits per pixel.
std::optional<ImageLayout> bmp_layout(ByteReader b) {
  b.big_endian = false;
  if (b.u32(14) < 40) return std::nullopt;
  const auto width = static_cast<std::int32_t>(b.u32(18));
  const auto height = static_cast<std::int32_t>(b.u32(22));
  const std::uint32_t bits = b.u16(28);
  if (!b.ok) return std::nullopt;
  return ImageLayout{static_cast<std::uint64_t>(std::llabs(width)), static_cast<std::uint64_t>(std::llabs(height)),
                     bits == 32 ? 4 : 3, 1};
}

}  // namespace

std::optional<ImageLayout> read_image_layout(std::span<const unsigned char> bytes) {
  const ByteReader b{bytes};
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n", 8)) return png_layout(b);
  if (starts_with(bytes, "II*\0", 4) || starts_with(bytes, "MM\0*", 4)) return tiff_layout(b);
  if (starts_with(bytes, "\xFF\xD8", 2)) return jpeg_layout(b);
  if (starts_with(bytes, "BM", 2)) return bmp_layout(b);
  return std::nullopt;
}

double decode_bytes(const ImageLayout& layout) {
  const double pixels = static_cast<double>(layout.width) * static_cast<double>(layout.height);
  const double decoded = pixels * layout.channels * layout.bytes_per_sample;
  const double grey = layout.channels > 1 ? pixels * layout.bytes_per_sample : 0.0;
  return decoded + grey + pixels * 2.0;
}

}  // namespace shellfrag::imaging
