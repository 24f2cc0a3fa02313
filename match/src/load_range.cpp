#include "shellfrag/match/load_range.hpp"

#include <cmath>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/whole_number.hpp"

namespace shellfrag::match {

std::pair<double, double> parse_load_range(const std::string& text) {
  const auto colon = text.find(':');
  const auto bad = [&] { return UsageError("--range '" + text + "': expected LO:HI with 0 < LO < HI"); };
  if (colon == std::string::npos) throw bad();
  double v[2] = {0, 0};
  const std::string parts[2] = {text.substr(0, colon), text.substr(colon + 1)};
  for (int i = 0; i < 2; ++i) {
    v[i] = parse_whole_number(parts[i]).value_or(NAN);  // an empty part does not parse
    if (!std::isfinite(v[i])) throw bad();
  }
  if (!(v[0] > 0 && v[1] > v[0])) throw bad();
  return {v[0], v[1]};
}

}  // namespace shellfrag::match
