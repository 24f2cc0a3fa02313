// End-to-end runs of `shellfrag report` on a small experiment and two model runs.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "cli/report_fixture.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/sha256.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

TEST(ReportCli, EverySectionWithItsDataAndEveryNumberInTheJson) {
  testing::TempDir dir;
  const auto in = testing::make_report_inputs(dir);
  const Result r = shellfrag(testing::report_args(in, dir / "rep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "wrote " + (dir / "rep" / "report.html").string())) << r.out;
  EXPECT_TRUE(contains(r.out, "experiment exp (synthetic scans): tau = ")) << r.out;
  EXPECT_TRUE(contains(r.out, "exp vs run-650")) << r.out;
  const std::string html = testing::read_file(dir / "rep" / "report.html");
  const JsonValue j = parse_json(testing::read_file(dir / "rep" / "report.json"), "report.json");
  std::set<std::string> ids;
  for (const auto& s : j["sections"].array()) ids.insert(s.string());
  EXPECT_EQ(ids, (std::set<std::string>{"summary", "mass-distribution", "fits", "rescaled", "diagnostics", "scans",
                                        "match", "provenance"}));
  for (const auto& id : ids) EXPECT_TRUE(contains(html, "<section id=\"" + id + "\">")) << id;
  // The match section: its numbers are match.json's, the KS test of the best load's runs beside them.
  const JsonValue match = parse_json(testing::read_file(in.match), "match.json");
  const auto& m = j["numbers"]["match"];
  EXPECT_EQ(m["value"].number(), match["matched"]["value"].number());
  EXPECT_EQ(m["low"].number(), match["matched"]["low"].number());
  EXPECT_EQ(m["objective"].string(), "fragment_count");
  EXPECT_GE(m["ks"].number(), 0.0);
  EXPECT_LE(m["ks_p"].number(), 1.0);
  EXPECT_TRUE(contains(html, "<strong>E0 = ")) << "match";
  // The fit table's numbers are the JSON's.
  const auto& fits = j["numbers"]["fits"]["fits"].array();
  ASSERT_EQ(fits.size(), 3U);
  EXPECT_EQ(fits[0]["role"].string(), "experiment");
  EXPECT_EQ(fits[0]["unit"].string(), "px");
  EXPECT_EQ(fits[1]["unit"].string(), "kg");
  EXPECT_GT(fits[1]["mle"]["tau"].number(), 1.0);
  EXPECT_EQ(j["numbers"]["fits"]["comparisons"].array().size(), 2U);  // the experiment against each run
  EXPECT_EQ(j["numbers"]["scans"].array().size(), 1U);
  EXPECT_EQ(j["numbers"]["diagnostics"].array().size(), 2U);
  // Provenance: checksums of the inputs as they are on disk.
  const auto& inputs = j["numbers"]["provenance"]["inputs"].array();
  ASSERT_EQ(inputs.size(), 4U);  // experiment, two runs, match.json
  EXPECT_EQ(inputs[1]["sha256"].string(), sha256_file(in.model_a));
  EXPECT_TRUE(contains(html, sha256_file(in.experiment)));
  // Self-contained: images inline, no script, nothing fetched (the only URLs are XML namespaces).
  EXPECT_TRUE(contains(html, "src=\"data:image/png;base64,"));
  // The fixture's scans come from render-scan: the PNG says so, scan records it, the report shows it.
  EXPECT_TRUE(contains(html, "(synthetic scans): tau = ")) << "summary";
  EXPECT_TRUE(contains(html, "<span class=\"note\">(synthetic scans)</span>")) << "overlays";
  EXPECT_FALSE(contains(html, "<script"));
  EXPECT_FALSE(contains(html, "<link"));
  EXPECT_FALSE(contains(html, "src=\"http"));
  EXPECT_FALSE(contains(html, "href=\"http"));
  EXPECT_FALSE(contains(html, "url(http"));
}

TEST(ReportCli, OnlyTheSectionsWhoseDataExistAndBadInputLeavesNothing) {
  testing::TempDir dir;
  const std::string sample = std::string(SHELLFRAG_SOURCE_DIR) + "/data/samples/synthetic-impact-px.txt";
  Result r = shellfrag("report --experiment " + q(sample) + " -o " + q(dir / "a") + " --bootstrap 10 --gof 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const JsonValue j = parse_json(testing::read_file(dir / "a" / "report.json"), "report.json");
  std::set<std::string> ids;
  for (const auto& s : j["sections"].array()) ids.insert(s.string());
  EXPECT_EQ(ids, (std::set<std::string>{"summary", "mass-distribution", "fits", "provenance"}));

  // Options out of range or naming nothing: one-line errors, no report.
  for (const std::string bad : {"--delta -3", "--delta nan", "--delta 0"}) {
    r = shellfrag("report --experiment " + q(sample) + " " + bad + " -o " + q(dir / "d"));
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_TRUE(contains(r.err, "--delta")) << r.err;
  }
  r = shellfrag("report --experiment " + q(sample) + " --overlays " + q(dir / "nowhere") + " -o " + q(dir / "d"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "--overlays " + (dir / "nowhere").string() + ": no such folder")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d"));
  r = shellfrag("report -o " + q(dir / "b"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "give at least one --experiment, --model, --numerics, --criticality or --match file"))
      << r.err;
  testing::write_file(dir / "empty.txt", "");
  r = shellfrag("report --experiment " + q(dir / "empty.txt") + " -o " + q(dir / "c"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(contains(r.err, "empty.txt")) << r.err;
  r = shellfrag("report --model " + q(sample) + " -o " + q(dir / "c"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "not an HDF5 run file")) << r.err;
  r = shellfrag("report --experiment " + q(dir / "missing.h5") + " -o " + q(dir / "c"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "b"));
  EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

// The energy figure draws the optional terms' stored energy for a scene that has them (here a
// plate impact with bending hinges and angular springs), and only for such a scene.
TEST(ReportCli, EnergyFigureDrawsTheOptionalTermsOfItsScene) {
  testing::TempDir dir;
  const std::string scene = std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/impact-plate-small.toml";
  const std::string small = " --set mesh.nodes=300 --set time.max_time=0.004 --threads 1 -o ";
  Result r = shellfrag("simulate " + q(scene) + small + q(dir / "plain.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = shellfrag("simulate " + q(scene) + " --set material.bending_rigidity=0.1 --set material.angular_stiffness=0.3" +
                small + q(dir / "terms.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::array<std::string, 3> titles{"bending hinges", "angular springs", "plate contact"};
  for (const std::string run : {"plain", "terms"}) {
    r = shellfrag("report --model " + q(dir / (run + ".h5")) + " -o " + q(dir / run) + " --bootstrap 10 --gof 0");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string html = testing::read_file(dir / run / "report.html");
    ASSERT_TRUE(contains(html, "Energies against relative volume change")) << run;
    EXPECT_TRUE(contains(html, "plate contact")) << run;  // both are plate scenes
    for (const std::string& title : {titles[0], titles[1]}) EXPECT_EQ(contains(html, title), run == "terms") << title;
    EXPECT_EQ(contains(html, "lost with broken springs (and hinges, corners)"), run == "terms");
  }
}

// The studies' JSON, written by the real commands on tiny inputs, become report sections with
// their figures; their files are checksummed in the provenance; a broken one is an error.
TEST(ReportCli, NumericsAndCriticalityStudiesBecomeSections) {
  testing::TempDir dir;
  const std::string scenes = std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/";
  ASSERT_EQ(shellfrag("numerics " + q(scenes + "impact-small.toml") + " -o " + q(dir / "num") +
                      " --set mesh.nodes=300 --set time.max_time=0.002 --set time.quiet_time=0.001"
                      " --levels 2 --seeds 2 --bisections 2 --stability-steps 200 -q")
                .exit_code,
            0);
  testing::write_file(dir / "s.toml", "[scene]\nfile = '" + scenes +
                                          "impact-small.toml'\n"
                                          "set = 'mesh.nodes=200; time.max_time=0.005; time.quiet_time=0.002'\n"
                                          "[control]\nparameter = 'energy'\nmin = 100.0\nmax = 3000.0\npoints = 6\n"
                                          "[seeds]\ncount = 2\n");
  ASSERT_EQ(shellfrag("sweep " + q(dir / "s.toml") + " -o " + q(dir / "sw") + " --jobs 2").exit_code, 0);
  ASSERT_EQ(shellfrag("criticality " + q(dir / "sw") + " --bootstrap 10 --no-plots").exit_code, 0);

  const auto numerics = dir / "num" / "numerics.json";
  const auto criticality = dir / "sw" / "criticality.json";
  const Result r =
      shellfrag("report --numerics " + q(numerics) + " --criticality " + q(criticality) + " -o " + q(dir / "rep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = testing::read_file(dir / "rep" / "report.html");
  const JsonValue j = parse_json(testing::read_file(dir / "rep" / "report.json"), "report.json");
  std::set<std::string> ids;
  for (const auto& s : j["sections"].array()) ids.insert(s.string());
  EXPECT_EQ(ids, (std::set<std::string>{"numerics", "criticality", "provenance"}));
  EXPECT_TRUE(contains(html, "<section id=\"numerics\">"));
  EXPECT_TRUE(contains(html, "<section id=\"criticality\">"));
  std::size_t svgs = 0;
  for (auto at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++svgs;
  EXPECT_GE(svgs, 2u) << "a work-precision plot and the criticality figures";
  EXPECT_TRUE(contains(testing::read_file(dir / "rep" / "report.json"), sha256_file(numerics)));
  EXPECT_TRUE(contains(testing::read_file(dir / "rep" / "report.json"), sha256_file(criticality)));

  testing::write_file(dir / "bad.json", "{\"scenes\": [");
  const Result bad = shellfrag("report --numerics " + q(dir / "bad.json") + " -o " + q(dir / "rep2"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(contains(bad.err, "bad.json: invalid JSON at byte")) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "rep2" / "report.html"));
}

// With criticality files of an impact and a pressure sweep, the report adds "Reproducing the
// paper": the paper's values beside those of the two studies (tiny sweeps of the real commands).
TEST(ReportCli, ImpactAndPressureStudiesAddThePaperTable) {
  testing::TempDir dir;
  const std::string scenes = std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/";
  for (const auto& [load, parameter, range] : {std::tuple{"impact", "energy", "min = 100.0\nmax = 3000.0"},
                                               std::tuple{"pressure", "pressure", "min = 500.0\nmax = 8000.0"}}) {
    const std::string name = load;
    testing::write_file(dir / (name + ".toml"),
                        "[scene]\nfile = '" + scenes + name +
                            "-small.toml'\n"
                            "set = 'mesh.nodes=200; time.max_time=0.005; time.quiet_time=0.002'\n"
                            "[control]\nparameter = '" +
                            parameter + "'\n" + range + "\npoints = 6\n[seeds]\ncount = 2\n");
    ASSERT_EQ(shellfrag("sweep " + q(dir / (name + ".toml")) + " -o " + q(dir / name) + " --jobs 2").exit_code, 0);
    ASSERT_EQ(shellfrag("criticality " + q(dir / name) + " --bootstrap 10 --no-plots").exit_code, 0);
  }
  const Result r = shellfrag("report --criticality " + q(dir / "pressure" / "criticality.json") + " --criticality " +
                             q(dir / "impact" / "criticality.json") + " -o " + q(dir / "rep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = testing::read_file(dir / "rep" / "report.html");
  EXPECT_TRUE(contains(html, "<section id=\"paper\">"));
  EXPECT_TRUE(contains(html, "<td>transition (pressure)</td><td>abrupt</td>"));
  const JsonValue j = parse_json(testing::read_file(dir / "rep" / "report.json"), "report.json");
  EXPECT_EQ(j["numbers"]["paper"]["rows"].array().size(), 11u);
  EXPECT_EQ(j["numbers"]["paper"]["rows"].array()[0]["paper"].number(), 0.66);
  EXPECT_TRUE(contains(j["numbers"]["paper"]["impact_file"].string(), "impact"));
}

}  // namespace
}  // namespace shellfrag
