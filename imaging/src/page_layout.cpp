#include "shellfrag/imaging/page_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/nearest_name.hpp"

namespace shellfrag::imaging {
namespace {

constexpr std::array<PageSize, 3> sizes_table{{
    {"a4", 210, 297, "A4, 210 x 297 mm (a flatbed scanner's glass)"},
    {"letter", 215.9, 279.4, "US letter, 215.9 x 279.4 mm"},
    {"fit", 0, 0, "just big enough for the pieces (smallest file)"},
}};

}  // namespace

std::span<const PageSize> page_sizes() { return sizes_table; }

const PageSize& page_size(std::string_view name) {
  std::vector<std::string> names;
  for (const auto& p : sizes_table) {
    if (p.name == name) return p;
    names.emplace_back(p.name);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw UsageError("--page " + std::string(name) + ": unknown page size" + did_you_mean(name, names) + "; allowed " +
                   list);
}

PageLayout pack_boxes(std::span<const std::pair<int, int>> sizes, const PageSize& page, double px_per_mm, int margin_px,
                      int gap_px) {
  PageLayout layout;
  int widest = 0;
  double area = 0;
  for (const auto& [w, h] : sizes) {
    widest = std::max(widest, w);
    area += static_cast<double>(w + gap_px) * static_cast<double>(h + gap_px);
  }
  const int named_w = static_cast<int>(std::ceil(page.width_mm * px_per_mm));
  const int named_h = static_cast<int>(std::ceil(page.height_mm * px_per_mm));
  int width = named_w;
  if (page.width_mm == 0) width = static_cast<int>(std::ceil(std::sqrt(area) * 1.1)) + 2 * margin_px;
  const int needed_w = widest + 2 * margin_px;
  if (width < needed_w) {
    layout.grown = page.width_mm > 0;
    width = needed_w;
  }
  std::vector<std::size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sizes[a].second != sizes[b].second ? sizes[a].second > sizes[b].second : sizes[a].first > sizes[b].first;
  });
  layout.boxes.resize(sizes.size());
  int x = margin_px, y = margin_px, row = 0;
  for (const auto i : order) {
    const auto [w, h] = sizes[i];
    if (x > margin_px && x + w > width - margin_px) {
      y += row + gap_px;
      x = margin_px;
      row = 0;
    }
    layout.boxes[i] = {x, y, w, h};
    x += w + gap_px;
    row = std::max(row, h);
  }
  const int needed_h = y + row + margin_px;
  int height = page.height_mm == 0 ? needed_h : named_h;
  if (height < needed_h) {
    layout.grown = true;
    height = needed_h;
  }
  layout.width_px = width;
  layout.height_px = height;
  return layout;
}

}  // namespace shellfrag::imaging
