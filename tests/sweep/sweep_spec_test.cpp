// The sweep spec and its task list: grids, validation, names, shards.
#include "shellfrag/sweep/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <set>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/sweep/sweep_task.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"
#include "sweep/sweep_support.hpp"

namespace shellfrag::sweep {
namespace {

using testing::TempDir;
using testing::write_file;

SweepSpec spec_from(const std::string& toml, const TempDir& dir) {
  write_file(dir / "s.toml", toml);
  return read_sweep_spec(dir / "s.toml");
}

std::string error_of(const std::string& toml) {
  TempDir dir;
  return testing::error_message_of<Error>([&] { plan_tasks(spec_from(toml, dir)); });
}

TEST(SweepSpec, LinearLogAndRefinedGrids) {
  ControlGrid g;
  g.min = 100, g.max = 500, g.points = 5;
  EXPECT_EQ(control_values(g), (std::vector<double>{100, 200, 300, 400, 500}));
  g.spacing = Spacing::log;
  g.min = 1, g.max = 1000, g.points = 4;
  const auto v = control_values(g);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[1], 10.0);
  EXPECT_DOUBLE_EQ(v[2], 100.0);
  EXPECT_EQ(v[3], 1000.0);
  // Refinement adds 5 values in [50, 150]; 100 is already there and is merged.
  g.spacing = Spacing::linear;
  g.min = 0, g.max = 200, g.points = 3;
  g.refine_center = 100, g.refine_half_width = 50, g.refine_points = 5;
  EXPECT_EQ(control_values(g), (std::vector<double>{0, 50, 75, 100, 125, 150, 200}));
  // Values a program adds join the grid in order, a duplicate merged.
  g.added = {60, 200, 10};
  EXPECT_EQ(control_values(g), (std::vector<double>{0, 10, 50, 60, 75, 100, 125, 150, 200}));
}

TEST(SweepSpec, TasksAreNamedFromParameterAndSeedAndResolveLikeSimulate) {
  TempDir dir;
  const auto tasks = plan_tasks(spec_from(testing::tiny_sweep_toml(), dir));
  ASSERT_EQ(tasks.size(), 8u);
  EXPECT_EQ(tasks[0].name, "energy-200_seed-1.h5");
  EXPECT_EQ(tasks[1].name, "energy-200_seed-2.h5");
  EXPECT_EQ(tasks[7].name, "energy-2000_seed-2.h5");
  std::set<std::string> names;
  for (const auto& t : tasks) names.insert(t.name);
  EXPECT_EQ(names.size(), tasks.size());
  EXPECT_EQ(tasks[2].scene.energy, 800.0);
  EXPECT_EQ(tasks[2].scene.nodes, 150);
  EXPECT_EQ(tasks[3].scene.seed, 2u);
  EXPECT_NE(tasks[3].resolved_scene.find("energy = 800.0"), std::string::npos) << tasks[3].resolved_scene;
  EXPECT_NE(tasks[3].resolved_scene.find("seed = 2"), std::string::npos);
  EXPECT_EQ(task_file_name(ControlParameter::pressure, 1462.5, 7), "pressure-1462.5_seed-7.h5");
}

TEST(SweepSpec, ShardsPartitionTheTasks) {
  TempDir dir;
  const auto tasks = plan_tasks(spec_from(testing::tiny_sweep_toml("", 5, 3), dir));
  std::vector<int> owners(tasks.size(), 0);
  for (std::int64_t i = 1; i <= 4; ++i) {
    for (const auto& t : tasks) owners[t.index] += in_shard(t, Shard{i, 4});
  }
  for (int o : owners) EXPECT_EQ(o, 1);
  EXPECT_EQ(parse_shard("3/8").index, 3);
  EXPECT_EQ(parse_shard("3/8").count, 8);
  for (const char* bad : {"0/4", "5/4", "1", "a/b", "1/0", "2/4x", "-1/4"}) {
    EXPECT_THROW(parse_shard(bad), UsageError) << bad;
  }
}

TEST(SweepSpec, BadSpecsNameKeyAndRange) {
  const std::string scene =
      "[scene]\nfile = '" + std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/impact-small.toml'\n";
  EXPECT_NE(error_of(scene + "[control]\nparameter = 'energy'\nmin = 1.0\nmax = 2.0\npoitns = 3\n")
                .find("did you mean 'control.points'"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nmin = 5.0\nmax = 2.0\n").find("control.max"), std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nspacing = 'log'\nmin = 0.0\nmax = 2.0\n").find("control.min"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nparameter = 'pressure'\nmin = 1.0\nmax = 2.0\n").find("load.kind = 'impact'"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nmin = 1.0\nmax = 2.0\n[seeds]\ncount = 0\n").find("seeds.count"),
            std::string::npos);
  EXPECT_NE(error_of("[control]\nmin = 1.0\nmax = 2.0\n").find("scene.file"), std::string::npos);
  EXPECT_NE(error_of(scene + "set = 'mesh.nodes'\n[control]\nmin = 1.0\nmax = 2.0\n").find("KEY=VALUE"),
            std::string::npos);
  // The sweep sets the control value and the seed; a scene.set of either, however spaced, is refused.
  EXPECT_NE(error_of(scene + "set = 'mesh.nodes=150;  load.energy \t= 5'\n[control]\nmin = 1.0\nmax = 2.0\n")
                .find("scene.set: 'load.energy \t= 5' sets what the sweep sets for every task"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "set = ' seed =3 '\n[control]\nmin = 1.0\nmax = 2.0\n").find("use seeds.first"),
            std::string::npos);
  EXPECT_EQ(error_of(scene + "set = 'seedling=3'\n[control]\nmin = 1.0\nmax = 2.0\n").find("use seeds.first"),
            std::string::npos);
  // An override out of range is caught by the scene's own validation.
  EXPECT_NE(error_of(scene + "set = 'mesh.nodes=3'\n[control]\nmin = 1.0\nmax = 2.0\n").find("mesh.nodes"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nmin = 1.0\nmax = 2.0\n[refine]\ncenter = 1.5\n").find("refine.half_width"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nmin = 1.0\nmax = 2.0\n[run]\nthreads = 'many'\n").find("run.threads"),
            std::string::npos);
  EXPECT_NE(error_of(scene + "[control]\nmin = 1.0\nmax = 2.0\n[run]\nthreads = 0\n").find("run.threads"),
            std::string::npos);
}

}  // namespace
}  // namespace shellfrag::sweep
