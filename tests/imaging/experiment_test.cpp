#include "shellfrag/imaging/experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "scan_test_images.hpp"
#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/imaging/image_inputs.hpp"
#include "shellfrag/imaging/overlay.hpp"
#include "shellfrag/io/h5.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::imaging {
namespace {

// Two images: 100 + 36 px fragments and a 2 px speck; a 50 px fragment with 600 dpi.
Experiment two_images(bool second_has_resolution) {
  Experiment e;
  e.settings.dust_px = 3;
  e.settings_toml = "dust = 3\n";
  e.command = "shellfrag scan a.png b.png";
  cv::Mat a = testing::page(40, 40);
  testing::square(a, 5, 5, 10, 10);
  testing::square(a, 20, 20, 6, 6);
  testing::square(a, 30, 5, 2, 1);
  e.add("dir1/a.png", scan_image(testing::to_grey(a), e.settings));
  cv::Mat b = testing::page(40, 40);
  testing::square(b, 5, 5, 10, 5);
  GreyImage gb = testing::to_grey(b);
  if (second_has_resolution) gb.resolution = Resolution{600, 600, "PNG pHYs"};
  e.add("dir2/a.png", scan_image(gb, e.settings));  // same file name: gets "a.png-2"
  return e;
}

TEST(Experiment, PooledSampleCountsDustInTheTotalOnly) {
  const Experiment e = two_images(false);
  EXPECT_EQ(e.images[0].name, "a.png");
  EXPECT_EQ(e.images[1].name, "a.png-2");
  const MassSample px = pooled_sample(e, false);
  EXPECT_EQ(px.masses, (std::vector<double>{100, 36, 50}));
  EXPECT_EQ(px.total_mass, 188);
  EXPECT_EQ(px.resolution_limit, 3);
  EXPECT_EQ(px.unit, "px");
  EXPECT_FALSE(e.every_image_has_resolution());
  EXPECT_THROW(pooled_sample(e, true), InputError);
}

TEST(Experiment, CsvHasTheDesignHeaderAndEmptyMm2WithoutResolution) {
  const Experiment e = two_images(true);
  std::ostringstream out;
  write_fragment_csv(e, out);
  const double a = (25.4 / 600) * (25.4 / 600);
  std::ostringstream expected;
  expected << "image,label,area_px,area_mm2,cx,cy,bbox_x,bbox_y,bbox_w,bbox_h,perimeter_px,eq_diameter_px,"
              "touches_border\n"
           << "a.png,1,100,,9.5,9.5,5,5,10,10,40," << shortest_decimal(std::sqrt(400 / 3.141592653589793)) << ",0\n"
           << "a.png,3,36,,22.5,22.5,20,20,6,6,24," << shortest_decimal(std::sqrt(144 / 3.141592653589793)) << ",0\n"
           << "a.png-2,1,50," << shortest_decimal(50 * a) << ",9.5,7,5,5,10,5,30,"
           << shortest_decimal(std::sqrt(200 / 3.141592653589793)) << ",0\n";
  EXPECT_EQ(out.str(), expected.str());
}

TEST(Experiment, Hdf5LayoutReadsBack) {
  ::shellfrag::testing::TempDir dir;
  Experiment e = two_images(true);
  write_experiment_hdf5(e, dir / "e.h5", "e.h5");
  const h5::File file = h5::File::open_read(dir / "e.h5");
  EXPECT_EQ(file.string_attribute("shellfrag_kind"), "experiment");
  EXPECT_EQ(file.string_attribute("settings"), "dust = 3\n");
  const MassSample px = read_mass_sample(file.open_group("fragments"));
  EXPECT_EQ(px.masses, (std::vector<double>{100, 36, 50}));
  EXPECT_EQ(px.total_mass, 188);
  EXPECT_EQ(file.open_group("fragments").read_int64("image"), (std::vector<std::int64_t>{0, 0, 1}));
  EXPECT_EQ(file.open_group("fragments").read_int64("label"), (std::vector<std::int64_t>{1, 3, 1}));
  EXPECT_FALSE(file.has("fragments_mm2"));  // the first image has no resolution
  const h5::Group a = file.open_group("images/a.png");
  EXPECT_EQ(a.read_int64("area_px"), (std::vector<std::int64_t>{100, 36}));
  EXPECT_EQ(a.read_int64("dust_area_px"), (std::vector<std::int64_t>{2}));
  EXPECT_EQ(a.number_attribute("dust_count"), 1);
  EXPECT_EQ(a.number_attribute("total_px"), 138);
  EXPECT_FALSE(a.has("area_mm2"));
  EXPECT_EQ(a.string_attribute("resolution_source"), "none");
  ASSERT_TRUE(a.number_attribute("threshold").has_value());
  const h5::Group b = file.open_group("images/a.png-2");
  EXPECT_EQ(b.read_doubles("area_mm2").size(), 1u);
  EXPECT_EQ(b.number_attribute("dpi_x"), 600);
}

TEST(Experiment, Mm2SampleWhenEveryImageHasAResolution) {
  ::shellfrag::testing::TempDir dir;
  Experiment e = two_images(true);
  e.images[0].scan.resolution = Resolution{300, 300, "--dpi"};
  const MassSample mm2 = pooled_sample(e, true);
  const double a300 = (25.4 / 300) * (25.4 / 300), a600 = (25.4 / 600) * (25.4 / 600);
  ASSERT_EQ(mm2.masses.size(), 3u);
  EXPECT_DOUBLE_EQ(mm2.masses[0], 100 * a300);
  EXPECT_DOUBLE_EQ(mm2.masses[2], 50 * a600);
  EXPECT_DOUBLE_EQ(mm2.total_mass, 138 * a300 + 50 * a600);
  EXPECT_DOUBLE_EQ(mm2.resolution_limit, 3 * a300);  // the coarser image's cut-off
  write_experiment_hdf5(e, dir / "e.h5", "e.h5");
  EXPECT_TRUE(h5::File::open_read(dir / "e.h5").has("fragments_mm2"));
}

TEST(ImageInputs, FoldersAreSortedAndNonImagesSkipped) {
  ::shellfrag::testing::TempDir dir;
  std::filesystem::create_directory(dir / "scans");
  for (const char* name : {"b.png", "a.TIF", "c.jpeg", "notes.txt", ".hidden.png"}) {
    ::shellfrag::testing::write_file(dir / "scans" / name, "x");
  }
  std::filesystem::create_directory(dir / "scans" / "sub.png");
  const ImageInputs inputs = collect_image_inputs({(dir / "scans").string()});
  ASSERT_EQ(inputs.files.size(), 3u);
  EXPECT_EQ(inputs.files[0].filename(), "a.TIF");
  EXPECT_EQ(inputs.files[1].filename(), "b.png");
  EXPECT_EQ(inputs.files[2].filename(), "c.jpeg");
  ASSERT_EQ(inputs.notes.size(), 1u);
  EXPECT_NE(inputs.notes[0].find("skipped 3 non-image entries"), std::string::npos) << inputs.notes[0];
  EXPECT_THROW(collect_image_inputs({(dir / "none").string()}), InputError);
  EXPECT_THROW(collect_image_inputs({(dir / "scans" / "b.png").string(), (dir / "scans").string()}), InputError);
  std::filesystem::create_directory(dir / "empty");
  EXPECT_THROW(collect_image_inputs({(dir / "empty").string()}), InputError);
}

}  // namespace
}  // namespace shellfrag::imaging

namespace shellfrag::imaging {
namespace {

TEST(Overlay, KindsAreColouredApartAndFragmentsNumbered) {
  ::shellfrag::testing::TempDir dir;
  cv::Mat m = testing::page(120, 80);
  testing::square(m, 30, 20, 40, 40);  // fragment
  testing::square(m, 90, 10, 2, 2);    // dust
  testing::square(m, 0, 70, 20, 10);   // on the border
  const GreyImage image = testing::to_grey(m);
  ScanSettings settings;
  settings.dust_px = 5;
  settings.exclude_border = true;
  const ImageScan scan = scan_image(image, settings);
  write_overlay(image, scan, dir / "o.png");
  const cv::Mat o = cv::imread((dir / "o.png").string(), cv::IMREAD_COLOR);  // BGR
  ASSERT_EQ(o.cols, 120);
  const auto at = [&](int x, int y) { return o.at<cv::Vec3b>(y, x); };
  EXPECT_GT(at(90, 10)[2], 2 * at(90, 10)[0]);  // dust: red
  // and ringed: red pixels on the paper a few pixels away from the 2 x 2 speck, none far off.
  int ring = 0;
  for (int y = 0; y < 30; ++y) {
    for (int x = 75; x < 110; ++x) {
      const bool red = at(x, y)[2] > 200 && at(x, y)[0] < 60;
      const double d = std::hypot(x - 90.5, y - 10.5);
      if (red && d > 2.5) ++ring;
      EXPECT_FALSE(red && d > 12) << x << "," << y;
    }
  }
  EXPECT_GT(ring, 12);
  EXPECT_GT(at(10, 75)[0], 2 * at(10, 75)[2]);               // border: blue
  ASSERT_EQ(scan.objects.at(1).kind, ObjectKind::fragment);  // raster order: dust, fragment, border
  const Rgb c = fragment_colour(scan.objects[1].label);
  const cv::Vec3b f = at(32, 22);  // fragment corner, away from its number
  EXPECT_NEAR(f[2], (65 * c.r + 35 * testing::shell) / 100, 1);
  EXPECT_NEAR(f[1], (65 * c.g + 35 * testing::shell) / 100, 1);
  EXPECT_EQ(at(5, 5), cv::Vec3b(testing::paper, testing::paper, testing::paper));  // paper untouched
  // The number: black text pixels near the centroid (49.5, 39.5).
  cv::Mat centre = o(cv::Rect(40, 30, 20, 20)).clone(), grey;
  cv::cvtColor(centre, grey, cv::COLOR_BGR2GRAY);
  double darkest = 255;
  cv::minMaxLoc(grey, &darkest);
  EXPECT_LT(darkest, 30);
  // Distinct labels get distinct colours.
  const Rgb c2 = fragment_colour(scan.objects[1].label + 1);
  EXPECT_TRUE(c.r != c2.r || c.g != c2.g || c.b != c2.b);
}

TEST(GreyConversion, ColourScanFollowsTheLumaRule) {
  ::shellfrag::testing::TempDir dir;
  cv::Mat colour(10, 10, CV_8UC3, cv::Scalar(200, 100, 50));  // B, G, R
  ASSERT_TRUE(cv::imwrite((dir / "c.png").string(), colour));
  const GreyImage image = read_grey_image(dir / "c.png");
  EXPECT_EQ(image.source_channels, 3);
  EXPECT_EQ(image.values[0], static_cast<std::uint16_t>(std::lround(0.299 * 50 + 0.587 * 100 + 0.114 * 200)));
}

}  // namespace
}  // namespace shellfrag::imaging
