#include "shellfrag/imaging/render_scan.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <unordered_set>

#include "cv_image.hpp"
#include "scanner_noise.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::imaging {
namespace {

void check(bool ok, const std::string& option, double value, const std::string& range) {
  if (!ok) throw UsageError(option + " " + shortest_decimal(value) + ": out of range, allowed " + range);
}

// Centre-sampling fill of one polygon (vertices in px, pixel (x, y) covers [x, x+1) x [y, y+1)):
// a pixel gets `value` when its centre (x + 1/2, y + 1/2) lies inside, by the half-open rule
// (an edge crosses row centre yc when y_lo <= yc < y_hi; a centre exactly on a crossing at xc
// belongs to the span that starts there). Each edge's crossing is computed from its endpoints
// in one canonical order, so the two cells that share an edge get the bit-identical crossing:
// every centre on it goes to exactly one of them (no gap, no double pixel), and the expected
// pixel count is the polygon's area (unbiased, unlike a fill plus outline).
void fill_by_centres(const std::vector<Point2>& poly, std::int32_t value, std::vector<std::int32_t>& labels, int w,
                     int h) {
  double y_lo = 1e300, y_hi = -1e300;
  for (const auto& p : poly) {
    y_lo = std::min(y_lo, p[1]);
    y_hi = std::max(y_hi, p[1]);
  }
  const int first = std::max(0, static_cast<int>(std::ceil(y_lo - 0.5)));
  const int last = std::min(h - 1, static_cast<int>(std::ceil(y_hi - 0.5)) - 1);
  std::vector<double> xs;
  for (int y = first; y <= last; ++y) {
    const double yc = y + 0.5;
    xs.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      Point2 a = poly[k], b = poly[(k + 1) % poly.size()];
      if (b[1] < a[1] || (b[1] == a[1] && b[0] < a[0])) std::swap(a, b);
      if (a[1] <= yc && yc < b[1]) xs.push_back(a[0] + (yc - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
    }
    std::sort(xs.begin(), xs.end());
    std::int32_t* row = labels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int x0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int x1 = std::min(w, static_cast<int>(std::ceil(xs[k + 1] - 0.5)));
      for (int x = x0; x < x1; ++x) row[x] = value;
    }
  }
}

// Places `count` specks of 1 .. max_px pixels grown at random on free background
// (label 0 within 3 px of every speck pixel), labelling them -1.
void draw_dust(std::vector<std::int32_t>& labels, int w, int h, std::int64_t count, std::int64_t max_px,
               std::mt19937_64& rng, RenderedScan& out) {
  const auto at = [&](int x, int y) -> std::int32_t& {
    return labels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
  };
  constexpr int clearance = 3;
  const auto free_around = [&](int x, int y) {
    if (x < clearance || y < clearance || x >= w - clearance || y >= h - clearance) return false;
    for (int yy = y - clearance; yy <= y + clearance; ++yy)
      for (int xx = x - clearance; xx <= x + clearance; ++xx)
        if (at(xx, yy) != 0) return false;
    return true;
  };
  const std::array<std::array<int, 2>, 4> steps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  for (std::int64_t s = 0; s < count; ++s) {
    const auto target = 1 + static_cast<std::int64_t>(unit_uniform(rng) * static_cast<double>(max_px));
    bool placed = false;
    for (int attempt = 0; attempt < 50 && !placed; ++attempt) {
      const int x0 = static_cast<int>(unit_uniform(rng) * w), y0 = static_cast<int>(unit_uniform(rng) * h);
      if (!free_around(x0, y0)) continue;
      std::vector<std::array<int, 2>> pixels{{x0, y0}};
      // Membership by hash, not by a search of `pixels`: that made a speck of n pixels cost
      // O(n^2) (50,000-pixel specks took minutes). The same draws and the same specks.
      std::unordered_set<std::int64_t> in_speck{static_cast<std::int64_t>(y0) * w + x0};
      // Grow by 4-neighbours of random speck pixels while they are free.
      for (int tries = 0; static_cast<std::int64_t>(pixels.size()) < target && tries < 20 * target; ++tries) {
        const auto& p = pixels[static_cast<std::size_t>(unit_uniform(rng) * static_cast<double>(pixels.size()))];
        const auto& d = steps[static_cast<std::size_t>(unit_uniform(rng) * 4)];
        const int x = p[0] + d[0], y = p[1] + d[1];
        if (in_speck.contains(static_cast<std::int64_t>(y) * w + x)) continue;
        if (!free_around(x, y)) continue;
        pixels.push_back({x, y});
        in_speck.insert(static_cast<std::int64_t>(y) * w + x);
      }
      for (const auto& p : pixels) at(p[0], p[1]) = -1;
      out.speck_px.push_back(static_cast<std::int64_t>(pixels.size()));
      placed = true;
    }
    if (!placed) ++out.specks_not_placed;
  }
}

// Pixel counts, centroids, boxes and enclosed holes of every piece.
void measure(RenderedScan& out, int w, int h) {
  const auto& labels = out.labels;
  std::vector<double> sx(out.pieces.size()), sy(out.pieces.size());
  std::vector<std::array<int, 4>> box(out.pieces.size(), {w, h, -1, -1});
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::int32_t l =
          labels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (l <= 0) continue;
      const auto i = static_cast<std::size_t>(l - 1);
      ++out.pieces[i].area_px;
      sx[i] += x;
      sy[i] += y;
      box[i] = {std::min(box[i][0], x), std::min(box[i][1], y), std::max(box[i][2], x), std::max(box[i][3], y)};
    }
  }
  for (std::size_t i = 0; i < out.pieces.size(); ++i) {
    auto& p = out.pieces[i];
    if (p.area_px == 0) {
      throw InputError("render-scan: fragment " + std::to_string(p.flat.fragment) +
                       " covers no pixel centre at this resolution; raise --dpi");
    }
    p.cx = sx[i] / static_cast<double>(p.area_px);
    p.cy = sy[i] / static_cast<double>(p.area_px);
    p.bbox = {box[i][0], box[i][1], box[i][2] - box[i][0] + 1, box[i][3] - box[i][1] + 1};
  }
  // Holes: 4-connected components of non-piece pixels (the dual of scan's 8-connectivity)
  // that do not reach the page edge; the pixel above a component's first pixel is the piece.
  cv::Mat background(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    auto* row = background.ptr<unsigned char>(y);
    for (int x = 0; x < w; ++x)
      row[x] = labels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] <= 0;
  }
  cv::Mat component;
  const int n = cv::connectedComponents(background, component, 4, CV_32S);
  std::vector<std::int32_t> owner(static_cast<std::size_t>(n), 0);  // 0 unknown, -1 outside, else label
  for (int x = 0; x < w; ++x) {
    owner[static_cast<std::size_t>(component.at<int>(0, x))] = -1;
    owner[static_cast<std::size_t>(component.at<int>(h - 1, x))] = -1;
  }
  for (int y = 0; y < h; ++y) {
    owner[static_cast<std::size_t>(component.at<int>(y, 0))] = -1;
    owner[static_cast<std::size_t>(component.at<int>(y, w - 1))] = -1;
  }
  for (int y = 1; y < h; ++y) {
    const int* row = component.ptr<int>(y);
    for (int x = 0; x < w; ++x) {
      if (background.at<unsigned char>(y, x) == 0) continue;
      auto& o = owner[static_cast<std::size_t>(row[x])];
      if (o == 0)
        o = labels[static_cast<std::size_t>(y - 1) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (o > 0) ++out.pieces[static_cast<std::size_t>(o - 1)].hole_px;
    }
  }
}

// Every pixel of piece L has only L or page/dust around it (8-neighbourhood): pieces never touch.
void check_separated(const std::vector<std::int32_t>& labels, int w, int h) {
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const std::int32_t l =
          labels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (l <= 0) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int32_t m =
              labels[static_cast<std::size_t>(y + dy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x + dx)];
          if (m != 0 && m != l) throw std::logic_error("render_scan: two pieces touch");
        }
    }
  }
}

}  // namespace

void validate(const RenderSettings& s) {
  check(s.dpi >= 50 && s.dpi <= 4800, "--dpi", s.dpi, "[50, 4800] dots per inch");
  check(s.shell_diameter_mm > 1 && s.shell_diameter_mm <= 1000, "--shell-diameter-mm", s.shell_diameter_mm,
        "(1, 1000] mm");
  check(s.margin_mm >= 0.1 && s.margin_mm <= 100, "--margin-mm", s.margin_mm, "[0.1, 100] mm");
  check(s.gap_mm >= 0.1 && s.gap_mm <= 100, "--gap-mm", s.gap_mm, "[0.1, 100] mm");
  check(s.dust_px >= 1 && s.dust_px <= 1000000, "--dust", static_cast<double>(s.dust_px), "[1, 1000000] px");
  check(s.blur_px >= 0 && s.blur_px <= 20, "--blur", s.blur_px, "[0, 20] px");
  check(s.illumination >= 0 && s.illumination <= 0.5, "--illumination", s.illumination, "[0, 0.5]");
  check(s.noise >= 0 && s.noise <= 50, "--noise", s.noise, "[0, 50] grey levels");
  check(s.dust_specks >= 0 && s.dust_specks <= 1000000, "--dust-specks", static_cast<double>(s.dust_specks),
        "[0, 1000000]");
  (void)page_size(s.page);
}

RenderedScan render_scan(const ShellGeometry& shell, const RenderSettings& settings, const RenderProgress& progress) {
  validate(settings);
  const auto report = [&](std::string_view stage, double fraction) {
    if (progress) progress(stage, fraction);
  };
  RenderedScan out;
  const double px_per_mm = settings.dpi / 25.4;
  report("laying pieces flat", 0);
  std::vector<FlatPiece> flat = lay_flat(shell, settings.shell_diameter_mm);

  // Pixel boxes: the piece's extent plus one pixel each side for the outline and rounding.
  std::vector<std::pair<int, int>> sizes;
  sizes.reserve(flat.size());
  for (const auto& p : flat) {
    sizes.emplace_back(static_cast<int>(std::ceil(p.width_mm * px_per_mm)) + 3,
                       static_cast<int>(std::ceil(p.height_mm * px_per_mm)) + 3);
  }
  const int margin_px = std::max(2, static_cast<int>(std::lround(settings.margin_mm * px_per_mm)));
  const int gap_px = std::max(3, static_cast<int>(std::lround(settings.gap_mm * px_per_mm)));
  const PageLayout layout = pack_boxes(sizes, page_size(settings.page), px_per_mm, margin_px, gap_px);
  const int w = layout.width_px, h = layout.height_px;
  if (static_cast<double>(w) * h > 1.5e9) {
    throw InputError("render-scan: the page would be " + std::to_string(w) + " x " + std::to_string(h) + " px at " +
                     shortest_decimal(settings.dpi) + " dpi (over 1.5e9 pixels); lower --dpi");
  }
  out.page_width_mm = w / px_per_mm;
  out.page_height_mm = h / px_per_mm;
  out.page_grown = layout.grown;

  // Rasterise into a label image (piece i + 1) by pixel centres: each pixel belongs to the cell
  // that contains its centre (fill_by_centres), so cells that share an edge split its pixels.
  out.labels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  // Each piece sits at a seeded random sub-pixel offset in its box (which has a pixel to spare
  // each side): with the pixel grid in random phase, the pixel count's expectation is the area
  // exactly, also for a set of near-identical cells. Own stream, so the noise draws stay as they were.
  std::mt19937_64 phase(settings.seed ^ 0x9e3779b97f4a7c15ULL);
  double planar = 0, sphere = 0;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const PixelBox& box = layout.boxes[i];
    const auto value = static_cast<std::int32_t>(i + 1);
    const double ox = box.x + 1.0 + unit_uniform(phase), oy = box.y + 1.0 + unit_uniform(phase);
    std::vector<Point2> poly;
    for (const auto& cell : flat[i].cells) {
      poly.clear();
      for (const auto& p : cell) poly.push_back({ox + p[0] * px_per_mm, oy + p[1] * px_per_mm});
      fill_by_centres(poly, value, out.labels, w, h);
    }
    planar += flat[i].planar_area_mm2;
    sphere += flat[i].sphere_area_mm2;
    out.max_angular_radius_deg = std::max(out.max_angular_radius_deg, flat[i].angular_radius_deg);
    flat[i].cells = {};
    TruePiece piece;
    piece.flat = std::move(flat[i]);
    out.pieces.push_back(std::move(piece));
    report("rasterising pieces", static_cast<double>(i + 1) / static_cast<double>(flat.size()));
  }
  out.planar_to_sphere = sphere > 0 ? planar / sphere : 0;
  check_separated(out.labels, w, h);

  std::mt19937_64 rng(settings.seed);
  // Specks stay below half the cut-off, so that blur and noise do not lift one over it.
  if (settings.dust_specks > 0) {
    draw_dust(out.labels, w, h, settings.dust_specks, std::max<std::int64_t>(1, settings.dust_px / 2), rng, out);
  }
  measure(out, w, h);

  report("scanner blur and noise", 0);
  cv::Mat grey(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    auto* row = grey.ptr<float>(y);
    const std::int32_t* l = out.labels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) row[x] = l[x] == 0 ? static_cast<float>(page_grey) : static_cast<float>(piece_grey);
  }
  blur_image(grey, settings.blur_px);
  uneven_illumination(grey, settings.illumination, rng);
  gaussian_noise(grey, settings.noise, rng);

  out.image.width = w;
  out.image.height = h;
  out.image.bit_depth = 8;
  out.image.source_channels = 1;
  out.image.resolution = Resolution{settings.dpi, settings.dpi, "render-scan"};
  out.image.values.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) {
    const auto* row = grey.ptr<float>(y);
    std::uint16_t* dst = out.image.values.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) dst[x] = static_cast<std::uint16_t>(std::clamp(std::lround(row[x]), 0L, 255L));
  }
  return out;
}

}  // namespace shellfrag::imaging
