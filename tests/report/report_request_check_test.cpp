#include "shellfrag/report/report_request_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::report {
namespace {

std::string error_of(const ReportRequest& request, const std::string& output) {
  return testing::error_message_of<Error>([&] { check_report_request(request, output); });
}

TEST(ReportRequestCheck, NeedsAnInputAnExistingOverlayFolderAndADeltaInRange) {
  testing::TempDir dir;
  const std::string out = (dir / "report").string();
  ReportRequest request;
  EXPECT_EQ(error_of(request, out),
            "report: give at least one --experiment, --model, --numerics, --criticality or --match file");
  request.models = {"run.h5"};
  EXPECT_EQ(error_of(request, out), "(no error)");  // the files are read later
  request.delta = 5.5;
  EXPECT_EQ(error_of(request, out), "--delta 5.5: out of range, allowed (0, 5]");
  request.delta = NAN;
  EXPECT_EQ(error_of(request, out), "--delta nan: out of range, allowed (0, 5]");
  request.delta = 1.6;
  request.overlays = {(dir / "none").string()};
  EXPECT_EQ(error_of(request, out), "--overlays " + request.overlays[0] + ": no such folder");
  request.overlays = {dir.path().string()};
  EXPECT_EQ(error_of(request, out), "(no error)");
}

TEST(ReportRequestCheck, StagesAreNameEqualsSeconds) {
  const Stage s = parse_stage("scan=1.25");
  EXPECT_EQ(s.name, "scan");
  EXPECT_EQ(s.seconds, 1.25);
  EXPECT_EQ(s.note, "given on the command line (--stage)");
  EXPECT_THROW(parse_stage("a=b=0"), UsageError);  // the first '=' splits: "b=0" is no number
}

TEST(ReportRequestCheck, BadStagesAreUsageErrors) {
  for (const std::string bad : {"scan", "=1", "scan=", "scan=-1", "scan=nan", "scan=1s", "scan=1e999"}) {
    EXPECT_EQ(testing::error_message_of<UsageError>([&] { parse_stage(bad); }),
              "--stage '" + bad + "': expected NAME=SECONDS with SECONDS >= 0");
  }
}

}  // namespace
}  // namespace shellfrag::report
