#pragma once
// A small experiment and two model runs made with the real build/shellfrag, and the report
// of them, for the report's end-to-end tests: two runs of 600 nodes at 650 J and 900 J
// (about 200 and 350 fragments), the first rendered at 150 dpi and scanned with overlays, and
// a match of that scan against the scene (5 loads, 2 seeds each, one refinement).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::testing {

struct ReportInputs {
  std::filesystem::path experiment, model_a, model_b, overlays, match;
};

inline ReportInputs make_report_inputs(const TempDir& dir) {
  const std::string scene = std::string(SHELLFRAG_SOURCE_DIR) + "/data/scenes/impact-small.toml";
  ReportInputs in{dir / "exp.h5", dir / "run-650.h5", dir / "run-900.h5", dir / "qc", dir / "match" / "match.json"};
  for (const auto& [path, energy] : {std::pair{in.model_a, 650}, std::pair{in.model_b, 900}}) {
    const Result r = shellfrag("simulate " + q(scene) + " -o " + q(path) +
                               " --set mesh.nodes=600 --set load.energy=" + std::to_string(energy));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  Result r = shellfrag("render-scan " + q(in.model_a) + " -o " + q(dir / "egg.png") +
                       " --dpi 150 --page fit --noise 1 --dust-specks 10");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = shellfrag("scan " + q(dir / "egg.png") + " --dust 20 -o " + q(in.experiment) + " --overlay " + q(in.overlays));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = shellfrag("match " + q(in.experiment) + " " + q(scene) + " -o " + q(in.match.parent_path()) +
                " --set mesh.nodes=600 --range 300:3000 --points 5 --refine 1 --seeds 2");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  return in;
}

// The report command on them, quick resampling settings.
inline std::string report_args(const ReportInputs& in, const std::filesystem::path& out) {
  return "report --experiment " + q(in.experiment) + " --model " + q(in.model_a) + " " + q(in.model_b) + " --match " +
         q(in.match) + " --overlays " + q(in.overlays) + " -o " + q(out) + " --bootstrap 20 --gof 10 --permutations 99";
}

}  // namespace shellfrag::testing
