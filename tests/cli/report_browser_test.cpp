// report.html in a real browser: Debian's chromium, headless, no network, a fresh profile.
// Checks that the page loaded (its last section is in the DOM Chromium built), that every
// plot is an <svg> with drawn path data, and keeps a screenshot of the page with the test
// output: build/test-output/report_browser/report.png (and dom.html beside it). A missing
// chromium FAILS the test (scripts/setup.sh installs Debian's chromium); set
// SHELLFRAG_SKIP_BROWSER=1 to skip it explicitly. Network: every host resolves to nothing
// (--host-resolver-rules), and every src/href in the DOM must be '#...' or 'data:'.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/report_fixture.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

std::string chromium_path() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (std::filesystem::exists(p)) return p;
  }
  return {};
}

// Tall enough for the whole report of the fixture (2 runs: about 9000 px at 1200 px wide).
constexpr int window_height = 12000;

// Runs chromium headless on `page` with `mode` (--dump-dom or --screenshot=...), stdout to `out`.
int run_chromium(const std::string& chromium, const std::string& mode, const std::filesystem::path& page,
                 const std::filesystem::path& out) {
  testing::TempDir profile;
  const std::string command = "timeout 120 " + q(chromium) +
                              " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                              " --disable-background-networking --disable-component-update --disable-sync"
                              " --disable-dev-shm-usage --hide-scrollbars --host-resolver-rules=\"MAP * ~NOTFOUND\""
                              " --user-data-dir=" +
                              q(profile.path()) + " --window-size=1200," + std::to_string(window_height) + " " + mode +
                              " " + q("file://" + page.string()) + " >" + q(out) + " 2>" + q(profile / "stderr");
  return std::system(command.c_str());
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const std::filesystem::path& png) {
  const std::string bytes = testing::read_file(png);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  const auto u32 = [&](std::size_t at) {
    return static_cast<int>(static_cast<unsigned char>(bytes[at]) << 24 |
                            static_cast<unsigned char>(bytes[at + 1]) << 16 |
                            static_cast<unsigned char>(bytes[at + 2]) << 8 | static_cast<unsigned char>(bytes[at + 3]));
  };
  return {u32(16), u32(20)};
}

TEST(ReportBrowser, PageLoadsAndEveryPlotIsDrawnInChromium) {
  const std::string chromium = chromium_path();
  if (chromium.empty()) {
    const char* skip = std::getenv("SHELLFRAG_SKIP_BROWSER");
    if (skip && std::string(skip) == "1") GTEST_SKIP() << "SHELLFRAG_SKIP_BROWSER=1: browser test skipped on request";
    FAIL() << "chromium is not installed (scripts/setup.sh installs Debian's chromium; SHELLFRAG_SKIP_BROWSER=1 skips)";
  }
  testing::TempDir dir;
  const auto in = testing::make_report_inputs(dir);
  const Result r = testing::shellfrag(testing::report_args(in, dir / "rep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto page = dir / "rep" / "report.html";
  const std::string html = testing::read_file(page);
  const auto out = std::filesystem::path(SHELLFRAG_TEST_OUTPUT_DIR) / "report_browser";
  std::filesystem::create_directories(out);

  ASSERT_EQ(run_chromium(chromium, "--dump-dom", page, out / "dom.html"), 0);
  const std::string dom = testing::read_file(out / "dom.html");
  ASSERT_TRUE(contains(dom, "<h1>Fragmentation of shells")) << dom.substr(0, 500);
  ASSERT_TRUE(contains(dom, "<section id=\"provenance\">")) << "the page did not load to its end";
  // Every <svg> of the page is in the DOM, and each has drawn paths (gnuplot's curves, axes).
  std::size_t svgs_in_file = 0;
  for (auto at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++svgs_in_file;
  EXPECT_GE(svgs_in_file, 10U);  // F(m), rescaled, 3 per run, the match's objective and F(m)
  ASSERT_TRUE(contains(dom, "<section id=\"match\">")) << "the match section";
  std::size_t svgs = 0;
  // A <path> whose d attribute holds at least 40 characters of drawing commands.
  const auto has_drawn_path = [](const std::string& svg) {
    for (auto at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) {
      const auto end = svg.find('>', at);
      const auto d = svg.find(" d=\"", at);
      if (d == std::string::npos || d > end) continue;
      const auto close = svg.find('"', d + 4);
      if (close != std::string::npos && close - (d + 4) >= 40) return true;
    }
    return false;
  };
  for (auto at = dom.find("<svg"); at != std::string::npos; at = dom.find("<svg", at + 1)) {
    ++svgs;
    const auto end = dom.find("</svg>", at);
    ASSERT_NE(end, std::string::npos);
    const std::string one = dom.substr(at, end - at);
    EXPECT_TRUE(has_drawn_path(one)) << "svg " << svgs << " has no drawn path";
  }
  EXPECT_EQ(svgs, svgs_in_file);
  EXPECT_TRUE(contains(dom, "<img src=\"data:image/png;base64,"));
  // Nothing that could fetch: every src= and href= (xlink:href too) is a fragment or data: URI.
  std::size_t links = 0;
  for (const std::string attr : {"src=\"", "href=\""}) {
    for (auto at = dom.find(attr); at != std::string::npos; at = dom.find(attr, at + 1)) {
      ++links;
      const std::string value = dom.substr(at + attr.size(), 40);
      EXPECT_TRUE(value.rfind('#', 0) == 0 || value.rfind("data:", 0) == 0) << attr << value;
    }
  }
  EXPECT_GT(links, 0U);

  const auto shot = out / "report.png";
  std::filesystem::remove(shot);
  ASSERT_EQ(run_chromium(chromium, "--screenshot=" + shot.string(), page, out / "screenshot.log"), 0);
  ASSERT_TRUE(std::filesystem::exists(shot));
  EXPECT_EQ(png_size(shot), (std::pair<int, int>{1200, window_height}));
  EXPECT_GT(std::filesystem::file_size(shot), 100000U);  // a drawn page, not a blank one
  std::cout << "screenshot: " << shot.string() << '\n';
}

}  // namespace
}  // namespace shellfrag
