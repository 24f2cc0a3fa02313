#include "shellfrag/compare/ls_range.hpp"

#include <cmath>
#include <limits>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/whole_number.hpp"

namespace shellfrag {

std::pair<double, double> parse_ls_range(const std::string& text) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const auto colon = text.find(':');
  auto number = [&](const std::string& part) {
    if (part.empty()) return nan;
    const double v = parse_whole_number(part).value_or(nan);
    if (!std::isfinite(v) || v < 0) {
      throw UsageError("--ls-range '" + text + "': expected LO:HI with numbers >= 0 (either may be empty)");
    }
    return v;
  };
  if (colon == std::string::npos) throw UsageError("--ls-range '" + text + "': expected LO:HI");
  const double lo = number(text.substr(0, colon)), hi = number(text.substr(colon + 1));
  if (lo >= hi) throw UsageError("--ls-range '" + text + "': LO must be below HI");  // false when either is NaN
  return {lo, hi};
}

}  // namespace shellfrag
