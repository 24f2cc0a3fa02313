#pragma once
// The scanning resolution stored in an image file's own metadata, read from the file bytes
// (OpenCV decodes pixels only). One pixel covers (25.4 / dpi_x) x (25.4 / dpi_y) mm^2.
//
//   PNG   pHYs chunk (before IDAT): pixels per metre, unit 1 = metre; unit 0 (aspect ratio
//         only) gives no resolution.
//   TIFF  first IFD, either byte order: XResolution (282), YResolution (283) as RATIONAL,
//         ResolutionUnit (296): 2 inch (also when absent, the TIFF 6.0 default), 3 cm,
//         1 none (no resolution).
//   JPEG  JFIF APP0: units 1 dots per inch, 2 dots per cm; 0 (aspect only) gives none.
//         Resolution kept only in EXIF (APP1) is not read.
//   BMP   BITMAPINFOHEADER biXPelsPerMeter / biYPelsPerMeter; 0 means not stated.
#include <optional>
#include <span>
#include <string>

namespace shellfrag::imaging {

struct Resolution {
  double dpi_x = 0.0;  // pixels per inch along a row
  double dpi_y = 0.0;  // pixels per inch along a column
  std::string source;  // "PNG pHYs", "TIFF XResolution/YResolution", "--dpi", ...

  // Area of one pixel in mm^2: (25.4 / dpi_x) * (25.4 / dpi_y).
  [[nodiscard]] double pixel_area_mm2() const { return (25.4 / dpi_x) * (25.4 / dpi_y); }
};

// Resolutions a scan can plausibly have, in dots per inch: [1, 100000]. Values outside
// (a PNG writer's 1 pixel per metre, a zero TIFF rational) are rejected, not used.
inline constexpr double min_dpi = 1.0;
inline constexpr double max_dpi = 100000.0;

// "[1, 100000] dots per inch", for messages.
std::string dpi_range_text();

// "dpi 0 is out of range: allowed [1, 100000] dots per inch" when `dpi` is absurd (<= 0,
// non-finite or outside [min_dpi, max_dpi]); "" when it is fine.
std::string dpi_problem(double dpi);

// The resolution stated in the bytes of an image file (PNG, TIFF, JPEG or BMP, told apart by
// their signatures); nullopt when the format carries none or says "no unit". A stated
// resolution outside [min_dpi, max_dpi] is an InputError naming `name` and the value.
std::optional<Resolution> parse_resolution(std::span<const unsigned char> bytes, const std::string& name);

}  // namespace shellfrag::imaging
