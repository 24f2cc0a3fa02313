// render-scan: unrolling (Lambert equal-area), Voronoi cells, packing, rasterisation, noise,
// and the round trip through scan_image, on hand-made icosphere runs (shell_run_fixture.hpp).
#include "shellfrag/imaging/render_scan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <set>

#include "imaging/shell_run_fixture.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/flat_pieces.hpp"
#include "shellfrag/imaging/page_layout.hpp"
#include "shellfrag/imaging/scan_image.hpp"
#include "shellfrag/imaging/scan_truth.hpp"
#include "shellfrag/imaging/shell_geometry.hpp"
#include "shellfrag/io/h5.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::imaging {
namespace {

using Vec3 = std::array<double, 3>;

ShellGeometry run(int levels, const std::function<std::int64_t(const Vec3&)>& rule, double radius = 1.0) {
  testing::TempDir dir;
  testing::write_icosphere_run(dir / "run.h5", levels, radius, rule);
  return read_shell_geometry(dir / "run.h5");
}

TEST(LambertEqualArea, CapOfAngleThetaMapsToDiscOfRadiusTwoSinHalfTheta) {
  // Area of a cap 2 pi (1 - cos theta) = area of a disc of radius 2 sin(theta / 2).
  const Vec3 c{0, 0, 1}, e1{1, 0, 0}, e2{0, 1, 0};
  for (const double theta : {0.1, 0.5, 1.0, 2.0, 3.0}) {
    for (const double phi : {0.0, 1.0, 4.0}) {
      const Vec3 u{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      const Point2 p = lambert_equal_area(u, c, e1, e2);
      EXPECT_NEAR(std::hypot(p[0], p[1]), 2 * std::sin(theta / 2), 1e-12);
      EXPECT_NEAR(std::atan2(p[1], p[0]), std::remainder(phi, 2 * std::numbers::pi), 1e-12);
    }
  }
}

TEST(VoronoiCells, IcosahedronCellsAreTheFivePentagonCornersAroundEachNode) {
  const ShellGeometry g = run(0, [](const Vec3&) { return std::int64_t{0}; });
  const auto cells = voronoi_cells(g);
  ASSERT_EQ(cells.size(), 12U);
  for (std::size_t i = 0; i < 12; ++i) {
    ASSERT_EQ(cells[i].size(), 5U);
    const Vec3 u = g.positions[i];
    // Each corner is a face centre of the icosahedron: the same angle from the node
    // (cos = 0.79465, the dodecahedron's circumradius geometry), and the corners are in order.
    for (std::size_t k = 0; k < 5; ++k) {
      const auto& v = cells[i][k];
      EXPECT_NEAR(u[0] * v[0] + u[1] * v[1] + u[2] * v[2], 0.7946544722917661, 1e-12);
      const auto& w = cells[i][(k + 1) % 5];
      EXPECT_NEAR(v[0] * w[0] + v[1] * w[1] + v[2] * w[2], 0.7453559924999299, 1e-12);  // adjacent corners
    }
  }
}

TEST(LayFlat, PiecesKeepTheirAreaAndTheirMassAndLieFromTheOrigin) {
  // Level 3: 642 nodes; octants plus single nodes near the north pole.
  const ShellGeometry g = run(3, testing::octants_with_singles(0.97), 2.0);
  const auto pieces = lay_flat(g, 45.0);
  double planar = 0, sphere = 0, mass = 0;
  std::int64_t nodes = 0;
  for (const auto& p : pieces) {
    planar += p.planar_area_mm2;
    sphere += p.sphere_area_mm2;
    mass += p.sim_mass;
    nodes += p.node_count;
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& cell : p.cells)
      for (const auto& q : cell) {
        x0 = std::min(x0, q[0]);
        y0 = std::min(y0, q[1]);
        x1 = std::max(x1, q[0]);
        y1 = std::max(y1, q[1]);
      }
    EXPECT_NEAR(x0, 0, 1e-9);
    EXPECT_NEAR(y0, 0, 1e-9);
    EXPECT_NEAR(x1, p.width_mm, 1e-9);
    EXPECT_NEAR(y1, p.height_mm, 1e-9);
    EXPECT_GE(p.width_mm, p.height_mm);  // lying on its long side
  }
  EXPECT_EQ(nodes, 642);
  EXPECT_NEAR(sphere, std::numbers::pi * 45.0 * 45.0, 1e-9 * sphere);  // 4 pi (D/2)^2
  // Straight edges between projected corners cut a little off each cell: a fraction of a per cent here.
  EXPECT_LT(planar, sphere);
  EXPECT_GT(planar, 0.99 * sphere);
  EXPECT_NEAR(mass, 4 * std::numbers::pi * 4.0 * 0.065, 1e-12);
  // An octant reaches 54.7 deg (the corner (1,1,1)/sqrt 3) from its centre, plus half a cell.
  const double widest = std::max_element(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) {
                          return a.angular_radius_deg < b.angular_radius_deg;
                        })->angular_radius_deg;
  EXPECT_GT(widest, 54.7);
  EXPECT_LT(widest, 62);
}

TEST(LayFlat, AFragmentCoveringTheWholeShellCannotBeLaidFlat) {
  const ShellGeometry g = run(1, [](const Vec3&) { return std::int64_t{0}; });
  const std::string message = testing::error_message_of<InputError>([&] { (void)lay_flat(g, 45); });
  EXPECT_NE(message.find("fragment 0 (42 of 42 nodes) covers the point opposite"), std::string::npos) << message;
}

// A shell with one node knocked out passes the antipode check (the point opposite the big
// fragment's centre lies in the missing node's cell), but the ring of cells around it folds
// over the cells further in (15 cells flip at level 3: +17% planar area if left unnoticed).
TEST(LayFlat, AShellWithOneNodeKnockedOutFoldsAndIsRefusedNamingTheFragment) {
  std::int64_t node = 0;
  const ShellGeometry g = run(3, [&](const Vec3&) { return std::int64_t{node++ == 100 ? 1 : 0}; });
  const std::string message = testing::error_message_of<InputError>([&] { (void)lay_flat(g, 45); });
  EXPECT_NE(message.find("fragment 0 (641 of 642 nodes) folds over itself"), std::string::npos) << message;
  // Every cell of a proper piece keeps its orientation: the octants lay flat.
  EXPECT_NO_THROW((void)lay_flat(run(3, testing::octants_with_singles(0.97)), 45));
}

TEST(PackBoxes, BoxesNeverOverlapKeepGapAndMarginAndThePageGrowsWhenNeeded) {
  std::vector<std::pair<int, int>> sizes;
  for (int i = 0; i < 60; ++i) sizes.emplace_back(10 + (i * 37) % 50, 5 + (i * 53) % 40);
  const PageSize& a4 = page_size("a4");
  const PageLayout small = pack_boxes(sizes, a4, 1.0, 10, 3);  // 1 px per mm: 210 x 297 px
  EXPECT_EQ(small.width_px, 210);
  EXPECT_GT(small.height_px, 297);
  EXPECT_TRUE(small.grown);
  const PageLayout big = pack_boxes(sizes, a4, 10.0, 10, 3);
  EXPECT_FALSE(big.grown);
  EXPECT_EQ(big.height_px, 2970);
  const PageLayout fit = pack_boxes(sizes, page_size("fit"), 10.0, 10, 3);
  EXPECT_FALSE(fit.grown);
  for (const PageLayout* l : {&small, &big, &fit}) {
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const PixelBox& a = l->boxes[i];
      EXPECT_EQ(a.w, sizes[i].first);
      EXPECT_EQ(a.h, sizes[i].second);
      EXPECT_GE(a.x, 10);
      EXPECT_GE(a.y, 10);
      EXPECT_LE(a.x + a.w, l->width_px - 10);
      EXPECT_LE(a.y + a.h, l->height_px - 10);
      for (std::size_t j = 0; j < i; ++j) {
        const PixelBox& b = l->boxes[j];
        const bool apart = a.x + a.w + 3 <= b.x || b.x + b.w + 3 <= a.x || a.y + a.h + 3 <= b.y || b.y + b.h + 3 <= a.y;
        EXPECT_TRUE(apart) << i << " and " << j;
      }
    }
  }
  EXPECT_LT(static_cast<double>(fit.width_px) * fit.height_px, 0.5 * big.width_px * big.height_px);
  EXPECT_THROW((void)page_size("a5"), UsageError);
}

RenderSettings low_res() {
  RenderSettings s;
  s.dpi = 150;
  s.page = "fit";
  s.dust_px = 5;
  return s;
}

TEST(RenderScan, EveryPieceIsOneSolidObjectOfItsTrueAreaAndTheScanGivesItBackExactly) {
  const ShellGeometry g = run(3, testing::octants_with_singles(0.97));
  const RenderSettings s = low_res();
  const RenderedScan r = render_scan(g, s);
  const double px_per_mm = s.dpi / 25.4;
  ASSERT_EQ(r.image.resolution->dpi_x, 150);
  std::set<std::uint16_t> levels(r.image.values.begin(), r.image.values.end());
  EXPECT_EQ(levels, (std::set<std::uint16_t>{piece_grey, page_grey}));
  const auto flat = lay_flat(g, s.shell_diameter_mm);
  for (std::size_t i = 0; i < r.pieces.size(); ++i) {
    const TruePiece& p = r.pieces[i];
    // Pixel mass = polygon area in px^2 up to a boundary error of order the outline length (the
    // cell edges that are not shared with another cell of the piece), of either sign.
    std::map<std::array<long, 4>, int> edges;
    const auto key = [](const Point2& a) {
      return std::array<long, 2>{std::lround(a[0] * 1e6), std::lround(a[1] * 1e6)};
    };
    for (const auto& cell : flat[i].cells) {
      for (std::size_t k = 0; k < cell.size(); ++k) {
        auto a = key(cell[k]), b = key(cell[(k + 1) % cell.size()]);
        if (b < a) std::swap(a, b);
        ++edges[{a[0], a[1], b[0], b[1]}];
      }
    }
    double outline = 0;
    for (const auto& [e, count] : edges) {
      if (count == 1) outline += std::hypot(static_cast<double>(e[2] - e[0]), static_cast<double>(e[3] - e[1])) * 1e-6;
    }
    outline *= px_per_mm;
    const double error = static_cast<double>(p.area_px) - p.flat.planar_area_mm2 * px_per_mm * px_per_mm;
    EXPECT_LT(std::abs(error), 0.3 * outline) << "piece " << i;
    EXPECT_EQ(p.hole_px, 0) << "piece " << i;  // octants and cells have no holes: adjacent cells leave no gap
  }
  // One 8-connected object per piece (the label image), and the scan finds exactly those.
  ScanSettings scan;
  scan.dust_px = s.dust_px;
  const ImageScan found = scan_image(r.image, scan);
  ASSERT_EQ(found.count(ObjectKind::fragment), static_cast<std::int64_t>(r.pieces.size()));
  std::vector<std::int64_t> want, got;
  for (const auto& p : r.pieces) want.push_back(p.area_px);
  for (const auto& o : found.objects) got.push_back(o.area_px);
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  // Object by object: same box, same centroid.
  for (const auto& o : found.objects) {
    const auto it = std::find_if(r.pieces.begin(), r.pieces.end(), [&](const TruePiece& p) {
      return p.bbox.x == o.bbox_x && p.bbox.y == o.bbox_y && p.bbox.w == o.bbox_w && p.bbox.h == o.bbox_h;
    });
    ASSERT_NE(it, r.pieces.end());
    EXPECT_EQ(it->area_px, o.area_px);
    EXPECT_NEAR(it->cx, o.cx, 1e-9);
  }
}

// Centre sampling is unbiased: pixel mass / (planar area in px^2) averages 1 for one-node
// pieces and for large ones (a fill plus outline gave +18% for one node at 200 dpi, +7% for
// large pieces). Level 4 (2562 nodes), single nodes above z = 0.5 (~640), octants below, with
// three seeds (each piece at a seeded sub-pixel offset).
TEST(RenderScan, PixelMassOverPlanarAreaAveragesOneForSmallAndLargePieces) {
  const ShellGeometry g = run(4, testing::octants_with_singles(0.5));
  RenderSettings s = low_res();
  s.dpi = 200;
  std::vector<double> single, large;
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    s.seed = seed;
    const RenderedScan r = render_scan(g, s);
    const double px2 = std::pow(s.dpi / 25.4, 2);
    for (const auto& p : r.pieces) {
      const double ratio = static_cast<double>(p.area_px) / (p.flat.planar_area_mm2 * px2);
      (p.flat.node_count == 1 ? single : large).push_back(ratio);
    }
  }
  ASSERT_GT(single.size(), 1000U);
  ASSERT_GE(large.size(), 12U);
  const auto mean_sd = [](const std::vector<double>& v) {
    double m = 0, q = 0;
    for (const double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (const double x : v) q += (x - m) * (x - m);
    return std::pair{m, std::sqrt(q / static_cast<double>(v.size() - 1))};
  };
  const auto [m1, sd1] = mean_sd(single);
  const auto [ml, sdl] = mean_sd(large);
  // One cell is ~180 px at 200 dpi: per-piece error a few per cent, mean within 4 standard errors of 1.
  EXPECT_NEAR(m1, 1.0, 4 * sd1 / std::sqrt(static_cast<double>(single.size()))) << "sd " << sd1;
  EXPECT_LT(sd1, 0.08);
  EXPECT_NEAR(ml, 1.0, 2e-3) << "sd " << sdl;  // octants: tens of thousands of px
}

TEST(RenderScan, PiecesBelowTheDustCutOffAreFlaggedAndCountedInTheTotal) {
  // At 50 dpi a single cell of the level-3 sphere (45 mm shell, 9.9 mm^2) has about 40-60 px:
  // below a cut-off of 80; an octant has thousands.
  const ShellGeometry g = run(3, testing::octants_with_singles(0.97));
  RenderSettings s = low_res();
  s.dpi = 50;
  s.dust_px = 80;
  const RenderedScan r = render_scan(g, s);
  const MassSample truth = truth_sample(r, s, g);
  std::int64_t below = 0, total = 0;
  for (const auto& p : r.pieces) {
    below += p.below_dust(s.dust_px) ? 1 : 0;
    total += p.area_px;
  }
  EXPECT_GT(below, 0);
  EXPECT_EQ(truth.masses.size() + static_cast<std::size_t>(below), r.pieces.size());
  EXPECT_EQ(truth.total_mass, static_cast<double>(total));
  EXPECT_EQ(truth.resolution_limit, 80);
  ScanSettings scan;
  scan.dust_px = s.dust_px;
  const ImageScan found = scan_image(r.image, scan);
  EXPECT_EQ(found.count(ObjectKind::fragment), static_cast<std::int64_t>(truth.masses.size()));
  EXPECT_EQ(found.count(ObjectKind::dust), below);
  EXPECT_EQ(found.total_px(), total);
}

// Specks as large as the range allows (half of a 100000 px cut-off): each grows in time linear
// in its size (membership by hash; a search of its pixel list took minutes), stays one connected
// speck of at most its target, and is the same for the same seed.
TEST(RenderScan, LargeDustSpecksGrowToTheirSizeAndAreSeeded) {
  const ShellGeometry g = run(3, testing::octants_with_singles(0.97));
  RenderSettings s = low_res();
  s.page = "a4";
  s.dpi = 150;
  s.dust_px = 100000;
  s.dust_specks = 4;
  const RenderedScan a = render_scan(g, s);
  const RenderedScan b = render_scan(g, s);
  EXPECT_EQ(a.speck_px, b.speck_px);
  EXPECT_EQ(a.labels, b.labels);
  ASSERT_EQ(a.speck_px.size() + static_cast<std::size_t>(a.specks_not_placed), 4U);
  std::int64_t dust = 0;
  for (const auto px : a.speck_px) {
    EXPECT_GE(px, 1);
    EXPECT_LE(px, 50000);
    dust += px;
  }
  EXPECT_GT(dust, 10000);  // targets are uniform in [1, 50000]: four of them are not all tiny
  EXPECT_EQ(std::count(a.labels.begin(), a.labels.end(), -1), dust);
}

TEST(RenderScan, NoiseIsSeededAndTheScanRecoversTheMassesWithinAFewPerCent) {
  const ShellGeometry g = run(3, testing::octants_with_singles(0.97));
  RenderSettings s = low_res();
  s.dpi = 300;
  s.dust_px = 20;
  s.blur_px = 1.0;
  s.illumination = 0.08;
  s.noise = 4;
  s.dust_specks = 30;
  const RenderedScan a = render_scan(g, s);
  const RenderedScan b = render_scan(g, s);
  EXPECT_EQ(a.image.values, b.image.values);
  s.seed = 2;
  const RenderedScan c = render_scan(g, s);
  EXPECT_NE(a.image.values, c.image.values);
  EXPECT_EQ(a.speck_px.size(), 30U);
  for (const auto px : a.speck_px) {
    EXPECT_GE(px, 1);
    EXPECT_LE(px, 10);  // half the dust cut-off
  }
  ScanSettings scan;
  scan.dust_px = s.dust_px;
  const ImageScan found = scan_image(a.image, scan);
  ASSERT_EQ(found.count(ObjectKind::fragment), static_cast<std::int64_t>(a.pieces.size()));
  // Match by box overlap; each piece's scanned area within 3% of the truth.
  for (const auto& p : a.pieces) {
    const auto it = std::min_element(found.objects.begin(), found.objects.end(), [&](const auto& x, const auto& y) {
      return std::hypot(x.cx - p.cx, x.cy - p.cy) < std::hypot(y.cx - p.cx, y.cy - p.cy);
    });
    EXPECT_LT(std::hypot(it->cx - p.cx, it->cy - p.cy), 1.0);
    EXPECT_NEAR(static_cast<double>(it->area_px), static_cast<double>(p.area_px),
                0.03 * static_cast<double>(p.area_px));
  }
}

TEST(RenderScan, SettingsOutOfRangeAreUsageErrorsNamingTheOption) {
  const auto message = [](RenderSettings s) {
    try {
      validate(s);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RenderSettings s;
  s.dpi = 0;
  EXPECT_EQ(message(s), "--dpi 0: out of range, allowed [50, 4800] dots per inch");
  s = {};
  s.noise = -1;
  EXPECT_EQ(message(s), "--noise -1: out of range, allowed [0, 50] grey levels");
  s = {};
  s.shell_diameter_mm = 1;
  EXPECT_EQ(message(s), "--shell-diameter-mm 1: out of range, allowed (1, 1000] mm");
  s = {};
  s.page = "A4";
  EXPECT_NE(message(s).find("did you mean 'a4'"), std::string::npos) << message(s);
}

TEST(ShellGeometry, BadRunFilesNameTheFileAndTheDataset) {
  testing::TempDir dir;
  {
    h5::File f = h5::File::create(dir / "empty.h5");
    f.close();
  }
  const std::string message =
      testing::error_message_of<InputError>([&] { (void)read_shell_geometry(dir / "empty.h5"); });
  EXPECT_NE(message.find("empty.h5: no /particles/shell/initial_position"), std::string::npos) << message;
  testing::write_icosphere_run(dir / "bad.h5", 1, 1.0, [](const Vec3& u) { return u[2] > 0 ? 0 : 99; });
  EXPECT_THROW((void)read_shell_geometry(dir / "bad.h5"), InputError);  // id 99 >= 42 nodes
  EXPECT_THROW((void)read_shell_geometry(dir / "missing.h5"), InputError);
}

}  // namespace
}  // namespace shellfrag::imaging
