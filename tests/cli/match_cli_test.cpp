// End-to-end runs of `shellfrag match`: the recovery of a load the test does not tell it
// (runs at L* rendered as scans, scanned, matched), for impact and pressure; a second match
// that reruns nothing; and the one-line refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/json_parse.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

const std::string kSource = SHELLFRAG_SOURCE_DIR;
constexpr int kNodes = 600;  // small enough for the suite; one node's cell is 650 px at 200 dpi

std::string scene_of(const std::string& loading) {
  return kSource + (loading == "impact" ? "/data/scenes/impact-small.toml" : "/data/scenes/pressure-small.toml");
}

// Three eggs broken at `load` (seeds 101-103, which the match never uses), scanned.
std::filesystem::path synthetic_experiment(const TempDir& dir, const std::string& loading, double load) {
  const std::string key = loading == "impact" ? "load.energy" : "load.pressure";
  std::string pages;
  for (int seed = 101; seed <= 103; ++seed) {
    const auto run = dir / ("egg-" + std::to_string(seed) + ".h5");
    const auto png = dir / ("egg-" + std::to_string(seed) + ".png");
    Result r = shellfrag("simulate " + q(scene_of(loading)) + " -o " + q(run) + " --seed " + std::to_string(seed) +
                         " --set mesh.nodes=" + std::to_string(kNodes) + " --set " + key + "=" + std::to_string(load) +
                         " --threads 1");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = shellfrag("render-scan " + q(run) + " -o " + q(png) + " --dpi 200 --page fit --noise 1 --seed " +
                  std::to_string(seed));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    pages += " " + q(png);
  }
  const auto experiment = dir / "experiment.h5";
  const Result r = shellfrag("scan" + pages + " --no-fill-holes --dust 20 --loading " +
                             std::string(loading == "impact" ? "impact" : "explosion") + " -o " + q(experiment));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return experiment;
}

std::string match_args(const std::filesystem::path& experiment, const std::string& loading,
                       const std::filesystem::path& out, const std::string& range) {
  return "match " + q(experiment) + " " + q(scene_of(loading)) + " -o " + q(out) +
         " --set mesh.nodes=" + std::to_string(kNodes) + " --range " + range + " --points 7 --refine 1 --seeds 3";
}

void expect_recovered(const std::string& loading, double truth, const std::string& range) {
  TempDir dir;
  const auto experiment = synthetic_experiment(dir, loading, truth);
  const auto out = dir / "match";
  const Result r = shellfrag(match_args(experiment, loading, out, range));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(contains(r.out, "coarse grid: 21 run(s) to do")) << r.out;
  EXPECT_TRUE(contains(r.out, "experiment " + experiment.string() + ": 3 shell(s)")) << r.out;
  const auto m = JsonParser::parse(testing::read_file(out / "match.json"));
  const auto& matched = m["matched"];
  EXPECT_EQ(matched["parameter"].string(), loading == "impact" ? "energy" : "pressure");
  EXPECT_EQ(matched["unit"].string(), loading == "impact" ? "J" : "Pa");
  // The proof of the calibration: the interval holds the load the runs were made at, and it
  // says something (narrower than a factor 2 in a range of 30).
  EXPECT_LE(matched["low"].number(), truth) << r.out;
  EXPECT_GE(matched["high"].number(), truth) << r.out;
  EXPECT_LT(matched["high"].number() / matched["low"].number(), 2.0) << r.out;
  EXPECT_TRUE(matched["identifiable"].boolean()) << r.out;
  EXPECT_LE(matched["low"].number(), matched["value"].number());
  EXPECT_GE(matched["high"].number(), matched["value"].number());
  // Every evaluation: 3 runs that exist, all four objectives.
  const auto& evaluations = m["evaluations"].array();
  EXPECT_GE(evaluations.size(), 8u);  // 7 coarse loads and the refinement's
  double previous = 0;
  for (const auto& e : evaluations) {
    EXPECT_GT(e["load"].number(), previous);
    previous = e["load"].number();
    ASSERT_EQ(e["runs"].array().size(), 3u);
    for (const auto& run : e["runs"].array()) EXPECT_TRUE(std::filesystem::exists(out / "runs" / run.string()));
    for (const char* objective : {"ks", "ad", "average_mass", "fragment_count"}) {
      EXPECT_GE(e["objectives"][objective]["misfit"].number(), 0.0) << objective;
    }
  }
  EXPECT_EQ(m["runs"].number(), 3.0 * static_cast<double>(evaluations.size()));
  EXPECT_EQ(m["experiment_shells"].number(), 3.0);
  EXPECT_TRUE(std::filesystem::exists(out / "runs" / "sweep.json"));

  // Again: every run is found (none is done twice), and the answer is the same.
  const Result again = shellfrag(match_args(experiment, loading, out, range));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(contains(again.out, "coarse grid: 0 run(s) to do")) << again.out;
  EXPECT_TRUE(contains(again.out, "refinement 1: 0 run(s) to do")) << again.out;
  const auto m2 = JsonParser::parse(testing::read_file(out / "match.json"));
  EXPECT_EQ(m2["runs_now"].number(), 0.0);
  EXPECT_EQ(m2["matched"]["value"].number(), matched["value"].number());
  EXPECT_EQ(m2["matched"]["low"].number(), matched["low"].number());
}

TEST(MatchCli, RecoversAnImpactEnergyItWasNotTold) { expect_recovered("impact", 900.0, "200:6000"); }

TEST(MatchCli, RecoversAPressureItWasNotTold) { expect_recovered("pressure", 3000.0, "600:18000"); }

TEST(MatchCli, RefusesAPressureSceneForAnImpactExperimentAndARangeThatCannotBracket) {
  TempDir dir;
  const auto experiment = synthetic_experiment(dir, "impact", 900.0);
  Result r = shellfrag(match_args(experiment, "pressure", dir / "m", "600:18000"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "an impact experiment cannot be matched by")) << r.err;
  EXPECT_TRUE(contains(r.err, "use a scene of load.kind = 'impact'")) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m" / "match.json"));
  // Between 400 and 750 J the shells break into fewer pieces the lower the load, all fewer than
  // the experiment's: the best is the range's top, and the match lies beyond it.
  r = shellfrag(match_args(experiment, "impact", dir / "m", "400:750") + " --objective fragment_count");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(contains(r.err, "lies at the upper end of the range, E0 = 750 J")) << r.err;
  EXPECT_TRUE(contains(r.err, "widen --range")) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m" / "match.json"));
  // Every load of 50-200 J leaves the shells (nearly) whole, equally far from the experiment:
  // an honest "not identifiable", not a made-up value.
  r = shellfrag(match_args(experiment, "impact", dir / "flat", "50:200") + " --objective ks");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "not identifiable in [50, 200] J")) << r.out;
  const auto m = JsonParser::parse(testing::read_file(dir / "flat" / "match.json"));
  EXPECT_FALSE(m["matched"]["identifiable"].boolean());
}

TEST(MatchCli, RefusesBadOptionsAndInputsInOneLine) {
  TempDir dir;
  testing::write_file(dir / "empty.txt", "# no masses\n");
  const std::string scene = q(scene_of("impact"));
  struct Case {
    std::string args;
    int exit_code;
    std::string message;
  };
  const Case cases[] = {
      {"match " + q(dir / "none.h5") + " " + scene + " -o " + q(dir / "m"), 1, "none.h5: no such file"},
      {"match " + q(dir / "empty.txt") + " " + scene + " -o " + q(dir / "m"), 1, "empty.txt"},
      {"match " + q(dir / "empty.txt") + " " + scene + " -o " + q(dir / "m") + " --objective chi2", 2,
       "--objective chi2: must be one of ks, ad, average_mass, fragment_count"},
      {"match " + q(dir / "empty.txt") + " " + scene + " -o " + q(dir / "m") + " --range 5:1", 2,
       "--range '5:1': expected LO:HI with 0 < LO < HI"},
      {"match " + q(dir / "empty.txt") + " " + scene + " -o " + q(dir / "m") + " --seeds 1", 2,
       "--seeds 1: must be in [2, 100000]"},
      {"match " + q(dir / "empty.txt") + " " + scene + " -o " + q(dir / "m") + " --points 2", 2,
       "--points 2: must be in [3, 1000]"},
  };
  for (const Case& c : cases) {
    const Result r = shellfrag(c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << c.args << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m" / "match.json"));
  }
}

}  // namespace
}  // namespace shellfrag
