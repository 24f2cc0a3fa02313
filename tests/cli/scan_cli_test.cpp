// End-to-end tests of `shellfrag scan`: synthetic scans written with write_grey_image, the
// real build/shellfrag run on them, its files read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/io/h5.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using imaging::GreyImage;
using testing::contains;
using testing::q;
using testing::Result;
using testing::shellfrag;

// A white page with dark rectangles {x, y, w, h}.
GreyImage page(int w, int h, const std::vector<std::array<int, 4>>& boxes, int bit_depth = 8) {
  const int white = (1 << bit_depth) - 1;
  GreyImage image{w, h, bit_depth, 1, std::vector<std::uint16_t>(static_cast<std::size_t>(w * h), white), {}};
  for (const auto& [x0, y0, bw, bh] : boxes) {
    for (int y = y0; y < y0 + bh; ++y) {
      for (int x = x0; x < x0 + bw; ++x) image.values[static_cast<std::size_t>(y * w + x)] = white / 8;
    }
  }
  return image;
}

using testing::line_count;

TEST(ScanCli, FolderToExperimentCsvAndOverlays) {
  testing::TempDir dir;
  std::filesystem::create_directory(dir / "scans");
  GreyImage a = page(80, 60, {{5, 5, 10, 10}, {30, 20, 20, 5}, {60, 40, 1, 2}});  // 100, 100, dust 2
  a.resolution = imaging::Resolution{600, 600, ""};
  imaging::write_grey_image(a, dir / "scans" / "egg1.png");
  GreyImage b = page(50, 50, {{10, 10, 7, 3}, {0, 30, 4, 4}}, 16);  // 21, 16 on the border
  b.resolution = imaging::Resolution{300, 300, ""};
  imaging::write_grey_image(b, dir / "scans" / "egg2.tif");
  testing::write_file(dir / "scans" / "README.txt", "notes\n");

  const Result r = shellfrag("scan " + q(dir / "scans") + " -o " + q(dir / "exp.h5") + " --csv " + q(dir / "f.csv") +
                             " --overlay " + q(dir / "qc") + " --dust 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "egg1.png: 80 x 60 px, 8-bit, 599.9988 dpi (PNG pHYs)")) << r.out;
  EXPECT_TRUE(contains(r.out, "2 fragments, 1 dust (2 px)")) << r.out;
  EXPECT_TRUE(contains(r.out, "egg2.tif: 50 x 50 px, 16-bit, 300 dpi (TIFF")) << r.out;
  EXPECT_TRUE(contains(r.out, "skipped 1 non-image entry")) << r.out;
  EXPECT_TRUE(contains(r.out, "experiment: 2 image(s), 4 fragments, total 239 px")) << r.out;

  const std::string csv = testing::read_file(dir / "f.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "image,label,area_px,area_mm2,cx,cy,bbox_x,bbox_y,bbox_w,bbox_h,perimeter_px,eq_diameter_px,touches_border");
  EXPECT_EQ(line_count(csv), 5u);
  EXPECT_TRUE(contains(csv, "\negg2.tif,2,16,")) << csv;
  EXPECT_TRUE(contains(csv, ",0,30,4,4,16,")) << csv;

  const h5::File file = h5::File::open_read(dir / "exp.h5");
  const MassSample px = read_mass_sample(file.open_group("fragments"));
  EXPECT_EQ(px.masses, (std::vector<double>{100, 100, 21, 16}));
  EXPECT_EQ(px.total_mass, 239);
  EXPECT_EQ(px.resolution_limit, 3);
  EXPECT_TRUE(file.has("fragments_mm2"));
  EXPECT_TRUE(contains(file.string_attribute("settings").value_or(""), "dust = 3"));
  EXPECT_TRUE(contains(file.string_attribute("command").value_or(""), "--dust 3"));
  EXPECT_TRUE(contains(file.string_attribute("written_by").value_or(""), "shellfrag "));
  EXPECT_EQ(file.open_group("images").children(), (std::vector<std::string>{"egg1.png", "egg2.tif"}));
  EXPECT_EQ(file.open_group("images/egg2.tif").read_int64("touches_border"), (std::vector<std::int64_t>{0, 1}));

  const GreyImage overlay = imaging::read_grey_image(dir / "qc" / "egg1.png.overlay.png");
  EXPECT_EQ(overlay.width, 80);
  EXPECT_EQ(overlay.source_channels, 3);
  EXPECT_TRUE(std::filesystem::exists(dir / "qc" / "egg2.tif.overlay.png"));

  // `info` reads the experiment's pooled sample.
  const Result info = shellfrag("info " + q(dir / "exp.h5"));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_TRUE(contains(info.out, "count: 4")) << info.out;
}

TEST(ScanCli, SettingsFromTomlAndUnknownKeys) {
  testing::TempDir dir;
  imaging::write_grey_image(page(40, 40, {{0, 5, 5, 5}, {20, 20, 6, 6}}), dir / "a.png");
  testing::write_file(dir / "s.toml", "[labelling]\nexclude_border = true\nconnectivity = 4\n");
  Result r = shellfrag("scan " + q(dir / "a.png") + " --config " + q(dir / "s.toml") + " -o " + q(dir / "e.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "1 fragments, 0 dust (0 px), 1 excluded at the border (25 px)")) << r.out;
  const h5::File file = h5::File::open_read(dir / "e.h5");
  EXPECT_TRUE(contains(file.string_attribute("settings").value_or(""), "connectivity = 4"));

  testing::write_file(dir / "bad.toml", "[labelling]\nconectivity = 4\n");
  r = shellfrag("scan " + q(dir / "a.png") + " --config " + q(dir / "bad.toml") + " -o " + q(dir / "x.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "'labelling.conectivity' is not a known key (did you mean 'labelling.connectivity'?)"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.h5"));
  // --set takes one value: the image after it stays an image.
  r = shellfrag("scan --set dust=30 " + q(dir / "a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "1 dust (25 px)")) << r.out;
  r = shellfrag("scan " + q(dir / "a.png") + " --set threshold.method=otsuu -o " + q(dir / "x.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "did you mean 'otsu'")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.h5"));
}

// What the lab states (loading, drop height or hole diameter, egg mass and size, eggs) is taken
// from options or [experiment] keys, printed, and stored as root attributes; contradictions and
// values out of range are refused before anything is written.
TEST(ScanCli, ExperimentMetadataIsStoredAndContradictionsAreRefused) {
  testing::TempDir dir;
  imaging::write_grey_image(page(40, 40, {{5, 5, 5, 5}, {20, 20, 6, 6}}), dir / "a.png");
  Result r = shellfrag("scan " + q(dir / "a.png") + " -o " + q(dir / "e.h5") +
                       " --drop-height 0.3 --egg-mass 6.1 --egg-length 57 --egg-width 43.5 --eggs 12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out,
                       "stated: impact, drop height 0.3 m, egg mass 6.1 g, egg length 57 mm, egg width 43.5 mm, "
                       "12 eggs\n"))
      << r.out;
  {
    const h5::File file = h5::File::open_read(dir / "e.h5");
    EXPECT_EQ(file.string_attribute("loading"), "impact");  // implied by the drop height
    EXPECT_EQ(file.number_attribute("drop_height_m"), 0.3);
    EXPECT_EQ(file.number_attribute("egg_mass_g"), 6.1);
    EXPECT_EQ(file.number_attribute("egg_width_mm"), 43.5);
    EXPECT_EQ(file.number_attribute("eggs"), 12);
    EXPECT_FALSE(file.has_attribute("hole_diameter_mm"));
    EXPECT_TRUE(contains(file.string_attribute("settings").value_or(""), "[experiment]\ndrop_height = "));
  }
  testing::write_file(dir / "x.toml", "[experiment]\nloading = \"explosion\"\nhole_diameter = 1.5\n");
  r = shellfrag("scan " + q(dir / "a.png") + " --config " + q(dir / "x.toml") + " -o " + q(dir / "x.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "stated: explosion, hole diameter 1.5 mm\n")) << r.out;
  EXPECT_EQ(h5::File::open_read(dir / "x.h5").string_attribute("loading"), "explosion");
  r = shellfrag("scan " + q(dir / "a.png") + " -o " + q(dir / "plain.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.out, "stated:")) << r.out;
  EXPECT_EQ(h5::File::open_read(dir / "plain.h5").string_attribute("loading"), "unstated");

  const std::pair<std::string, std::string> refused[] = {
      {"--loading explosion --drop-height 0.3",
       "experiment.drop_height is given but experiment.loading is 'explosion'"},
      {"--drop-height 0.3 --hole-diameter 2", "experiment.drop_height and experiment.hole_diameter exclude each other"},
      {"--loading drop", "--loading drop: key 'experiment.loading' = 'drop' is not one of: impact, explosion"},
      {"--egg-mass 0", "--egg-mass 0: key 'experiment.egg_mass' = 0 is out of range, allowed (0, 1000]"},
      {"--egg-length 40 --egg-width 50", "experiment.egg_width = 50 mm is above experiment.egg_length = 40 mm"},
      {"--eggs 0", "--eggs 0: key 'experiment.eggs'"},
  };
  for (const auto& [options, message] : refused) {
    r = shellfrag("scan " + q(dir / "a.png") + " -o " + q(dir / "bad.h5") + " " + options);
    EXPECT_EQ(r.exit_code, 1) << options;
    EXPECT_TRUE(contains(r.err, message)) << options << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1U) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5")) << options;
  }
}

TEST(ScanCli, NoResolutionIsSaidAndAreasStayInPixels) {
  testing::TempDir dir;
  imaging::write_grey_image(page(30, 30, {{5, 5, 4, 4}}), dir / "a.png");
  Result r = shellfrag("scan " + q(dir / "a.png") + " -o " + q(dir / "e.h5") + " --csv " + q(dir / "f.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "no resolution (areas in px only)")) << r.out;
  EXPECT_TRUE(contains(r.out, "no mm2 sample")) << r.out;
  EXPECT_TRUE(contains(testing::read_file(dir / "f.csv"), "\na.png,1,16,,")) << testing::read_file(dir / "f.csv");
  EXPECT_FALSE(h5::File::open_read(dir / "e.h5").has("fragments_mm2"));
  // --dpi supplies one.
  r = shellfrag("scan " + q(dir / "a.png") + " --dpi 254 --csv " + q(dir / "g.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(testing::read_file(dir / "g.csv"), "\na.png,1,16,0.1599999999"))
      << testing::read_file(dir / "g.csv");
}

TEST(ScanCli, AllWhiteImageIsAValidEmptyResult) {
  testing::TempDir dir;
  imaging::write_grey_image(page(30, 30, {}), dir / "white.png");
  const Result r = shellfrag("scan " + q(dir / "white.png") + " -o " + q(dir / "e.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "threshold otsu (one grey level: no foreground); 0 fragments")) << r.out;
  const MassSample s = read_mass_sample(h5::File::open_read(dir / "e.h5").open_group("fragments"));
  EXPECT_TRUE(s.masses.empty());
  EXPECT_EQ(s.total_mass, 0);
}

// Every bad input: one line on stderr naming the problem, non-zero exit, nothing written.
TEST(ScanCli, BadInputWritesNothing) {
  testing::TempDir dir;
  imaging::write_grey_image(page(200, 200, {{5, 5, 50, 50}}), dir / "good.png");
  const std::string bytes = testing::read_file(dir / "good.png");
  testing::write_file(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  testing::write_file(dir / "text.png", "this is not an image\n");
  // A PNG whose header says 0 x 0 pixels.
  std::string zero = bytes;
  for (int i = 16; i < 24; ++i) zero[static_cast<std::size_t>(i)] = 0;
  testing::write_file(dir / "zero.png", zero);
  struct Case {
    std::string args;
    int exit_code;
    std::string message;
  };
  const std::vector<Case> cases{
      {q(dir / "absent.png"), 1, "absent.png: no such image file or folder"},
      {q(dir / "text.png"), 1, "text.png: not an image"},
      {q(dir / "cut.png"), 1, "cut.png: cannot decode image"},
      {q(dir / "zero.png"), 1, "zero.png: cannot decode image"},
      {q(dir / "good.png") + " --dpi 0", 2, "--dpi 0: out of range, allowed [1, 100000]"},
      {q(dir / "good.png") + " --dpi -300", 2, "--dpi -300: out of range"},
      {q(dir / "good.png") + " --dpi 1e9", 2, "--dpi 1e+09: out of range"},
      {q(dir / "good.png") + " --dpi nan", 2, "--dpi"},
      {q(dir / "good.png") + " --threshold darkish", 2, "--threshold 'darkish'"},
      {q(dir / "good.png") + " --threshold 300", 1, "threshold 300 lies outside the 8-bit grey range"},
      {q(dir / "good.png") + " --connectivity 6", 1, "must be 4 or 8"},
      {q(dir / "good.png") + " --flat " + q(dir / "absent.png"), 1, "absent.png: no such image file"},
      {q(dir / "good.png") + " --flat " + q(dir / "good.png") + " --background-correction", 2,
       "--flat and --background-correction exclude each other"},
      // A good image first: its outputs must not appear either.
      {q(dir / "good.png") + " " + q(dir / "cut.png"), 1, "cut.png"},
  };
  for (const auto& c : cases) {
    const Result r = shellfrag("scan " + c.args + " -o " + q(dir / "e.h5") + " --csv " + q(dir / "f.csv") +
                               " --overlay " + q(dir / "qc"));
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << c.args << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "e.h5")) << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir / "f.csv")) << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir / "qc")) << c.args;
  }
  // Nothing stray beside the inputs (no temporary files).
  EXPECT_EQ(dir.entry_count(), 4u);
  const Result r = shellfrag("scan " + q(dir / "good.png") + " -o " + q(dir / "e.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "use the extension .h5")) << r.err;
}

}  // namespace
}  // namespace shellfrag

namespace shellfrag {
namespace {

// A mistyped destination is reported before any image is read (the truncated image second
// in the list would otherwise be the error), and leaves nothing behind.
TEST(ScanCli, UnusableDestinationFailsBeforeTheScan) {
  testing::TempDir dir;
  imaging::write_grey_image(page(40, 40, {{5, 5, 10, 10}}), dir / "good.png");
  const std::string bytes = testing::read_file(dir / "good.png");
  testing::write_file(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  std::filesystem::create_directory(dir / "folder");
  const std::string images = q(dir / "good.png") + " " + q(dir / "cut.png") + " --overlay " + q(dir / "qc");
  const std::vector<std::pair<std::string, std::string>> cases{
      {" -o " + q(dir / "absent" / "e.h5"), "does not exist"},
      {" --csv " + q(dir / "absent" / "f.csv"), "does not exist"},
      {" --csv " + q(dir / "folder"), "folder: is a folder, not a file name"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = shellfrag("scan " + images + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_TRUE(contains(r.err, message)) << args << ": " << r.err;
    EXPECT_FALSE(contains(r.out, "good.png")) << "scanned before failing: " << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "qc")) << args;
  }
  EXPECT_EQ(dir.entry_count(), 3u);
}

// A file claiming an absurd resolution is an error that points to --dpi; with --dpi the
// image scans, and its overlay carries the stated resolution.
TEST(ScanCli, DpiOverridesAnAbsurdFileResolution) {
  testing::TempDir dir;
  GreyImage image = page(40, 40, {{5, 5, 10, 10}});
  image.resolution = imaging::Resolution{0.0254, 0.0254, ""};  // 1 pixel per metre
  imaging::write_grey_image(image, dir / "silly.png");
  Result r = shellfrag("scan " + q(dir / "silly.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "silly.png: PNG pHYs states dpi 0.0254")) << r.err;
  EXPECT_TRUE(contains(r.err, "give --dpi to override")) << r.err;
  r = shellfrag("scan " + q(dir / "silly.png") + " --dpi 254 --csv " + q(dir / "f.csv") + " --overlay " +
                q(dir / "qc"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "254 dpi (--dpi)")) << r.out;
  const std::string csv = testing::read_file(dir / "f.csv");
  const std::size_t row = csv.find("silly.png,1,100,");
  ASSERT_NE(row, std::string::npos) << csv;
  EXPECT_NEAR(std::stod(csv.substr(row + 16)), 1.0, 1e-12) << "100 px of 0.1 mm x 0.1 mm: " << csv;
  const GreyImage overlay = imaging::read_grey_image(dir / "qc" / "silly.png.overlay.png");
  ASSERT_TRUE(overlay.resolution.has_value());
  EXPECT_NEAR(overlay.resolution->dpi_x, 254, 0.01);
}

// Every option reaches the settings stored in the file.
TEST(ScanCli, OptionsAreResolvedIntoTheStoredSettings) {
  testing::TempDir dir;
  imaging::write_grey_image(page(60, 60, {{5, 5, 10, 10}}), dir / "a.png");
  imaging::write_grey_image(page(60, 60, {}), dir / "flat.png");
  const Result r = shellfrag("scan " + q(dir / "a.png") + " -o " + q(dir / "e.h5") + " --flat " + q(dir / "flat.png") +
                             " --foreground dark --threshold 100 --connectivity 4 --no-fill-holes --exclude-border"
                             " --dust 7 --split --split-fraction 0.75 --dpi 1200 --set threshold.offset=3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "1200 dpi (--dpi); threshold fixed 100; 1 fragments")) << r.out;
  const std::string settings = h5::File::open_read(dir / "e.h5").string_attribute("settings").value_or("");
  for (const char* expected : {"dpi = 1200", "dust = 7", "method = 'flat'", "connectivity = 4", "fill_holes = false",
                               "exclude_border = true", "enabled = true", "peak_fraction = 0.75", "method = 'fixed'",
                               "value = 100", "offset = 3", "foreground = 'dark'", "flat.png"}) {
    EXPECT_TRUE(contains(settings, expected)) << expected << " in\n" << settings;
  }
}

TEST(ScanCli, SplitIsReported) {
  testing::TempDir dir;
  // Two squares joined by a thin bridge: one object, two after --split.
  imaging::write_grey_image(page(80, 40, {{5, 5, 25, 25}, {30, 16, 6, 3}, {36, 5, 25, 25}}), dir / "a.png");
  Result r = shellfrag("scan " + q(dir / "a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "; 1 fragments")) << r.out;
  r = shellfrag("scan " + q(dir / "a.png") + " --split");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "; 2 fragments")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 objects split; total 1268 px")) << r.out;
}

}  // namespace
}  // namespace shellfrag
