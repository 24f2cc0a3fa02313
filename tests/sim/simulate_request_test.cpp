#include "shellfrag/sim/simulate_request.hpp"

#include <gtest/gtest.h>

#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::sim {
namespace {

SimulateRequest impact_request(const testing::TempDir& dir) {
  testing::write_file(dir / "impact.toml", "[load]\nkind = \"impact\"\nenergy = 100.0\n");
  SimulateRequest r;
  r.scene_file = (dir / "impact.toml").string();
  r.command = "shellfrag simulate impact.toml";
  return r;
}

TEST(SimulateRequest, ResolvesTheSceneTheRunFileAndWhatItRecords) {
  testing::TempDir dir;
  SimulateRequest r = impact_request(dir);
  r.seed = 5;
  r.threads = 2;
  r.set = {"load.energy=50"};
  const PreparedRun run = prepare_run(r);
  EXPECT_EQ(run.output, "impact.h5");  // the scene's name, in the current folder
  EXPECT_EQ(run.scene.seed, 5u);
  EXPECT_EQ(run.scene.threads, 2);
  EXPECT_EQ(run.info.scene_file, r.scene_file);
  EXPECT_EQ(run.info.command, r.command);
  EXPECT_EQ(run.info.seed, 5u);
  EXPECT_EQ(run.info.threads, 2);
  EXPECT_NE(run.info.resolved_scene.find("energy = 50"), std::string::npos) << run.info.resolved_scene;
}

TEST(SimulateRequest, RefusesBadOptionsBeforeRunning) {
  testing::TempDir dir;
  SimulateRequest r = impact_request(dir);
  r.threads = 0;
  const std::string message = testing::error_message_of<UsageError>([&] { prepare_run(r); });
  EXPECT_EQ(message, "--threads 0: must be in [1, 1024]");
  r = impact_request(dir);
  r.output = (dir / "run.txt").string();
  EXPECT_THROW(prepare_run(r), UsageError);
  r.output = (dir / "impact.toml").string();  // would overwrite the scene
  EXPECT_THROW(prepare_run(r), UsageError);
  r = impact_request(dir);
  r.seed = -1;
  EXPECT_THROW(prepare_run(r), Error);  // the scene names the range
}

}  // namespace
}  // namespace shellfrag::sim
