// End-to-end runs of `shellfrag simulate` on the small bundled scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/io/h5.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

std::string scene(const std::string& name) { return std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/" + name; }

void check_run_file(const std::filesystem::path& path, const std::string& kind) {
  const h5::File file = h5::File::open_read(path);
  EXPECT_EQ(file.open_group("h5md").int64_attribute_values("version"), (std::vector<std::int64_t>{1, 1}));
  EXPECT_TRUE(file.has("h5md/creator"));
  const auto mass = file.read_doubles("particles/shell/mass");
  EXPECT_EQ(mass.size(), 2000u);
  EXPECT_EQ(file.shape("particles/shell/initial_position"), (std::vector<std::uint64_t>{2000, 3}));
  EXPECT_EQ(file.shape("connectivity/springs"), (std::vector<std::uint64_t>{5994, 2}));
  EXPECT_EQ(file.shape("connectivity/triangles"), (std::vector<std::uint64_t>{3996, 3}));
  EXPECT_FALSE(file.has("particles/shell/position"));  // no snapshots asked for
  for (const char* name : {"kinetic_energy", "elastic_energy", "pressure_work", "dissipated_energy",
                           "broken_spring_energy", "energy_residual", "volume", "relative_volume_change",
                           "intact_springs", "largest_fragment_mass", "max_intact_strain"}) {
    EXPECT_TRUE(file.has(std::string("observables/") + name + "/value")) << name;
  }
  const auto parameters = file.open_group("parameters");
  EXPECT_TRUE(contains(*parameters.string_attribute("scene"), "kind = '" + kind + "'"));
  EXPECT_EQ(parameters.number_attribute("seed"), 2005.0);
  EXPECT_GT(*parameters.open_group("stability").number_attribute("omega_max_power_iteration"), 0.0);
  const auto run = file.open_group("run");
  EXPECT_GT(*run.number_attribute("steps"), 100.0);
  EXPECT_GT(*run.number_attribute("steps_per_second"), 0.0);
  EXPECT_TRUE(run.string_attribute("stop_reason").has_value());
  EXPECT_GT(*run.number_attribute("stepping_time_s"), 0.0);
  EXPECT_LE(*run.number_attribute("stepping_time_s"), *run.number_attribute("wall_time_s"));
  EXPECT_FALSE(run.number_attribute("gas_escaped_time").has_value());  // open_shell venting only
  EXPECT_GT(*run.number_attribute("damping_gamma"), 0.0);
  EXPECT_NEAR(*run.number_attribute("damping_rate"),
              2.0 * *run.number_attribute("damping_ratio") * *run.number_attribute("breathing_omega"),
              1e-9 * *run.number_attribute("damping_rate"));
  const auto breaks = file.read_int64("breaks/spring");
  EXPECT_GT(breaks.size(), 1000u);
  // The fragment-mass sample, read by compare's reader: kg, sums to M_tot.
  const SampleFile sample = read_mass_sample(path.string());
  EXPECT_EQ(sample.sample.unit, "kg");
  const double sum = std::accumulate(sample.sample.masses.begin(), sample.sample.masses.end(), 0.0);
  const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
  EXPECT_NEAR(sum, total, 1e-12);
  EXPECT_NEAR(sample.sample.total_mass, total, 1e-12);
  EXPECT_DOUBLE_EQ(sample.sample.resolution_limit, *std::min_element(mass.begin(), mass.end()));
  EXPECT_GT(sample.sample.masses.size(), 20u);
}

// On a terminal (script(1) gives it one) a run longer than a second shows how far it is
// towards max_time, the simulated time and the springs broken, on one line that is cleared
// before the results; the same run in a pipe writes nothing on stderr (the test above).
TEST(SimulateCli, ShowsProgressOnATerminal) {
  testing::TempDir dir;
  const std::string command = "'" + std::string(SHELLFRAG_EXE) + "' simulate " + q(scene("impact-paper.toml")) +
                              " --set mesh.nodes=6000 --set load.energy=1750 --threads 1 -o " + q(dir / "run.h5");
  const Result terminal = testing::run_command("script -qec \"" + command + "\" /dev/null");
  ASSERT_EQ(terminal.exit_code, 0) << terminal.out << terminal.err;
  EXPECT_TRUE(contains(terminal.out, "\rsimulate: stepping to max_time ")) << terminal.out;
  EXPECT_TRUE(contains(terminal.out, " broken")) << terminal.out;
  EXPECT_TRUE(contains(terminal.out, "\r\033[Kwrote ")) << terminal.out;  // the line cleared, then the results
  EXPECT_TRUE(std::filesystem::exists(dir / "run.h5"));
}

TEST(SimulateCli, SmallImpactSceneEndToEnd) {
  testing::TempDir dir;
  const auto out = dir / "impact.h5";
  const Result r = shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "fragments: ")) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress line when stderr is not a terminal
  check_run_file(out, "impact");
  const std::string xdmf = testing::read_file(dir / "impact.xdmf");
  EXPECT_TRUE(contains(xdmf, "impact.h5:/connectivity/triangle_fragment")) << xdmf;
}

// The mean rest height z / R of the first twentieth of the springs to break.
double first_breaks_height(const std::filesystem::path& run) {
  const h5::File file = h5::File::open_read(run);
  const auto x0 = file.read_doubles("particles/shell/initial_position");
  const auto springs = file.read_int64("connectivity/springs");
  const auto broken = file.read_int64("breaks/spring");  // in the order they broke
  const std::size_t first = broken.size() / 20;
  double sum = 0.0;
  for (std::size_t b = 0; b < first; ++b) {
    const auto s = static_cast<std::size_t>(broken[b]);
    sum += 0.5 * (x0[3 * static_cast<std::size_t>(springs[2 * s]) + 2] +
                  x0[3 * static_cast<std::size_t>(springs[2 * s + 1]) + 2]);
  }
  return first > 0 ? sum / static_cast<double>(first) : std::nan("");
}

// The shell dropped on a plate: a complete run file with the plate's energy among the
// observables, and the load is local: the first springs break where the shell lands
// (z = -0.89 R on average here), where the radial impact breaks them all over the shell.
TEST(SimulateCli, PlateSceneEndToEndBreaksWhereTheShellLands) {
  testing::TempDir dir;
  const auto out = dir / "plate.h5";
  const Result r = shellfrag("simulate " + q(scene("impact-plate-small.toml")) + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_run_file(out, "impact");
  const h5::File file = h5::File::open_read(out);
  EXPECT_TRUE(file.has("observables/plate_energy/value"));
  EXPECT_TRUE(contains(*file.open_group("parameters").string_attribute("scene"), "impact = 'plate'"));
  EXPECT_LT(first_breaks_height(out), -0.7);

  const auto radial = dir / "radial.h5";
  ASSERT_EQ(shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(radial)).exit_code, 0);
  EXPECT_FALSE(h5::File::open_read(radial).has("observables/plate_energy"));  // no plate, no dataset
  EXPECT_LT(std::abs(first_breaks_height(radial)), 0.3);
}

TEST(SimulateCli, SmallPressureSceneEndToEndWithSetAndSeed) {
  testing::TempDir dir;
  const auto out = dir / "p.h5";
  const Result r = shellfrag("simulate " + q(scene("pressure-small.toml")) + " -o " + q(out) +
                             " --set time.max_time=0.006 --seed 2005 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_run_file(out, "pressure");
  const h5::File file = h5::File::open_read(out);
  EXPECT_TRUE(contains(*file.open_group("parameters").string_attribute("scene"), "max_time = 0.006"));
}

// load.venting = "open_shell": the run file says when the gas left the opened shell.
TEST(SimulateCli, AnOpenShellRunStoresWhenTheGasLeft) {
  testing::TempDir dir;
  const auto out = dir / "p.h5";
  const Result r = shellfrag("simulate " + q(scene("pressure-small.toml")) + " -o " + q(out) +
                             " --set load.venting=open_shell --set time.max_time=0.006");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File file = h5::File::open_read(out);
  EXPECT_TRUE(contains(*file.open_group("parameters").string_attribute("scene"), "venting = 'open_shell'"));
  const auto escaped = file.open_group("run").number_attribute("gas_escaped_time");
  ASSERT_TRUE(escaped.has_value());
  EXPECT_GT(*escaped, 0.0);
  const auto break_times = file.read_doubles("breaks/time");
  ASSERT_FALSE(break_times.empty());
  EXPECT_GE(*escaped, break_times.front());  // the shell comes apart at a break
}

TEST(SimulateCli, PositionSnapshotsOnlyWhenAsked) {
  testing::TempDir dir;
  const auto out = dir / "s.h5";
  const Result r = shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(out) +
                             " --set time.max_time=0.001 --set output.snapshot_every=200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const h5::File file = h5::File::open_read(out);
  const auto steps = file.read_int64("particles/shell/position/step");
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps.front(), 0);
  EXPECT_EQ(steps[1], 200);
  EXPECT_EQ(file.shape("particles/shell/position/value"), (std::vector<std::uint64_t>{steps.size(), 2000, 3}));
}

TEST(SimulateCli, BadInputIsRefusedAndNothingIsWritten) {
  testing::TempDir dir;
  const auto out = dir / "x.h5";
  Result r = shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(out) + " --set time.dt=1e-3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "exceeds the stable limit")) << r.err;
  r = shellfrag("simulate " + q(scene("impact-small.toml")) + " -o " + q(out) + " --set mesh.nodez=5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "did you mean 'mesh.nodes'")) << r.err;
  r = shellfrag("simulate " + q(dir / "missing.toml") + " -o " + q(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "something was written";
}

// The paper's phase diagram on the paper scenes' model (README, "Reproducing the paper"), at
// N = 600 with one seed so that it stays cheap: impact continuous (a damage branch, Mmax/Mtot
// between 0.3 and 0.9, and no drop of more than 0.5 between energies 100 J apart), where the
// former default, a 0.1 kg/s dashpot per spring and no angular springs, jumps from whole to
// shattered between two energies 30 J apart; pressure abrupt (whole at 1600 Pa, under half at
// 1700 Pa; with lambda = 0.1 here 1.0 and 0.25).
double largest_fraction(const std::string& scene_file, const std::string& sets, const std::filesystem::path& out) {
  const Result r = shellfrag("simulate " + q(scene(scene_file)) + " -o " + q(out) +
                             " --set mesh.nodes=600 --set time.dt=auto " + sets);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const SampleFile sample = read_mass_sample(out.string());
  return *std::max_element(sample.sample.masses.begin(), sample.sample.masses.end()) / sample.sample.total_mass;
}

double largest_drop(const std::vector<double>& fractions) {
  double drop = 0.0;
  for (std::size_t k = 0; k + 1 < fractions.size(); ++k) drop = std::max(drop, fractions[k] - fractions[k + 1]);
  return drop;
}

TEST(SimulateCli, PaperScenesShowContinuousImpactAndAbruptPressure) {
  testing::TempDir dir;
  std::vector<double> impact;
  int damaged = 0;
  for (int e = 1000; e <= 1700; e += 100) {
    impact.push_back(largest_fraction("impact-paper.toml", "--set load.energy=" + std::to_string(e), dir / "i.h5"));
    if (impact.back() > 0.3 && impact.back() < 0.9) ++damaged;
  }
  EXPECT_GE(damaged, 2);
  EXPECT_LT(largest_drop(impact), 0.5);
  EXPECT_LT(impact.back(), 0.3);  // broken up at the end of the range
  std::vector<double> former;
  for (int e = 500; e <= 680; e += 30) {
    former.push_back(largest_fraction(
        "impact-paper.toml",
        "--set material.angular_stiffness=0 --set damping.kind=spring --set damping.gamma=0.1 --set load.energy=" +
            std::to_string(e),
        dir / "s.h5"));
  }
  EXPECT_GT(largest_drop(former), 0.5);
  EXPECT_DOUBLE_EQ(largest_fraction("pressure-paper.toml", "--set load.pressure=1600", dir / "p.h5"), 1.0);
  EXPECT_LT(largest_fraction("pressure-paper.toml", "--set load.pressure=1700", dir / "p.h5"), 0.5);
}

}  // namespace
}  // namespace shellfrag
