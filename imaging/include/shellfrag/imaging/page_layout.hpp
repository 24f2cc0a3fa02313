#pragma once
// Where the pieces of a rendered scan lie on the page: shelf packing (next fit, pieces sorted
// by decreasing height) of their pixel boxes, left to right in rows, with a gap between
// boxes and a margin to the page edge, so that no two pieces touch and none touches the edge.
// The page is a named size (table below); when the pieces do not fit, it grows (wider for a
// piece wider than the page, taller for more rows) and says so.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shellfrag::imaging {

struct PageSize {
  std::string_view name;
  double width_mm = 0;   // 0: chosen to fit the pieces (about square)
  double height_mm = 0;  // 0: as tall as the pieces need
  std::string_view description;
};

// The named page sizes: a4 (210 x 297 mm, a flatbed scanner's glass), letter, and fit (just
// big enough for the pieces: the smallest files).
std::span<const PageSize> page_sizes();
// The size named `name`; UsageError listing the names (and the nearest) otherwise.
const PageSize& page_size(std::string_view name);

struct PixelBox {
  int x = 0, y = 0, w = 0, h = 0;
};

struct PageLayout {
  int width_px = 0, height_px = 0;
  std::vector<PixelBox> boxes;  // one per input size, in input order
  bool grown = false;           // the page was enlarged beyond its named size
};

// Packs boxes of sizes (w, h) px. `px_per_mm` converts the page size; margin_px and gap_px
// >= 1. Boxes never overlap and stay gap_px apart and margin_px from the edge.
PageLayout pack_boxes(std::span<const std::pair<int, int>> sizes, const PageSize& page, double px_per_mm, int margin_px,
                      int gap_px);

}  // namespace shellfrag::imaging
