// The numerics section from a numerics.json (as `shellfrag numerics` writes it): the plot,
// the orders and the stability table in the HTML, every shown number in write_numbers.
#include "shellfrag/report/numerics_section.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/sim/numerics_record.hpp"
#include "support/error_message.hpp"

namespace shellfrag::report {
namespace {

// Two integrators, two levels, one observable each, plus a fracture point with a noise floor.
const char* kDocument = R"({
  "kind": "shellfrag numerics", "command": "shellfrag numerics a<b>.toml", "written_by": "test",
  "scenes": [{"file": "a.toml", "resolved_scene": "", "study": {
    "scene": "tiny<scene>", "nodes": 300, "springs": 894,
    "omega_max_power_iteration": 43500.5, "omega_max_gershgorin_bound": 61234.5,
    "breathing_omega": 1240, "dt0": 4.137e-05, "position_time": 0.0002896, "first_break_time": null,
    "reference_dt": 1e-7, "fracture_reference_dt": 1e-6, "reference_position_error": 4e-8,
    "ladder": [
      {"integrator": "verlet", "level": 0, "dt": 4e-5, "omega_dt": 1.8, "observable": "position",
       "status": "completed", "error": 4.31e-4, "noise_floor": null, "wall_seconds": 1.4e-4, "steps": 7},
      {"integrator": "verlet", "level": 1, "dt": 2e-5, "omega_dt": 0.9, "observable": "position",
       "status": "completed", "error": 1.08e-4, "noise_floor": null, "wall_seconds": 2.1e-4, "steps": 14},
      {"integrator": "gear", "level": 0, "dt": 4e-5, "omega_dt": 1.8, "observable": "position",
       "status": "non_finite", "error": null, "noise_floor": null, "wall_seconds": 1e-5, "steps": 3},
      {"integrator": "gear", "level": 1, "dt": 2e-5, "omega_dt": 0.9, "observable": "position",
       "status": "completed", "error": 5.44e-5, "noise_floor": null, "wall_seconds": 2.3e-4, "steps": 14},
      {"integrator": "gear", "level": 1, "dt": 2e-5, "omega_dt": 0.9, "observable": "broken_curve",
       "status": "completed", "error": 0.0136, "noise_floor": 0.00368, "wall_seconds": 0.07, "steps": 900}
    ],
    "orders": [{"integrator": "verlet", "observable": "position", "order": 2.0065, "points": 2}],
    "reference_spread": [{"observable": "fragments", "mean": 1527.5, "sd": 17.25}],
    "stability": [
      {"integrator": "verlet", "theory_omega_dt": 2, "accepted_dt": 4.1e-5, "auto_dt": 2e-5, "stable_dt": 4.5e-5,
       "blowup_dt": 4.6e-5, "blowup_omega_dt": 1.9787, "blowup_gershgorin_omega_dt": 2.81, "blowup_reason": "x",
       "auto_status": "completed", "auto_energy_error": 0.00174, "auto_broken_fraction": 0.927,
       "auto_fragments": 1574, "auto_wall_seconds": 0.1, "auto_steps": 700}
    ]}}]
})";

TEST(NumericsSection, BuildsPlotOrdersAndStabilityTableFromTheJson) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)";
  const ReportSection section = numerics_section(sim::read_numerics_record(parse_json(kDocument, "n.json"), "n.json"));
  EXPECT_EQ(section.id, "numerics");
  EXPECT_FALSE(section.title.empty());
  const std::string& html = section.html;
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("tiny&lt;scene&gt;"), std::string::npos);  // escaped
  EXPECT_EQ(html.find("tiny<scene>"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&gt;.toml"), std::string::npos);
  EXPECT_NE(html.find("Measured convergence orders"), std::string::npos);
  EXPECT_NE(html.find("<td>2.01</td>"), std::string::npos) << html;   // the order, 3 digits
  EXPECT_NE(html.find("<td>1.979</td>"), std::string::npos) << html;  // blow-up omega dt
  EXPECT_NE(html.find("4.35e+04"), std::string::npos) << html;        // omega_max
  std::ostringstream numbers;
  JsonWriter writer(numbers);
  section.write_numbers(writer);
  ASSERT_TRUE(writer.complete());
  const JsonValue written = parse_json(numbers.str(), "write_numbers");
  const JsonValue& s = written["scenes"].array().at(0);
  EXPECT_EQ(s["orders"].array().at(0)["order"].number(), 2.0065);
  EXPECT_EQ(s["stability"].array().at(0)["blowup_omega_dt"].number(), 1.9787);
  EXPECT_EQ(s["reference_spread"].array().at(0)["sd"].number(), 17.25);
  EXPECT_EQ(s["omega_max_power_iteration"].number(), 43500.5);
}

TEST(NumericsSection, FigureHasOneCurvePerIntegratorAndObservableAndTheNoiseFloor) {
  const auto fig =
      work_precision_figure(sim::read_numerics_record(parse_json(kDocument, "n.json"), "n.json").scenes.at(0).study);
  ASSERT_TRUE(fig.has_value());
  // verlet position (2 points), gear position (1 completed point), gear broken_curve, its floor.
  ASSERT_EQ(fig->data.size(), 4u);
  EXPECT_EQ(fig->data[0].columns[0].size(), 1u);  // gear first (sorted), the failed level left out
  EXPECT_NE(fig->script.find("set logscale xy"), std::string::npos);
  EXPECT_NE(fig->script.find("seed spread"), std::string::npos);
  EXPECT_EQ(fig->data.back().columns[1].front(), 0.00368);
}

TEST(NumericsSection, RefusesOtherDocumentsAndHasNoFigureWithoutALadder) {
  EXPECT_THROW((void)sim::read_numerics_record(parse_json(R"({"kind": "fit"})", "x.json"), "x.json"), InputError);
  sim::WorkPrecisionStudy stability_only;
  stability_only.scene_name = "s";
  EXPECT_FALSE(work_precision_figure(stability_only).has_value());
}

// numerics.json written from a record reads back as that record: the section is the same.
TEST(NumericsSection, TheRecordWrittenAndReadBackIsTheSame) {
  const sim::NumericsRecord first = sim::read_numerics_record(parse_json(kDocument, "n.json"), "n.json");
  const std::string text = sim::numerics_json(first);
  const sim::NumericsRecord second = sim::read_numerics_record(parse_json(text, "again.json"), "again.json");
  EXPECT_EQ(sim::numerics_json(second), text);
  EXPECT_EQ(sim::numerics_ladder_csv(second), sim::numerics_ladder_csv(first));
  EXPECT_EQ(sim::numerics_stability_csv(second), sim::numerics_stability_csv(first));
  const auto a = work_precision_figure(first.scenes.at(0).study), b = work_precision_figure(second.scenes.at(0).study);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->script, b->script);
  ASSERT_EQ(a->data.size(), b->data.size());
  for (std::size_t k = 0; k < a->data.size(); ++k) EXPECT_EQ(a->data[k].columns, b->data[k].columns);
  // One row per ladder point, order and stability row, after the header.
  const std::string ladder = sim::numerics_ladder_csv(first);
  EXPECT_EQ(std::count(ladder.begin(), ladder.end(), '\n'), 1 + 5);
  EXPECT_NE(ladder.find("tiny<scene>,gear,1,2e-05,0.9,broken_curve,completed,0.0136,0.00368,0.07,900\n"),
            std::string::npos)
      << ladder;
  const std::string message = testing::error_message_of<InputError>([&] {
    std::string broken = kDocument;
    broken.replace(broken.find("\"omega_dt\": 1.8"), 15, "\"omega_dt\": \"x\"");
    (void)sim::read_numerics_record(parse_json(broken, "broken.json"), "broken.json");
  });
  EXPECT_NE(message.find("broken.json: "), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag::report
