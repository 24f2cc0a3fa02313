// End-to-end runs of `shellfrag numerics` on a tiny shell, and of `shellfrag simulate` runs
// that fail their checks (non-finite state, energy balance).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "shellfrag/core/json_value.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

std::string scene(const std::string& name) { return std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/" + name; }

bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

TEST(SimulateFailure, NonFiniteStateIsOneLineExitOneAndNoFile) {
  testing::TempDir dir;
  const Result r =
      shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(dir / "x.h5") +
                " --set time.dt=3e-5 --set time.allow_unstable_dt=true --set material.breaking_strain=1e300"
                " --set monitor.energy_tolerance=inf");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_EQ(r.err.rfind("shellfrag: error: step ", 0), 0u) << r.err;
  EXPECT_TRUE(contains(r.err, "position is not finite") || contains(r.err, "velocity is not finite")) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "a failed run wrote a file";
}

TEST(SimulateFailure, EnergyBalanceViolationIsOneLineExitOneAndNoFile) {
  testing::TempDir dir;
  const Result r = shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(dir / "x.h5") +
                             " --set time.dt=3e-5 --set time.allow_unstable_dt=true");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_TRUE(contains(r.err, "energy balance residual ")) << r.err;
  EXPECT_TRUE(contains(r.err, "monitor.energy_tolerance = 0.05")) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(NumericsCli, TinyStudyWritesTablesJsonAndPlot) {
  testing::TempDir dir;
  const auto out = dir / "num";
  const Result r = shellfrag("numerics " + q(scene("impact-small.toml")) + " -o " + q(out) +
                             " --set mesh.nodes=300 --set time.max_time=0.002 --set time.quiet_time=0.001"
                             " --levels 2 --seeds 2 --bisections 2 --stability-steps 200 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(contains(r.out, "convergence orders")) << r.out;
  EXPECT_TRUE(contains(r.out, "stability (breaking off")) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // -q
  const std::string ladder = testing::read_file(out / "ladder.csv");
  EXPECT_EQ(
      ladder.rfind("scene,integrator,level,dt,omega_dt,observable,status,error,noise_floor,wall_seconds,steps\n", 0),
      0u);
  EXPECT_TRUE(contains(ladder, "impact-small,gear,1,")) << ladder;
  EXPECT_TRUE(contains(testing::read_file(out / "stability.csv"), "impact-small,300,"));
  EXPECT_TRUE(contains(testing::read_file(out / "orders.csv"), "impact-small,verlet,position,"));
  const JsonValue doc = parse_json(testing::read_file(out / "numerics.json"), "numerics.json");
  EXPECT_EQ(doc["kind"].string(), "shellfrag numerics");
  EXPECT_TRUE(contains(doc["command"].string(), "shellfrag numerics"));
  const JsonValue& study = doc["scenes"].array().at(0)["study"];
  EXPECT_EQ(study["nodes"].number(), 300.0);
  EXPECT_EQ(study["ladder"].array().size(), 2u * 2u * 8u);  // integrators x levels x observables
  EXPECT_EQ(study["stability"].array().size(), 2u);
  EXPECT_GT(study["omega_max_gershgorin_bound"].number(), study["omega_max_power_iteration"].number());
  EXPECT_TRUE(contains(doc["scenes"].array().at(0)["resolved_scene"].string(), "nodes = 300"));
  const std::string svg = testing::read_file(out / "work_precision-impact-small.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_TRUE(contains(svg, "<svg")) << svg.substr(0, 200);
}

TEST(NumericsCli, BadInputIsRefusedAndNothingIsWritten) {
  testing::TempDir dir;
  const auto out = dir / "num";
  Result r = shellfrag("numerics " + q(scene("impact-small.toml")) + " -o " + q(out) + " --levels 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "levels 0 out of range [1, 12]")) << r.err;
  r = shellfrag("numerics " + q(dir / "missing.toml") + " -o " + q(out));
  EXPECT_EQ(r.exit_code, 1);
  r = shellfrag("numerics " + q(scene("impact-small.toml")) + " -o " + q(out) + " --set mesh.nodez=3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "did you mean 'mesh.nodes'")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Every scene of data/scenes/extreme/ is read by the real command line (a misspelt key there
// would exit 1), on a small mesh and a short run: one stability row per integrator each.
TEST(NumericsCli, EveryExtremeSceneIsReadAndRuns) {
  testing::TempDir dir;
  std::string files;
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scene("extreme"))) {
    if (entry.path().extension() != ".toml") continue;
    files += " " + q(entry.path());
    ++count;
  }
  ASSERT_GE(count, 8);
  const Result r = shellfrag("numerics" + files + " -o " + q(dir / "num") +
                             " --set mesh.nodes=300 --set time.max_time=0.0005 --stability-only --bisections 1"
                             " --stability-steps 20 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string table = testing::read_file(dir / "num" / "stability.csv");
  EXPECT_EQ(static_cast<int>(std::count(table.begin(), table.end(), '\n')), 1 + 2 * count) << table;
}

}  // namespace
}  // namespace shellfrag
