#include "shellfrag/imaging/scan_to_files.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scan_test_images.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::imaging {
namespace {

using namespace testing;  // the synthetic pages of scan_test_images.hpp

// A page with two square fragments, 10 x 10 and 6 x 6 px.
void write_page(const std::filesystem::path& path) {
  cv::Mat m = page(40, 40);
  square(m, 5, 5, 10, 10);
  square(m, 25, 25, 6, 6);
  write_grey_image(to_grey(m), path);
}

TEST(ScanToFiles, ScansEveryImageAndWritesEveryOutput) {
  ::shellfrag::testing::TempDir dir;
  write_page(dir / "a.png");
  write_page(dir / "b.png");
  ScanRequest request;
  request.inputs = {(dir / "a.png").string(), (dir / "b.png").string()};
  request.settings.dpi = 300;
  request.experiment_file = (dir / "e.h5").string();
  request.csv_file = (dir / "f.csv").string();
  request.overlay_dir = (dir / "overlays").string();
  request.command = "shellfrag scan a.png b.png";
  std::vector<std::string> seen;
  const ScanResult result =
      scan_to_files(request, [&](const std::string& file, const ImageScan&) { seen.push_back(file); });
  EXPECT_EQ(seen, request.inputs);  // in order, as they were scanned
  ASSERT_EQ(result.experiment.images.size(), 2u);
  EXPECT_EQ(result.experiment.command, request.command);
  EXPECT_EQ(result.experiment.settings.dpi, 300.0);
  EXPECT_EQ(result.overlays, 2u);
  for (const auto& image : result.experiment.images) EXPECT_TRUE(image.scan.labels.empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "e.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir / "f.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "overlays" / "a.png.overlay.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "overlays" / "b.png.overlay.png"));
}

TEST(ScanToFiles, AFailingImageLeavesNothingBehind) {
  ::shellfrag::testing::TempDir dir;
  write_page(dir / "a.png");
  ::shellfrag::testing::write_file(dir / "b.png", "not a png");
  ScanRequest request;
  request.inputs = {(dir / "a.png").string(), (dir / "b.png").string()};
  request.experiment_file = (dir / "e.h5").string();
  request.csv_file = (dir / "f.csv").string();
  request.overlay_dir = (dir / "overlays").string();
  EXPECT_THROW(scan_to_files(request, nullptr), InputError);
  EXPECT_EQ(dir.entry_count(), 2u);  // the two images: no outputs, no overlay folder
}

TEST(ScanToFiles, RefusesAWrongExtensionBeforeReadingAnything) {
  ScanRequest request;
  request.inputs = {"/nonexistent/a.png"};
  request.experiment_file = "out.csv";
  EXPECT_THROW(scan_to_files(request, nullptr), UsageError);
}

}  // namespace
}  // namespace shellfrag::imaging
