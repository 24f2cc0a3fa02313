#include "shellfrag/sweep/criticality_options_check.hpp"

#include <optional>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/whole_number.hpp"

namespace shellfrag::sweep {

void resolve_criticality_options(CriticalityOptions& options) {
  const CriticalityOptions& o = options;
  if (o.bootstrap > 100000) throw UsageError("--bootstrap " + std::to_string(o.bootstrap) + ": at most 100000");
  if (!(o.critical.window > 0)) throw UsageError("--window " + shortest_decimal(o.critical.window) + ": must be > 0");
  if (!(o.bins_per_decade > 0) || o.bins_per_decade > 100) {
    throw UsageError("--bins-per-decade " + shortest_decimal(o.bins_per_decade) + ": allowed (0, 100]");
  }
  if (!(o.min_nodes >= 0)) throw UsageError("--min-nodes " + shortest_decimal(o.min_nodes) + ": must be >= 0");
  if (!(o.tau_max_u > 0)) throw UsageError("--tau-max-u " + shortest_decimal(o.tau_max_u) + ": must be > 0");
  const std::string& bracket = o.bracket_text;
  if (bracket.empty()) return;  // found from the data
  const auto colon = bracket.find(':');
  const auto lo = colon == std::string::npos ? std::nullopt : parse_whole_number(bracket.substr(0, colon));
  const auto hi = colon == std::string::npos ? std::nullopt : parse_whole_number(bracket.substr(colon + 1));
  if (!lo || !hi) throw UsageError("--bracket " + bracket + ": expected LO:HI, two numbers (e.g. 400:600)");
  options.critical.bracket_low = *lo;
  options.critical.bracket_high = *hi;
  if (!(*lo < *hi)) throw UsageError("--bracket " + bracket + ": LO must be below HI");
}

}  // namespace shellfrag::sweep
