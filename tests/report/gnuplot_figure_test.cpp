#include "shellfrag/report/gnuplot_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/output_files.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::report {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

GnuplotFigure power_law_figure() {
  GnuplotFigure fig;
  fig.title = "F(m) <test> & more";
  std::vector<double> m, f;
  for (int i = 0; i < 10; ++i) {
    m.push_back(std::pow(2.0, i));
    f.push_back(std::pow(2.0, -1.5 * i));
  }
  f[3] = std::nan("");  // a gap: written as NaN, skipped by gnuplot
  fig.data.push_back({"F", {m, f}});
  fig.script = "set logscale xy\nplot $F using 1:2 with linespoints pt 7 title 'model'";
  return fig;
}

TEST(GnuplotFigure, DrawsAnSvgElementWithTitleAndData) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)";
  const std::string svg = render_svg(power_law_figure());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << "no XML prolog before the element";
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
  EXPECT_NE(svg.find("<title>F(m) &lt;test&gt; &amp; more</title>"), std::string::npos);
  EXPECT_NE(svg.find("width=\"720\""), std::string::npos);
  EXPECT_NE(svg.find("<title>model</title>"), std::string::npos);  // the plot's group
  // 9 finite points drawn as symbols (one more in the key).
  EXPECT_EQ(count(svg, "gpPt6"), 1u + 9u + 1u);
}

TEST(GnuplotFigure, IdsAreUniquePerFigureAndReferencesFollow) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string a = render_svg(power_law_figure());
  const std::string b = render_svg(power_law_figure());
  // quoted values after `key` ("id=" or "href=#"), a plain scan like the one under test
  const auto values_after = [](const std::string& svg, const std::string& key) {
    std::vector<std::string> values;
    for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
      std::size_t start = at + key.size();
      if (start < svg.size() && (svg[start] == '\'' || svg[start] == '"')) ++start;
      if (key == "href=" && (start >= svg.size() || svg[start++] != '#')) continue;
      const std::size_t end = svg.find_first_of("'\"", start);
      values.push_back(svg.substr(start, end - start));
    }
    return values;
  };
  std::set<std::string> ids_a;
  for (const auto& v : values_after(a, " id=")) ids_a.insert(v);
  ASSERT_FALSE(ids_a.empty());
  for (const auto& v : values_after(b, " id=")) EXPECT_EQ(ids_a.count(v), 0u) << v;
  // Every local reference names an id of the same figure.
  std::size_t refs = 0;
  for (const auto& v : values_after(a, "href=")) {
    EXPECT_EQ(ids_a.count(v), 1u) << v;
    ++refs;
  }
  EXPECT_GT(refs, 0u);
}

TEST(GnuplotFigure, ScriptErrorIsANumericalErrorWithGnuplotsMessage) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  GnuplotFigure fig = power_law_figure();
  fig.script = "plot $Nowhere using 1:2";
  const std::string message = testing::error_message_of<NumericalError>([&] { (void)render_svg(fig); });
  EXPECT_NE(message.find("gnuplot failed"), std::string::npos) << message;
  EXPECT_NE(message.find("Nowhere"), std::string::npos) << message;
}

TEST(GnuplotFigure, MalformedBlocksAreCallerBugs) {
  GnuplotFigure fig = power_law_figure();
  fig.data[0].columns[1].pop_back();
  EXPECT_THROW((void)render_svg(fig), std::invalid_argument);
  fig = power_law_figure();
  fig.data[0].name = "1bad";
  EXPECT_THROW((void)render_svg(fig), std::invalid_argument);
  fig = power_law_figure();
  fig.width_px = 0;
  EXPECT_THROW((void)render_svg(fig), std::invalid_argument);
}

TEST(GnuplotFigure, MissingGnuplotIsAnInputError) {
  const char* saved = std::getenv("PATH");
  const std::string old = saved ? saved : "";
  setenv("PATH", "/nonexistent", 1);
  EXPECT_FALSE(gnuplot_available());
  EXPECT_THROW((void)render_svg(power_law_figure()), InputError);
  setenv("PATH", old.c_str(), 1);
}

TEST(GnuplotFigure, SvgFileIsWrittenWholeOrNotAtAll) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const testing::TempDir dir;
  const auto path = dir.path() / "fig.svg";
  {
    OutputFiles files(dir.path());  // how numerics and criticality write their figures
    files.add("fig.svg", svg_file_text(power_law_figure()));
    files.commit();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("<?xml", 0), 0u);
  EXPECT_NE(text.str().find("</svg>"), std::string::npos);
  GnuplotFigure bad = power_law_figure();
  bad.script = "plot $Nowhere";
  const auto bad_path = dir.path() / "bad.svg";
  EXPECT_THROW(
      {
        OutputFiles files(dir.path());
        files.add("bad.svg", svg_file_text(bad));
        files.commit();
      },
      NumericalError);
  EXPECT_FALSE(std::filesystem::exists(bad_path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1) << "no temporary left";
}

}  // namespace
}  // namespace shellfrag::report
