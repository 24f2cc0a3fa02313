#include "shellfrag/report/report_request_check.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/whole_number.hpp"

namespace shellfrag::report {

void check_report_request(const ReportRequest& request, const std::string& output_dir) {
  if (request.experiments.empty() && request.models.empty() && request.numerics.empty() &&
      request.criticality.empty() && request.matches.empty()) {
    throw UsageError("report: give at least one --experiment, --model, --numerics, --criticality or --match file");
  }
  require_output_folder(output_dir);
  // The rescaled plot's exponent: finite and in (0, 5] (the paper's delta is about 1.6).
  if (!(std::isfinite(request.delta) && request.delta > 0 && request.delta <= 5)) {
    throw UsageError("--delta " + shortest_decimal(request.delta) + ": out of range, allowed (0, 5]");
  }
  for (const auto& dir : request.overlays) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw InputError("--overlays " + dir + ": no such folder");
  }
}

Stage parse_stage(const std::string& text) {
  const auto eq = text.find('=');
  const std::optional<double> seconds =
      eq == std::string::npos || eq == 0 ? std::nullopt : parse_whole_number(text.substr(eq + 1));
  if (!seconds || !(*seconds >= 0)) {
    throw UsageError("--stage '" + text + "': expected NAME=SECONDS with SECONDS >= 0");
  }
  return {text.substr(0, eq), *seconds, "given on the command line (--stage)"};
}

}  // namespace shellfrag::report
