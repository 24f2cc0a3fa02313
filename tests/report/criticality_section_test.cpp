// The criticality section from a hand-made criticality.json with the layout `shellfrag
// criticality` writes, read through sweep::read_criticality_record (the CLI test runs the real
// analysis, which draws the same figures).
#include "shellfrag/report/criticality_section.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/sweep/criticality_analysis.hpp"
#include "shellfrag/sweep/criticality_json.hpp"
#include "support/error_message.hpp"

namespace shellfrag::report {
namespace {

sweep::CriticalityRecord record_of(const std::string& text, const std::string& source = "criticality.json") {
  return sweep::read_criticality_record(parse_json(text, source), source);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A minimal criticality.json: 5 control values, a line above Pc = 1000 with alpha = 0.7.
std::string criticality_json(bool with_curves = true) {
  std::ostringstream text;
  JsonWriter j(text);
  const auto mean = [&](const char* name, double m, double e) {
    j.key(name).begin_object();
    j.key("mean").value(m);
    j.key("error").value(e);
    j.key("count").value(3);
    j.end_object();
  };
  const auto line = [&](const char* name, double slope, double lo, double hi, int points) {
    j.key(name).begin_object();
    j.key("slope").value(slope);
    j.key("slope_err").value(0.01);
    j.key("intercept").value(0.3);
    j.key("r2").value(0.99);
    j.key("points").value(points);
    j.key("x_low").value(lo);
    j.key("x_high").value(hi);
    j.end_object();
  };
  const auto exponent = [&](const char* name, double v, double paper) {
    j.key(name).begin_object();
    j.key("value").value(v);
    j.key("error").value(0.02);
    j.key("paper").value(paper);
    j.end_object();
  };
  j.begin_object();
  j.key("load").value("pressure");
  j.key("folder").value("out/<sweep>");
  j.key("control").value("P0");
  j.key("unit").value("Pa");
  j.key("nodes").value(2000);
  j.key("run_files").value(15);
  j.key("bootstrap_replicates").value(200);
  j.key("controls").begin_array();
  const double xs[] = {800, 900, 1100, 1300, 2000};
  for (double x : xs) {
    j.begin_object();
    j.key("control").value(x);
    j.key("events").value(3);
    const bool broke = x > 1000;
    mean("largest_fraction", broke ? 2.0 * std::pow(x - 1000, -0.7) : 1.0, 0.01);
    mean("second_fraction", broke ? 0.1 : 0.0, 0.01);
    mean("average_mass", broke ? 0.05 * std::pow(x - 1000, -0.8) : NAN, 0.001);
    mean("fragments", broke ? 100.0 : 1.0, 1.0);
    j.end_object();
  }
  j.end_array();
  j.key("critical").begin_object();
  j.key("value").value(1000.0);
  j.key("error").value(12.0);
  j.key("bracket_low").value(900.0);
  j.key("bracket_high").value(1100.0);
  j.key("at_bracket_edge").value(false);
  j.key("peak_second_fraction").value(1100.0);
  j.key("peak_average_mass").value(1100.0);
  j.key("scan_c").begin_array().value(950.0).value(1000.0).value(1050.0).end_array();
  j.key("scan_ssr").begin_array().value(0.1).value(0.01).value(0.2).end_array();
  j.end_object();
  j.key("exponents").begin_object();
  exponent("alpha", 0.7, 0.66);
  exponent("beta", NAN, NAN);
  exponent("gamma", 0.8, 0.8);
  exponent("gamma_below", NAN, NAN);
  j.end_object();
  j.key("lines").begin_object();
  line("largest_above", -0.7, 1100, 2000, 3);
  line("largest_below", NAN, 0, 0, 0);
  line("mass_above", -0.8, 1100, 2000, 3);
  line("mass_below", NAN, 0, 0, 0);
  j.end_object();
  j.key("transition").begin_object();
  j.key("kind").value("abrupt");
  j.key("criterion").value("a drop >= 0.5");
  j.key("largest_drop").value(0.8);
  j.end_object();
  j.key("collapse").begin_object();
  j.key("delta").value(1.6);
  j.key("delta_error").value(0.05);
  j.key("tau").value(1.5);
  j.key("tau_error").value(0.04);
  j.key("paper_delta").value(1.6);
  j.key("paper_tau").value(1.55);
  j.key("curves").begin_array();
  if (with_curves) {
    for (double x : {1100.0, 1300.0}) {
      j.begin_object();
      j.key("control").value(x);
      j.key("average_mass").value(x == 1100 ? 0.01 : 0.005);
      j.key("u").begin_array().value(0.1).value(1.0).value(3.0).end_array();
      j.key("density").begin_array().value(100.0).value(5.0).value(0.1).end_array();
      j.end_object();
    }
  }
  j.end_array();
  j.end_object();
  j.end_object();
  return text.str();
}

TEST(CriticalitySection, FiguresForEveryAnalogueOfThePaper) {
  const auto figures = criticality_figures(record_of(criticality_json()));
  std::vector<std::string> stems;
  for (const auto& f : figures) stems.push_back(f.stem);
  EXPECT_EQ(stems, (std::vector<std::string>{"order-parameter", "average-mass", "fragments", "largest-loglog",
                                             "mass-loglog", "straightness", "collapse"}));
  // The log-log figure holds the points above Pc against P0 - Pc and the fitted line at them.
  const auto& loglog = figures[3].figure;
  ASSERT_EQ(loglog.data.size(), 1u);  // no points below Pc: no second block
  EXPECT_EQ(loglog.data[0].columns[0], (std::vector<double>{100, 300, 1000}));
  EXPECT_NEAR(loglog.data[0].columns[3][0], std::pow(10.0, 0.3 - 0.7 * 2.0), 1e-12);
  // The collapse multiplies F by M^delta.
  EXPECT_NEAR(figures[6].figure.data[0].columns[1][0], 100.0 * std::pow(0.01, 1.6), 1e-12);
  EXPECT_EQ(figures[6].figure.data.size(), 2u);
}

TEST(CriticalitySection, SectionShowsTheTableTheFiguresAndItsNumbers) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)";
  const ReportSection s = criticality_section(record_of(criticality_json()));
  EXPECT_EQ(s.id, "criticality");
  EXPECT_EQ(count(s.html, "<svg"), 7u);
  EXPECT_NE(s.html.find("out/&lt;sweep&gt;"), std::string::npos);  // escaped
  EXPECT_NE(s.html.find("<td>alpha</td><td>0.7 &plusmn; 0.02</td><td>0.66</td>"), std::string::npos) << s.html;
  EXPECT_NE(s.html.find("<b>abrupt</b>"), std::string::npos);
  std::ostringstream numbers;
  JsonWriter j(numbers);
  s.write_numbers(j);
  const JsonValue n = parse_json(numbers.str(), "numbers");
  EXPECT_EQ(n["critical"].number(), 1000.0);
  EXPECT_EQ(n["alpha"]["value"].number(), 0.7);
  EXPECT_EQ(n["delta"]["paper"].number(), 1.6);
  EXPECT_TRUE(n["beta"]["value"].is_null());
}

TEST(CriticalitySection, WithoutCollapseCurvesThereIsNoCollapseFigure) {
  const auto figures = criticality_figures(record_of(criticality_json(false)));
  EXPECT_EQ(figures.size(), 6u);
}

// Each realization's drop, read once for the criticality section and the paper table: shown
// when measured, nothing for files of older versions or without two loads within the step.
TEST(CriticalitySection, RealizationDropIsShownWhereMeasured) {
  const auto drop = [](const std::string& realization_drop) {
    std::string text = criticality_json();
    const std::string kind = "\"kind\": \"abrupt\"";
    text.replace(text.find(kind), kind.size(), kind + realization_drop);
    return realization_drop_text(record_of(text));
  };
  const RealizationDropText measured =
      drop(", \"realization_drop\": {\"mean\": 0.92, \"error\": 0.03, \"seeds\": 4, \"largest\": 1}");
  EXPECT_EQ(measured.value, "0.92 &plusmn; 0.03");
  EXPECT_EQ(measured.seeds, 4.0);
  EXPECT_EQ(drop("").value, "");
  EXPECT_EQ(drop(", \"realization_drop\": {\"mean\": null, \"error\": null, \"seeds\": 0, \"largest\": null}").value,
            "");
}

TEST(CriticalitySection, AMissingFieldNamesTheFileAndTheField) {
  const std::string message = testing::error_message_of<InputError>([&] {
    (void)record_of(R"({"load": "pressure", "nodes": 2000, "run_files": 3, "bootstrap_replicates": 9, "controls": []})",
                    "bad.json");
  });
  EXPECT_NE(message.find("bad.json: "), std::string::npos) << message;
  EXPECT_NE(message.find("critical"), std::string::npos) << message;
  EXPECT_THROW((void)record_of(R"({"load": "explosion"})"), InputError);
}

// The record read back from criticality.json is the analysis that wrote it: the section built
// from either is the same.
TEST(CriticalitySection, TheRecordReadBackDrawsWhatTheAnalysisDraws) {
  sweep::SweepResults results;
  results.loading = sim::Loading::impact;
  results.nodes = 500;
  for (const double e : {200.0, 300.0, 400.0, 450.0, 500.0, 550.0, 600.0, 700.0, 900.0, 1200.0}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      sweep::SweepEvent ev;
      ev.control = e;
      ev.seed = seed;
      ev.total_mass = 1.0;
      ev.file = "energy-" + std::to_string(static_cast<int>(e)) + "_seed-" + std::to_string(seed) + ".h5";
      // A largest piece falling smoothly through E = 500 J, the rest in pieces of 2-20 nodes.
      const double largest = 1.0 / (1.0 + std::pow(e / 500.0, 6.0)) * (1.0 - 0.02 * seed) + 0.004;
      ev.masses.push_back(largest);
      double left = 1.0 - largest;
      for (int k = 0; left > 1e-9; ++k) {
        const double piece = std::min(left, 0.002 * (1 + (k * 5 + static_cast<int>(seed)) % 10));
        ev.masses.push_back(piece);
        left -= piece;
      }
      results.events.push_back(std::move(ev));
    }
  }
  sweep::CriticalityOptions options;
  options.bootstrap = 10;
  options.critical.bracket_low = 350;
  options.critical.bracket_high = 700;
  options.bracket_text = "350:700";
  const sweep::CriticalityAnalysis analysis = sweep::analyse_criticality(results, options);
  const sweep::CriticalityRecord direct = sweep::criticality_record(results, analysis, options, "sweep");
  const sweep::CriticalityRecord read =
      record_of(sweep::criticality_json(results, analysis, options, {"sweep", "shellfrag criticality sweep"}));
  const auto a = criticality_figures(direct), b = criticality_figures(read);
  EXPECT_EQ(a.size(), 7u);  // the collapse too
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].stem, b[k].stem);
    EXPECT_EQ(a[k].figure.script, b[k].figure.script) << a[k].stem;
    ASSERT_EQ(a[k].figure.data.size(), b[k].figure.data.size()) << a[k].stem;
    for (std::size_t d = 0; d < a[k].figure.data.size(); ++d) {
      EXPECT_EQ(a[k].figure.data[d].columns, b[k].figure.data[d].columns) << a[k].stem;
    }
  }
  EXPECT_EQ(read.criterion, direct.criterion);
  EXPECT_EQ(read.analysis.jumps.drop.count, direct.analysis.jumps.drop.count);
  EXPECT_EQ(read.analysis.mle.fit.has_value(), direct.analysis.mle.fit.has_value());
}

}  // namespace
}  // namespace shellfrag::report
