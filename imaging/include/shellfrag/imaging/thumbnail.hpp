#pragma once
// A small PNG of an image file, for pages that show many scans (the report's overlay
// thumbnails): decoded, shrunk by area averaging (OpenCV INTER_AREA, no aliasing of thin
// outlines) so that its longer side is at most `max_side` px, and encoded as PNG bytes.
// Colour stays colour. Lets the report embed images without seeing OpenCV.
#include <filesystem>
#include <vector>

namespace shellfrag::imaging {

struct Thumbnail {
  std::vector<unsigned char> png;  // the encoded PNG
  int width = 0, height = 0;       // of the thumbnail
  int source_width = 0, source_height = 0;
};

// InputError naming the file when it is missing or not a readable image; max_side >= 16.
Thumbnail png_thumbnail(const std::filesystem::path& image, int max_side);

}  // namespace shellfrag::imaging
