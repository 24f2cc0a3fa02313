#include "shellfrag/imaging/image_resolution.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "byte_reader.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::imaging {
namespace {

constexpr double metres_per_inch = 0.0254;
constexpr double cm_per_inch = 2.54;

std::optional<Resolution> checked(double dpi_x, double dpi_y, std::string source, const std::string& name) {
  for (const double dpi : {dpi_x, dpi_y}) {
    const std::string problem = dpi_problem(dpi);
    if (!problem.empty()) throw InputError(name + ": " + source + " states " + problem + "; give --dpi to override");
  }
  return Resolution{dpi_x, dpi_y, std::move(source)};
}

// PNG: 8-byte signature, then chunks (length, type, data, CRC); pHYs must precede IDAT.
std::optional<Resolution> png_resolution(ByteReader b, const std::string& name) {
  for (std::size_t at = 8; b.has(at, 8);) {
    const std::uint32_t length = b.u32(at);
    const char* type = reinterpret_cast<const char*>(b.data.data() + at + 4);
    if (std::memcmp(type, "IDAT", 4) == 0 || std::memcmp(type, "IEND", 4) == 0) break;
    if (std::memcmp(type, "pHYs", 4) == 0 && length == 9 && b.has(at + 8, 9)) {
      const double x = b.u32(at + 8);
      const double y = b.u32(at + 12);
      if (b.u8(at + 16) != 1) return std::nullopt;  // unit unknown: aspect ratio only
      return checked(x * metres_per_inch, y * metres_per_inch, "PNG pHYs", name);
    }
    at += 12 + std::size_t{length};
  }
  return std::nullopt;
}

// TIFF: byte order mark, 42, offset of the first IFD; IFD = count, 12-byte entries.
std::optional<Resolution> tiff_resolution(ByteReader b, const std::string& name) {
  b.big_endian = b.data[0] == 'M';
  const std::size_t ifd = b.u32(4);
  const std::uint32_t entries = b.u16(ifd);
  if (!b.ok) return std::nullopt;
  double x = -1.0, y = -1.0;
  std::uint32_t unit = 2;  // inch, the default when ResolutionUnit is absent
  for (std::uint32_t i = 0; i < entries; ++i) {
    const std::size_t entry = ifd + 2 + 12 * std::size_t{i};
    const std::uint32_t tag = b.u16(entry);
    const std::uint32_t type = b.u16(entry + 2);
    if ((tag == 282 || tag == 283) && type == 5) {  // RATIONAL: numerator, denominator
      const std::size_t at = b.u32(entry + 8);
      const double num = b.u32(at);
      const double den = b.u32(at + 4);
      (tag == 282 ? x : y) = den > 0 ? num / den : 0.0;
    } else if (tag == 296 && type == 3) {  // SHORT, stored in the entry itself
      unit = b.u16(entry + 8);
    }
    if (!b.ok) return std::nullopt;
  }
  if (x < 0 || unit == 1) return std::nullopt;
  if (y < 0) y = x;
  const double scale = unit == 3 ? cm_per_inch : 1.0;
  return checked(x * scale, y * scale, "TIFF XResolution/YResolution", name);
}

// JPEG: SOI, then marker segments; JFIF APP0 = "JFIF\0", version, units, Xdensity, Ydensity.
std::optional<Resolution> jpeg_resolution(ByteReader b, const std::string& name) {
  for (std::size_t at = 2; b.has(at, 4) && b.data[at] == 0xFF;) {
    const std::uint32_t marker = b.data[at + 1];
    if (marker == 0xDA || marker == 0xD9) break;  // start of scan, end of image
    const std::uint32_t length = b.u16(at + 2);
    if (marker == 0xE0 && length >= 16 && b.has(at + 4, 14) && std::memcmp(b.data.data() + at + 4, "JFIF\0", 5) == 0) {
      const std::uint32_t units = b.u8(at + 11);
      const double x = b.u16(at + 12);
      const double y = b.u16(at + 14);
      if (units != 1 && units != 2) return std::nullopt;
      const double scale = units == 2 ? cm_per_inch : 1.0;
      return checked(x * scale, y * scale, "JPEG JFIF density", name);
    }
    at += 2 + std::size_t{length};
  }
  return std::nullopt;
}

// BMP: BITMAPFILEHEADER (14 bytes), then BITMAPINFOHEADER with the pixels per metre at 24/28.
std::optional<Resolution> bmp_resolution(ByteReader b, const std::string& name) {
  b.big_endian = false;
  const std::uint32_t header = b.u32(14);
  if (!b.ok || header < 40) return std::nullopt;  // an old OS/2 header carries none
  const double x = static_cast<std::int32_t>(b.u32(38));
  const double y = static_cast<std::int32_t>(b.u32(42));
  if (!b.ok || (x == 0 && y == 0)) return std::nullopt;
  return checked(x * metres_per_inch, y * metres_per_inch, "BMP pixels per metre", name);
}

}  // namespace

std::string dpi_problem(double dpi) {
  if (std::isfinite(dpi) && dpi >= min_dpi && dpi <= max_dpi) return "";
  return "dpi " + shortest_decimal(dpi) + " which is out of range: allowed " + dpi_range_text();
}

std::string dpi_range_text() {
  return "[" + std::to_string(static_cast<long>(min_dpi)) + ", " + std::to_string(static_cast<long>(max_dpi)) +
         "] dots per inch";
}

std::optional<Resolution> parse_resolution(std::span<const unsigned char> bytes, const std::string& name) {
  const ByteReader b{bytes};
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n", 8)) return png_resolution(b, name);
  if (starts_with(bytes, "II*\0", 4) || starts_with(bytes, "MM\0*", 4)) return tiff_resolution(b, name);
  if (starts_with(bytes, "\xFF\xD8", 2)) return jpeg_resolution(b, name);
  if (starts_with(bytes, "BM", 2)) return bmp_resolution(b, name);
  return std::nullopt;
}

}  // namespace shellfrag::imaging
