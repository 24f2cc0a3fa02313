#pragma once
// A scanned image as grey values, read without exposing OpenCV to the rest of the program.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "shellfrag/imaging/image_resolution.hpp"

namespace shellfrag::imaging {

struct GreyImage {
  int width = 0;
  int height = 0;
  int bit_depth = 8;                                    // 8 or 16: the range of `values` is [0, 2^bit_depth - 1]
  int source_channels = 1;                              // 1 grey, 3 colour, 4 colour with alpha
  std::vector<std::uint16_t> values;                    // row-major, width * height grey values
  std::optional<Resolution> resolution = std::nullopt;  // from the file's metadata (image_resolution.hpp)
};

// The text of a PNG's tEXt chunk with keyword "Comment" (before IDAT), empty if none or not a
// PNG; reads only the chunks before the image data. InputError naming a missing file.
// render-scan writes "synthetic: ..." there (write_grey_image's `comment`).
std::string read_image_comment(const std::filesystem::path& path);

// Whether a file comment marks the image as synthetic (starts with "synthetic").
[[nodiscard]] inline bool is_synthetic_comment(const std::string& comment) {
  return comment.rfind("synthetic", 0) == 0;
}

// Whether read_grey_image takes the resolution from the file's metadata. `ignore` when the
// user states it (--dpi), so that a file claiming an absurd one can still be used, and for a
// flat, whose resolution plays no part.
enum class FileResolution { read, ignore };

// Reads PNG, TIFF (8 and 16 bit), JPEG or BMP. Colour is converted to grey by the luma rule
// of ITU-R BT.601, Y = 0.299 R + 0.587 G + 0.114 B (OpenCV's cvtColor); alpha is dropped.
// With FileResolution::read the resolution comes from the file's metadata (see
// image_resolution.hpp), nullopt if none; with `ignore` it is nullopt. Throws InputError
// naming the file when it is missing, not a readable image, or empty, or (with `read`) when
// its metadata states an absurd resolution.
GreyImage read_grey_image(const std::filesystem::path& path, FileResolution resolution = FileResolution::read);

// Writes `image` as PNG, TIFF or BMP (chosen by the extension; 16-bit needs PNG or TIFF),
// through a temporary name and rename. A resolution is written into PNG (pHYs, whole pixels
// per metre, so 600 dpi reads back as 599.9988) and TIFF (whole dots per inch); BMP and
// JPEG get none. `png_compression` 0..9 is the zlib level of a PNG (9: smallest file, slowest);
// -1 OpenCV's fast default. A non-empty `comment` goes into a PNG's tEXt "Comment" chunk
// (ignored for other formats). Throws InputError naming the file on failure.
void write_grey_image(const GreyImage& image, const std::filesystem::path& path, int png_compression = -1,
                      const std::string& comment = {});

// True when OpenCV recognises the file's bytes as an image format it can decode.
bool looks_like_image(const std::filesystem::path& path);

}  // namespace shellfrag::imaging
