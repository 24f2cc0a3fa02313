#include "shellfrag/imaging/scan_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "scan_test_images.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/threshold.hpp"

namespace shellfrag::imaging {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

std::vector<std::int64_t> areas(const ImageScan& scan, ObjectKind kind = ObjectKind::fragment) {
  std::vector<std::int64_t> a;
  for (const auto& o : scan.objects) {
    if (o.kind == kind) a.push_back(o.area_px);
  }
  return a;
}

std::vector<std::int64_t> sorted(std::vector<std::int64_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Otsu, SplitsTwoLevelsInTheMiddleOfTheGap) {
  std::vector<std::uint64_t> h(256, 0);
  h[40] = 100;
  h[230] = 900;
  EXPECT_EQ(otsu_threshold(h), 134);  // every t in [40, 229] is optimal: middle (40 + 229) / 2
  h[100] = 50;                        // a third level moves the split into one gap
  const int t = otsu_threshold(h).value();
  EXPECT_TRUE((t >= 40 && t < 100) || (t >= 100 && t < 230)) << t;
}

TEST(Otsu, DegenerateHistograms) {
  std::vector<std::uint64_t> h(256, 0);
  EXPECT_FALSE(otsu_threshold(h).has_value());
  h[77] = 5;
  EXPECT_FALSE(otsu_threshold(h).has_value());  // one level: nothing to split
  h[78] = 1;
  EXPECT_EQ(otsu_threshold(h), 77);
}

TEST(Otsu, MatchesABruteForceSearchOnARandomHistogram) {
  std::mt19937 rng(4);
  std::vector<std::uint64_t> h(64);
  for (auto& c : h) c = rng() % 1000;
  double best = -1;
  int best_t = -1;
  for (int t = 0; t + 1 < 64; ++t) {
    double n0 = 0, n1 = 0, s0 = 0, s1 = 0;
    for (int i = 0; i < 64; ++i) (i <= t ? n0 : n1) += static_cast<double>(h[i]);
    for (int i = 0; i < 64; ++i) (i <= t ? s0 : s1) += i * static_cast<double>(h[i]);
    const double v = n0 * n1 * (s0 / n0 - s1 / n1) * (s0 / n0 - s1 / n1);
    if (v > best) best = v, best_t = t;
  }
  EXPECT_EQ(otsu_threshold(h), best_t);
}

TEST(ScanImage, SquaresAndPolygonsHaveTheirExactPixelCounts) {
  cv::Mat m = page(200, 150);
  square(m, 10, 10, 30, 20);  // 600 px
  square(m, 60, 15, 7, 9);    // 63 px
  const std::vector<cv::Point> triangle{{100, 20}, {180, 40}, {120, 110}};
  const std::vector<cv::Point> hexagon{{30, 80}, {50, 70}, {70, 80}, {70, 110}, {50, 120}, {30, 110}};
  cv::Mat drawn = cv::Mat::zeros(m.size(), CV_8U);  // the truth: the drawn pixels
  for (const auto& poly : {triangle, hexagon}) {
    cv::fillPoly(m, std::vector{poly}, cv::Scalar(shell));
  }
  cv::compare(m, cv::Scalar(shell), drawn, cv::CMP_EQ);
  const ImageScan scan = scan_image(to_grey(m), ScanSettings{});
  ASSERT_EQ(scan.objects.size(), 4u);
  EXPECT_EQ(scan.foreground_px, cv::countNonZero(drawn));
  EXPECT_EQ(scan.total_px(), cv::countNonZero(drawn));
  // First pixels in raster order: square (10,10), square (60,15), triangle (100,20), hexagon (50,70).
  EXPECT_EQ(scan.objects[0].area_px, 600);
  EXPECT_EQ(scan.objects[1].area_px, 63);
  cv::Mat one = cv::Mat::zeros(m.size(), CV_8U);
  cv::fillPoly(one, std::vector{triangle}, cv::Scalar(255));
  EXPECT_EQ(scan.objects[2].area_px, cv::countNonZero(one));
  one.setTo(0);
  cv::fillPoly(one, std::vector{hexagon}, cv::Scalar(255));
  EXPECT_EQ(scan.objects[3].area_px, cv::countNonZero(one));
  ASSERT_TRUE(scan.threshold.has_value());
  EXPECT_DOUBLE_EQ(*scan.threshold, (shell + paper - 1) / 2 + 0.5);
}

TEST(ScanImage, RectangleMeasurements) {
  cv::Mat m = page(50, 40);
  square(m, 5, 7, 10, 4);
  const ImageScan scan = scan_image(to_grey(m), ScanSettings{});
  ASSERT_EQ(scan.objects.size(), 1u);
  const ImageObject& o = scan.objects[0];
  EXPECT_EQ(o.label, 1);
  EXPECT_EQ(o.area_px, 40);
  EXPECT_DOUBLE_EQ(o.cx, 9.5);  // columns 5..14
  EXPECT_DOUBLE_EQ(o.cy, 8.5);  // rows 7..10
  EXPECT_EQ(o.bbox_x, 5);
  EXPECT_EQ(o.bbox_y, 7);
  EXPECT_EQ(o.bbox_w, 10);
  EXPECT_EQ(o.bbox_h, 4);
  EXPECT_EQ(o.perimeter_px, 28);
  EXPECT_NEAR(o.eq_diameter_px, std::sqrt(160.0 / 3.141592653589793), 1e-12);
  EXPECT_FALSE(o.touches_border);
  // The label image holds exactly those pixels.
  EXPECT_EQ(std::count(scan.labels.begin(), scan.labels.end(), 1), 40);
  EXPECT_EQ(scan.labels[static_cast<std::size_t>(7 * 50 + 5)], 1);
}

TEST(ScanImage, HolesCountTowardTheFragmentUnlessLeftOut) {
  cv::Mat m = page(60, 60);
  square(m, 10, 10, 30, 30);
  square(m, 20, 20, 10, 10, paper);  // a 100 px hole
  ScanSettings settings;
  ImageScan scan = scan_image(to_grey(m), settings);
  ASSERT_EQ(scan.objects.size(), 1u);
  EXPECT_EQ(scan.objects[0].area_px, 900);
  EXPECT_EQ(scan.hole_px, 100);
  EXPECT_EQ(scan.objects[0].perimeter_px, 120);  // the hole's edges are inside now
  settings.fill_holes = false;
  scan = scan_image(to_grey(m), settings);
  EXPECT_EQ(scan.objects[0].area_px, 800);
  EXPECT_EQ(scan.hole_px, 0);
  EXPECT_EQ(scan.objects[0].perimeter_px, 160);
}

TEST(ScanImage, AFragmentLyingInAHoleStaysItsOwn) {
  cv::Mat m = page(60, 60);
  square(m, 10, 10, 30, 30);
  square(m, 18, 18, 14, 14, paper);  // hole of 196 px
  square(m, 23, 23, 4, 4);           // a 16 px piece inside it
  const ImageScan scan = scan_image(to_grey(m), ScanSettings{});
  ASSERT_EQ(scan.objects.size(), 2u);
  EXPECT_EQ(scan.objects[0].area_px, 900 - 16);
  EXPECT_EQ(scan.objects[1].area_px, 16);
  EXPECT_EQ(scan.hole_px, 196 - 16);
}

TEST(ScanImage, CornerContactIsOneObjectUnderEightConnectivityAndTwoUnderFour) {
  cv::Mat m = page(40, 40);
  square(m, 5, 5, 10, 10);
  square(m, 15, 15, 10, 10);  // touches the first only at the corner (14,14)-(15,15)
  ScanSettings settings;
  EXPECT_EQ(sorted(areas(scan_image(to_grey(m), settings))), (std::vector<std::int64_t>{200}));
  settings.connectivity = 4;
  EXPECT_EQ(sorted(areas(scan_image(to_grey(m), settings))), (std::vector<std::int64_t>{100, 100}));
}

TEST(ScanImage, HolesFollowTheDualConnectivity) {
  // A diamond ring whose inside meets the outside only through diagonal gaps: under
  // 8-connectivity the ring is closed (hole filled), under 4 it is not one object at all.
  cv::Mat m = page(20, 20);
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{
           {9, 5}, {10, 6}, {11, 7}, {12, 8}, {11, 9}, {10, 10}, {9, 11}, {8, 10}, {7, 9}, {6, 8}, {7, 7}, {8, 6}}) {
    m.at<unsigned char>(y, x) = shell;
  }
  ScanSettings settings;
  ImageScan scan = scan_image(to_grey(m), settings);
  ASSERT_EQ(scan.objects.size(), 1u);
  EXPECT_EQ(scan.hole_px, 13);  // the diamond's inside: 1 + 3 + 5 + 3 + 1
  EXPECT_EQ(scan.objects[0].area_px, 25);
  settings.connectivity = 4;
  scan = scan_image(to_grey(m), settings);
  EXPECT_EQ(scan.objects.size(), 12u);
  EXPECT_EQ(scan.hole_px, 0);
}

TEST(ScanImage, DustLeavesTheSampleButStaysInTheTotal) {
  cv::Mat m = page(80, 40);
  square(m, 5, 5, 10, 10);  // 100
  square(m, 30, 5, 1, 1);   // 1
  square(m, 40, 5, 2, 1);   // 2
  square(m, 50, 5, 2, 2);   // 4
  square(m, 60, 20, 5, 1);  // 5
  ScanSettings settings;
  settings.dust_px = 5;  // fewer than 5 px is dust
  const ImageScan scan = scan_image(to_grey(m), settings);
  EXPECT_EQ(sorted(areas(scan)), (std::vector<std::int64_t>{5, 100}));
  EXPECT_EQ(scan.count(ObjectKind::dust), 3);
  EXPECT_EQ(scan.pixels(ObjectKind::dust), 7);
  EXPECT_EQ(scan.total_px(), 112);
}

TEST(ScanImage, BorderObjectsAreFlaggedAndCanBeExcluded) {
  cv::Mat m = page(50, 50);
  square(m, 0, 10, 5, 5);   // left edge
  square(m, 20, 45, 4, 5);  // bottom edge
  square(m, 20, 20, 6, 6);  // inside
  ScanSettings settings;
  ImageScan scan = scan_image(to_grey(m), settings);
  ASSERT_EQ(scan.objects.size(), 3u);
  EXPECT_EQ(std::count_if(scan.objects.begin(), scan.objects.end(), [](auto& o) { return o.touches_border; }), 2);
  EXPECT_EQ(scan.count(ObjectKind::fragment), 3);
  settings.exclude_border = true;
  scan = scan_image(to_grey(m), settings);
  EXPECT_EQ(areas(scan), (std::vector<std::int64_t>{36}));
  EXPECT_EQ(scan.count(ObjectKind::border), 2);
  EXPECT_EQ(scan.pixels(ObjectKind::border), 45);
  EXPECT_EQ(scan.total_px(), 81);
}

TEST(ScanImage, BrightForegroundAndTheFixedThresholdRule) {
  cv::Mat m = page(40, 20, 20);  // dark background
  square(m, 2, 2, 5, 5, 100);    // exactly at T: not foreground either way
  square(m, 10, 2, 5, 5, 101);   // above T
  square(m, 20, 2, 5, 5, 99);    // below T
  ScanSettings settings;
  settings.threshold = ThresholdMethod::fixed;
  settings.threshold_value = 100;
  settings.foreground = Foreground::bright;
  ImageScan scan = scan_image(to_grey(m), settings);
  EXPECT_EQ(scan.foreground_px, 25);  // grey > 100
  EXPECT_EQ(scan.objects.at(0).bbox_x, 10);
  settings.foreground = Foreground::dark;
  scan = scan_image(to_grey(m), settings);
  // grey < 100: the background (20) and the 99 square together
  EXPECT_EQ(scan.foreground_px, 40 * 20 - 50);
  EXPECT_DOUBLE_EQ(scan.threshold.value(), 100.0);
  settings.threshold_value = 300;
  EXPECT_THROW(scan_image(to_grey(m), settings), InputError);  // beyond an 8-bit image's range
}

TEST(ScanImage, AllWhiteImageHasNoFragments) {
  for (const int grey : {255, 0}) {
    const ImageScan scan = scan_image(to_grey(page(30, 30, grey)), ScanSettings{});
    EXPECT_TRUE(scan.objects.empty());
    EXPECT_EQ(scan.total_px(), 0);
    EXPECT_FALSE(scan.threshold.has_value());
  }
}

// Multiplicative shading from 1.0 on the left to 0.35 on the right: paper goes from 230 to
// about 80 while fragments (0.3 of the paper) on the left are at 69, darker than the paper
// on the right but brighter than... a global threshold cannot hold both.
cv::Mat shaded_page(cv::Mat& shading) {
  const int w = 300, h = 120;
  cv::Mat reflectance(h, w, CV_32F, cv::Scalar(1.0));
  for (int k = 0; k < 5; ++k) {
    cv::rectangle(reflectance, cv::Rect(15 + 58 * k, 30, 24, 24 + 8 * k), cv::Scalar(0.3), cv::FILLED);
  }
  shading.create(h, w, CV_32F);
  for (int x = 0; x < w; ++x) shading.col(x).setTo(1.0 - 0.65 * x / (w - 1.0));
  cv::Mat grey32 = reflectance.mul(shading) * paper;
  cv::Mat grey;
  grey32.convertTo(grey, CV_8U);
  return grey;
}

std::vector<std::int64_t> shaded_truth() {
  std::vector<std::int64_t> a;
  for (int k = 0; k < 5; ++k) a.push_back(24 * (24 + 8 * k));
  return a;
}

TEST(ScanImage, IlluminationGradientDefeatsAGlobalThresholdUnlessCorrected) {
  cv::Mat shading;
  const GreyImage image = to_grey(shaded_page(shading));
  ScanSettings settings;
  EXPECT_NE(sorted(areas(scan_image(image, settings))), shaded_truth());
  settings.illumination = Illumination::background;
  settings.background_radius = 30;  // > half the largest fragment (56 / 2)
  const ImageScan corrected = scan_image(image, settings);
  EXPECT_EQ(sorted(areas(corrected)), shaded_truth());
  // The blank scan of the same scanner: the shading times the paper.
  cv::Mat blank32 = shading * paper, blank;
  blank32.convertTo(blank, CV_8U);
  const GreyImage flat = to_grey(blank);
  settings.illumination = Illumination::flat;
  EXPECT_EQ(sorted(areas(scan_image(image, settings, &flat))), shaded_truth());
  // An adaptive threshold also copes (its window larger than the fragments).
  settings.illumination = Illumination::none;
  settings.threshold = ThresholdMethod::adaptive;
  settings.adaptive_block = 101;
  settings.adaptive_offset = 10;
  const ImageScan adaptive = scan_image(image, settings);
  EXPECT_FALSE(adaptive.threshold.has_value());
  EXPECT_EQ(sorted(areas(adaptive)), shaded_truth());
}

TEST(ScanImage, FlatOfAnotherSizeIsRejected) {
  const GreyImage image = to_grey(page(20, 20));
  const GreyImage flat = to_grey(page(21, 20));
  ScanSettings settings;
  settings.illumination = Illumination::flat;
  EXPECT_THROW(scan_image(image, settings, &flat), InputError);
  EXPECT_THROW(scan_image(image, settings, nullptr), InputError);
}

TEST(ScanImage, SplitSeparatesTwoTouchingDiscsAndKeepsEveryPixel) {
  cv::Mat m = page(120, 80);
  cv::circle(m, {40, 40}, 20, cv::Scalar(shell), cv::FILLED);
  cv::circle(m, {76, 40}, 20, cv::Scalar(shell), cv::FILLED);
  const GreyImage image = to_grey(m);
  ScanSettings settings;
  const ImageScan whole = scan_image(image, settings);
  ASSERT_EQ(whole.objects.size(), 1u);
  settings.split = true;
  const ImageScan split = scan_image(image, settings);
  ASSERT_EQ(split.objects.size(), 2u);
  EXPECT_EQ(split.objects_split, 1);
  EXPECT_EQ(split.objects[0].area_px + split.objects[1].area_px, whole.objects[0].area_px);
  EXPECT_NEAR(split.objects[0].cx, 40, 1.5);
  EXPECT_NEAR(split.objects[1].cx, 76, 1.5);
  EXPECT_NEAR(static_cast<double>(split.objects[0].area_px), whole.objects[0].area_px / 2.0,
              0.03 * whole.objects[0].area_px);
  // A lone disc is not split.
  cv::Mat one = page(80, 80);
  cv::circle(one, {40, 40}, 20, cv::Scalar(shell), cv::FILLED);
  const ImageScan lone = scan_image(to_grey(one), settings);
  EXPECT_EQ(lone.objects.size(), 1u);
  EXPECT_EQ(lone.objects_split, 0);
}

TEST(ScanImage, ResultDoesNotDependOnTheThreadCount) {
  cv::Mat m = page(400, 300);
  cv::RNG rng(7);
  for (int k = 0; k < 150; ++k) {
    cv::circle(m, {rng.uniform(0, 400), rng.uniform(0, 300)}, rng.uniform(1, 12), cv::Scalar(shell), cv::FILLED);
  }
  const GreyImage image = to_grey(m);
  // OpenCV's default (all cores) first: its TBB backend cannot raise the count again later.
  const ImageScan many = scan_image(image, ScanSettings{});
  set_image_threads(1);
  const ImageScan one = scan_image(image, ScanSettings{});
  EXPECT_EQ(one.labels, many.labels);
  ASSERT_EQ(one.objects.size(), many.objects.size());
  for (std::size_t i = 0; i < one.objects.size(); ++i) {
    EXPECT_EQ(one.objects[i].area_px, many.objects[i].area_px);
    EXPECT_EQ(one.objects[i].label, static_cast<std::int64_t>(i + 1));
  }
  // Labels follow the raster order of each object's first pixel.
  std::int64_t next = 1;
  for (const std::int32_t l : one.labels) {
    if (l == next) ++next;
    ASSERT_LT(l, next) << "label " << l << " appears before label " << next;
  }
}

TEST(ScanImage, SixteenBitImageAndDpiSetting) {
  cv::Mat m(40, 40, CV_16U, cv::Scalar(60000));
  cv::rectangle(m, cv::Rect(5, 5, 10, 10), cv::Scalar(9000), cv::FILLED);
  GreyImage image = to_grey(m);
  image.resolution = Resolution{300, 300, "PNG pHYs"};
  ScanSettings settings;
  ImageScan scan = scan_image(image, settings);
  EXPECT_EQ(areas(scan), (std::vector<std::int64_t>{100}));
  EXPECT_EQ(scan.resolution->source, "PNG pHYs");
  settings.dpi = 600;  // overrides the file
  scan = scan_image(image, settings);
  EXPECT_EQ(scan.resolution->source, "--dpi");
  EXPECT_DOUBLE_EQ(scan.resolution->pixel_area_mm2(), (25.4 / 600) * (25.4 / 600));
}

}  // namespace
}  // namespace shellfrag::imaging
