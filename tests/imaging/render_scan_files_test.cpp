// render-scan's files: the PNG (marked synthetic) and the truth beside it, written together.
#include "shellfrag/imaging/render_scan_files.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "imaging/shell_run_fixture.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::imaging {
namespace {

RenderRequest octant_request(const testing::TempDir& dir) {
  testing::write_icosphere_run(dir / "run.h5", 3, 1.0, testing::octants_with_singles(0.97));
  RenderRequest request;
  request.run = (dir / "run.h5").string();
  request.image_file = (dir / "scan.png").string();
  request.settings.dpi = 100;
  request.settings.page = "fit";
  request.settings.dust_px = 5;
  request.command = "shellfrag render-scan run.h5 -o scan.png";
  return request;
}

TEST(RenderScanFiles, TheTruthFileIsNamedAfterTheImage) {
  EXPECT_EQ(default_truth_path("scan.png"), "scan.truth.h5");
  EXPECT_EQ(default_truth_path("out/a.b.png"), "out/a.b.truth.h5");
}

TEST(RenderScanFiles, SettingsTomlListsEveryKey) {
  RenderSettings s;
  s.noise = 2.5;
  EXPECT_EQ(render_settings_toml(s),
            "dpi = 600\nshell_diameter_mm = 45\npage = \"a4\"\nmargin_mm = 10\ngap_mm = 2\ndust_px = 20\n"
            "blur_px = 0\nillumination = 0\nnoise = 2.5\ndust_specks = 0\nseed = 1\n");
}

TEST(RenderScanFiles, WritesTheMarkedImageAndTheTruthAndReportsEachStage) {
  testing::TempDir dir;
  const RenderRequest request = octant_request(dir);
  std::vector<std::string> stages;
  const RenderedFiles files = render_scan_to_files(request, [&](std::string_view stage, double) {
    if (stages.empty() || stages.back() != stage) stages.emplace_back(stage);
  });
  EXPECT_EQ(files.truth_file, (dir / "scan.truth.h5").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "scan.truth.h5"));
  EXPECT_FALSE(files.scan.pieces.empty());
  const std::string comment = read_image_comment(dir / "scan.png");
  EXPECT_EQ(comment.rfind("synthetic: rendered by shellfrag render-scan", 0), 0u) << comment;
  EXPECT_NE(comment.find(request.command), std::string::npos);
  ASSERT_GE(stages.size(), 3u);
  EXPECT_EQ(stages.front(), "reading the run");
  EXPECT_EQ(stages[stages.size() - 2], "writing the PNG");
  EXPECT_EQ(stages.back(), "writing the truth file");
}

TEST(RenderScanFiles, RefusesBadNamesBeforeReadingTheRun) {
  testing::TempDir dir;
  RenderRequest request = octant_request(dir);
  request.image_file = (dir / "scan.tif").string();
  EXPECT_THROW(render_scan_to_files(request, {}), UsageError);
  request = octant_request(dir);
  request.truth_file = request.run;  // would overwrite the run
  EXPECT_THROW(render_scan_to_files(request, {}), UsageError);
  EXPECT_EQ(dir.entry_count(), 1u);  // the run alone
}

TEST(RenderScanFiles, PieceTotalsSplitAtTheDustCutOff) {
  RenderedScan scan;
  scan.pieces.resize(3);
  scan.pieces[0].area_px = 100;
  scan.pieces[0].hole_px = 4;
  scan.pieces[1].area_px = 3;
  scan.pieces[2].area_px = 9;
  const PieceTotals t = piece_totals(scan, 10);
  EXPECT_EQ(t.total_px, 112);
  EXPECT_EQ(t.below_dust, 2);
  EXPECT_EQ(t.below_dust_px, 12);
  EXPECT_EQ(t.hole_px, 4);
}

}  // namespace
}  // namespace shellfrag::imaging
