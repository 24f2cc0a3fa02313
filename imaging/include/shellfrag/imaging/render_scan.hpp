#pragma once
// `shellfrag render-scan`: a simulated run as the scan of its pieces, with ground truth for the
// imaging module. Every fragment is laid flat (flat_pieces.hpp: Voronoi cells unrolled by an
// equal-area map, scaled to a shell of the given diameter), the pieces are packed on a page
// (page_layout.hpp) and rasterised by pixel centres: a pixel belongs to the cell that contains
// its centre, with a half-open rule on shared edges (adjacent cells of one piece leave no gap
// and share no pixel; the pixel count is an unbiased estimate of the planar area in px^2, error
// of order the outline length in px, mean zero), dark pieces (grey 70) on a light page (grey
// 230). The true pixel mass of a piece is its exact pixel count after rasterising, before noise.
//
// Scanner noise, all optional and seeded, applied in this order to the two-level image:
//   blur          Gaussian point-spread of the optics, sigma in px;
//   illumination  uneven lamp: brightness falls linearly by this fraction across the page
//                 along a random direction (multiplicative, like a real lamp profile);
//   noise         Gaussian sensor noise, sigma in grey levels, then rounding to 8 bit;
//   dust specks   dark blobs of 1 .. dust_px / 2 pixels (4-connected random growth; half the
//                 cut-off, so that blur and noise do not lift one over it), on the
//                 background at least 3 px from any piece and each other (dust on a dark
//                 piece is invisible; dust touching one would merge with it: not modelled).
// Without noise the image has two grey levels and `shellfrag scan --no-fill-holes --dust D`
// gives back the true masses exactly (tests/cli/render_scan_cli_test.cpp). The truth is a
// piece's own pixels, holes excluded: a hole in a shell piece is no mass (and here it is
// usually where another fragment was, which lies elsewhere on the page and is counted there);
// scan's default fills holes and then measures area_px + hole_px.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/imaging/flat_pieces.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/page_layout.hpp"
#include "shellfrag/imaging/shell_geometry.hpp"

namespace shellfrag::imaging {

// What the user sets; validate() before use. Ranges in validate()'s messages.
struct RenderSettings {
  double dpi = 600;               // scanner resolution [dots per inch], [50, 4800]
  double shell_diameter_mm = 45;  // the shell's diameter (a hen's egg: about 45 mm), (1, 1000]
  std::string page = "a4";        // page_sizes(): a4, letter, fit
  double margin_mm = 10;          // free border of the page, [0.1, 100]
  double gap_mm = 2;              // least distance between two pieces' boxes, [0.1, 100]
  std::int64_t dust_px = 20;      // the dust cut-off the truth is stated for (scan --dust), [1, 10^6]
  double blur_px = 0;             // Gaussian blur sigma [px], [0, 20]
  double illumination = 0;        // relative brightness drop across the page, [0, 0.5]
  double noise = 0;               // Gaussian noise sigma [grey levels], [0, 50]
  std::int64_t dust_specks = 0;   // number of dust specks, [0, 10^6]
  std::uint64_t seed = 1;         // fixes every random draw

  [[nodiscard]] bool noisy() const { return blur_px > 0 || illumination > 0 || noise > 0 || dust_specks > 0; }
};

// UsageError naming the option (--dpi, --shell-diameter-mm, ...), the value and the range.
void validate(const RenderSettings& settings);

inline constexpr int page_grey = 230;
inline constexpr int piece_grey = 70;

// One piece on the page: what scan should find there.
struct TruePiece {
  FlatPiece flat;            // geometry (cells in mm are dropped after rendering)
  std::int64_t area_px = 0;  // exact pixel count (the true pixel mass)
  std::int64_t hole_px = 0;  // background pixels it encloses (scan fills them by default)
  double cx = 0, cy = 0;     // centroid of its pixels [px] (x = column)
  PixelBox bbox;             // its pixels' bounding box
  // Fewer true pixels than the dust cut-off: scan --no-fill-holes --dust D calls it dust.
  [[nodiscard]] bool below_dust(std::int64_t dust_px) const { return area_px < dust_px; }
};

struct RenderedScan {
  GreyImage image;                     // 8-bit, with the resolution (pHYs when written as PNG)
  std::vector<TruePiece> pieces;       // in fragment order
  std::vector<std::int64_t> speck_px;  // area of each dust speck drawn
  std::int64_t specks_not_placed = 0;  // specks for which no free place was found
  double page_width_mm = 0, page_height_mm = 0;
  bool page_grown = false;      // larger than the named page
  double planar_to_sphere = 0;  // sum planar_area / sum sphere_area over the pieces
  double max_angular_radius_deg = 0;
  std::vector<std::int32_t> labels;  // width * height: piece index + 1, 0 page, -1 dust (for tests)
};

// Where a rendering stands, for a progress line: the stage ("laying pieces flat",
// "rasterising pieces", "scanner blur and noise") and the fraction of it done, in [0, 1].
using RenderProgress = std::function<void(std::string_view stage, double fraction)>;

// Renders the shell. InputError from lay_flat (a fragment that cannot be laid flat) or when
// the page would exceed 1.5e9 pixels (lower --dpi). `progress` (may be empty) is called at each
// stage and after every piece rasterised.
RenderedScan render_scan(const ShellGeometry& shell, const RenderSettings& settings,
                         const RenderProgress& progress = {});

}  // namespace shellfrag::imaging
