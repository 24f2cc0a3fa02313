// End-to-end runs of `shellfrag render-scan`: a small simulated run rendered as a scan, scanned
// back with `shellfrag scan`, and the masses compared with the ground truth beside the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/io/h5.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

std::string scene(const std::string& name) { return std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/" + name; }

// A small impacted shell: 600 nodes at 650 J, about 100 fragments (seconds in Release and ASan).
void simulate_small(const std::filesystem::path& out, double energy = 650) {
  const Result r = shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(out) +
                             " --set mesh.nodes=600 --set load.energy=" + std::to_string(energy));
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// The area_px column of a fragment CSV written by scan.
std::vector<double> csv_areas(const std::filesystem::path& csv) {
  std::istringstream in(testing::read_file(csv));
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string image, label, area;
    std::getline(fields, image, ',');
    std::getline(fields, label, ',');
    std::getline(fields, area, ',');
    out.push_back(std::stod(area));
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RenderScanCli, ScanGivesBackTheTrueMassesExactlyWithoutNoise) {
  testing::TempDir dir;
  simulate_small(dir / "run.h5");
  const Result r =
      shellfrag("render-scan " + q(dir / "run.h5") + " -o " + q(dir / "scan.png") + " --dpi 200 --page fit --dust 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "200 dpi")) << r.out;
  EXPECT_TRUE(contains(r.out, "scan.truth.h5 (synthetic ground truth)")) << r.out;
  EXPECT_TRUE(contains(r.out, "noise: none")) << r.out;

  const h5::File truth = h5::File::open_read(dir / "scan.truth.h5");
  EXPECT_EQ(truth.string_attribute("synthetic"), "true");
  EXPECT_EQ(truth.string_attribute("shellfrag_kind"), "synthetic scan truth");
  EXPECT_TRUE(contains(*truth.string_attribute("command"), "render-scan"));
  const auto fragments = truth.read_int64("pieces/fragment");
  const auto run_fragments = h5::File::open_read(dir / "run.h5").read_doubles("fragments/mass");
  EXPECT_EQ(fragments.size(), run_fragments.size());  // one piece per fragment of the run
  const SampleFile sample = read_mass_sample(dir / "scan.truth.h5");
  EXPECT_EQ(sample.sample.unit, "px");
  EXPECT_EQ(sample.sample.resolution_limit, 20);
  EXPECT_TRUE(std::any_of(sample.sample.provenance.begin(), sample.sample.provenance.end(),
                          [](const auto& kv) { return kv.first == "synthetic" && kv.second == "true"; }));

  // The scan reads the dpi from the PNG and finds every piece with its exact pixel count.
  const Result s = shellfrag("scan " + q(dir / "scan.png") + " --no-fill-holes --dust 20 -o " + q(dir / "exp.h5") +
                             " --csv " + q(dir / "f.csv"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(contains(s.out, "199.9996 dpi (PNG pHYs)")) << s.out;
  std::vector<double> want = sample.sample.masses;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(csv_areas(dir / "f.csv"), want);
  // Synthetic in the image itself (PNG tEXt Comment), recorded by scan per image and in the sample.
  EXPECT_TRUE(contains(testing::read_file(dir / "scan.png"), "synthetic: rendered by shellfrag render-scan"));
  const h5::File exp = h5::File::open_read(dir / "exp.h5");
  EXPECT_EQ(exp.open_group("images/scan.png").string_attribute("synthetic"), "true");
  EXPECT_TRUE(contains(*exp.open_group("images/scan.png").string_attribute("comment"), "run sha256 "));
  EXPECT_EQ(truth.string_attribute("run_sha256")->size(), 64U);
  EXPECT_TRUE(contains(*truth.string_attribute("run_command"), "simulate"));
  EXPECT_TRUE(contains(*truth.string_attribute("run_scene"), "energy"));
  const SampleFile scanned = read_mass_sample(dir / "exp.h5");
  EXPECT_TRUE(std::any_of(scanned.sample.provenance.begin(), scanned.sample.provenance.end(),
                          [](const auto& kv) { return kv.first == "synthetic" && kv.second == "true"; }));
  EXPECT_EQ(scanned.sample.total_mass, sample.sample.total_mass);  // no dust specks: total = the shell
  // With holes filled (scan's default), each piece measures area_px + hole_px.
  const Result filled = shellfrag("scan " + q(dir / "scan.png") + " --dust 20 --csv " + q(dir / "g.csv"));
  ASSERT_EQ(filled.exit_code, 0) << filled.err;
  const auto area = truth.read_int64("pieces/area_px");
  const auto hole = truth.read_int64("pieces/hole_px");
  std::vector<double> with_holes;
  for (std::size_t i = 0; i < area.size(); ++i) {
    if (area[i] >= 20) with_holes.push_back(static_cast<double>(area[i] + hole[i]));
  }
  std::sort(with_holes.begin(), with_holes.end());
  EXPECT_EQ(csv_areas(dir / "g.csv"), with_holes);
}

// The progress line: on a terminal (script(1) gives the command a pseudo-terminal) each stage
// shows with its percentage; in a pipe (logs, CI) stderr stays empty.
TEST(RenderScanCli, ShowsProgressOnATerminalAndStaysQuietInAPipe) {
  testing::TempDir dir;
  simulate_small(dir / "run.h5");
  const std::string args = "render-scan " + q(dir / "run.h5") + " --dpi 150 --page fit -o ";
  const Result piped = shellfrag(args + q(dir / "piped.png"));
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "");
  const std::string command = "'" + std::string(SHELLFRAG_EXE) + "' " + args + q(dir / "terminal.png");
  const Result terminal = testing::run_command("script -qec \"" + command + "\" /dev/null");
  ASSERT_EQ(terminal.exit_code, 0) << terminal.out << terminal.err;
  EXPECT_TRUE(contains(terminal.out, "\rrender-scan: rasterising pieces 100%")) << terminal.out;
  EXPECT_TRUE(contains(terminal.out, "render-scan: writing the PNG")) << terminal.out;
  EXPECT_TRUE(contains(terminal.out, "wrote ")) << terminal.out;  // the results after the cleared line
  EXPECT_TRUE(std::filesystem::exists(dir / "terminal.png"));
}

TEST(RenderScanCli, WithScannerNoiseTheScannedMassesStayWithinAFewPerCent) {
  testing::TempDir dir;
  simulate_small(dir / "run.h5");
  const Result r = shellfrag("render-scan " + q(dir / "run.h5") + " -o " + q(dir / "scan.png") +
                             " --dpi 300 --page fit --dust 20 --noise 3 --blur 0.7 --illumination 0.05"
                             " --dust-specks 40 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "40 dust specks; seed 3")) << r.out;
  const Result s = shellfrag("scan " + q(dir / "scan.png") + " --no-fill-holes --dust 20 --csv " + q(dir / "f.csv"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const SampleFile truth = read_mass_sample(dir / "scan.truth.h5");
  std::vector<double> want = truth.sample.masses;
  std::sort(want.begin(), want.end());
  const std::vector<double> got = csv_areas(dir / "f.csv");
  ASSERT_EQ(got.size(), want.size()) << s.out;  // every piece found, every speck below the cut-off
  double total_got = 0, total_want = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    total_got += got[i];
    total_want += want[i];
  }
  EXPECT_NEAR(total_got / total_want, 1.0, 0.01);
}

// The bundled sample scans (data/scans, SYNTHETIC) against their truth: every piece above the
// dust cut-off is found as one object at its centroid with its true pixel count within 1% or
// 2 px, whichever is larger (the light noise of these pages, blur 0.6 px, sigma 1 grey level,
// 3% illumination, flips a boundary pixel now and then), no speck or
// split piece adds an object, and the total agrees within 0.05%. Scanned like the main job.
TEST(RenderScanCli, TheBundledSampleScansGiveBackEveryPieceOfTheirTruth) {
  testing::TempDir dir;
  const std::string scans = std::string(SHELLFRAG_SOURCE_DIR) + "/data/scans";
  int pages = 0;
  for (const int egg : {1, 2, 3}) {
    const std::string name = "egg-" + std::to_string(egg);
    const std::filesystem::path csv = dir / (name + ".csv");
    const Result s = shellfrag("scan " + q(scans + "/" + name + ".png") + " --no-fill-holes --dust 20 --csv " + q(csv));
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const h5::File truth = h5::File::open_read(scans + "/" + name + ".truth.h5");
    EXPECT_EQ(truth.string_attribute("synthetic"), "true");
    const auto area = truth.read_doubles("pieces/area_px");
    const auto below = truth.read_int64("pieces/below_dust");
    const auto cx = truth.read_doubles("pieces/cx"), cy = truth.read_doubles("pieces/cy");
    struct Object {
      double area, cx, cy;
    };
    std::vector<Object> found;
    std::istringstream in(testing::read_file(csv));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::vector<std::string> f;
      for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
      ASSERT_GE(f.size(), 6U) << line;
      found.push_back({std::stod(f[2]), std::stod(f[4]), std::stod(f[5])});
    }
    double want_total = 0, got_total = 0, worst = 0;
    std::size_t expected = 0;
    for (std::size_t i = 0; i < area.size(); ++i) {
      if (below[i] != 0) continue;
      ++expected;
      const auto it = std::min_element(found.begin(), found.end(), [&](const Object& a, const Object& b) {
        return std::hypot(a.cx - cx[i], a.cy - cy[i]) < std::hypot(b.cx - cx[i], b.cy - cy[i]);
      });
      ASSERT_NE(it, found.end());
      EXPECT_LT(std::hypot(it->cx - cx[i], it->cy - cy[i]), 1.0) << name << " piece " << i;
      const double error = std::abs(it->area - area[i]) / area[i];
      worst = std::max(worst, error);
      EXPECT_LE(std::abs(it->area - area[i]), std::max(0.01 * area[i], 2.0))
          << name << " piece " << i << ": " << it->area << " px, truth " << area[i];
      want_total += area[i];
      got_total += it->area;
    }
    EXPECT_EQ(found.size(), expected) << name;
    EXPECT_NEAR(got_total, want_total, 5e-4 * want_total) << name;
    std::cout << name << ": " << expected << " pieces, largest error " << worst * 100 << "%, total "
              << (got_total / want_total - 1) * 100 << "%\n";
    ++pages;
  }
  EXPECT_EQ(pages, 3);
}

TEST(RenderScanCli, BadInputLeavesNothingBehind) {
  testing::TempDir dir;
  Result r = shellfrag("render-scan " + q(dir / "none.h5") + " -o " + q(dir / "scan.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "none.h5")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  r = shellfrag("render-scan " + q(dir / "none.h5") + " -o " + q(dir / "scan.jpg"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "use the extension .png")) << r.err;
  r = shellfrag("render-scan " + q(dir / "none.h5") + " -o " + q(dir / "scan.png") + " --dpi 10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--dpi 10: out of range, allowed [50, 4800] dots per inch")) << r.err;
  // An unbroken shell cannot be laid flat: a one-line error, no image, no truth.
  simulate_small(dir / "intact.h5", 1.0);
  r = shellfrag("render-scan " + q(dir / "intact.h5") + " -o " + q(dir / "scan.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "cannot be laid flat")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "scan.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "scan.truth.h5"));
  EXPECT_EQ(dir.entry_count(), 2U);  // intact.h5 and intact.xdmf only
}

}  // namespace
}  // namespace shellfrag
