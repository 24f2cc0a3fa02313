#pragma once
// CLI11 checks for real-valued options that also refuse nan and inf (CLI::PositiveNumber and
// CLI::Range let nan through: every comparison with it is false).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/whole_number.hpp"

namespace shellfrag::app {

// A finite number in [lo, hi] ((lo, hi] when lo_open; hi = the largest double: no upper bound).
inline CLI::Validator finite_in(double lo, double hi, bool lo_open = false) {
  const bool unbounded = hi == std::numeric_limits<double>::max();
  const std::string range =
      unbounded ? std::string(lo_open ? "> " : ">= ") + shortest_decimal(lo)
                : std::string(lo_open ? "in (" : "in [") + shortest_decimal(lo) + ", " + shortest_decimal(hi) + "]";
  return CLI::Validator(
      [lo, hi, lo_open, range](std::string& text) -> std::string {
        const std::optional<double> parsed = parse_whole_number(text);
        const double x = parsed.value_or(NAN);
        if (!std::isfinite(x) || x < lo || (lo_open && x == lo) || x > hi) {
          return "must be a finite number " + range + ", got " + text;
        }
        return "";
      },
      "FINITE " + range);
}

// A finite number > 0.
inline CLI::Validator finite_positive() { return finite_in(0.0, std::numeric_limits<double>::max(), true); }

// A seed: a whole number in [0, 2^53], written in decimal digits only. Up to 2^53 so that the
// seed stored in JSON reads back exactly in any JSON reader; digits only because CLI11 reads
// "-1" into an unsigned option as 2^64 - 1 without a word.
inline CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.size() <= 16 && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoull(text) > (std::uint64_t{1} << 53)) {
          return "must be a whole number in [0, 2^53], got " + text;
        }
        return "";
      },
      "SEED in [0, 2^53]");
}

}  // namespace shellfrag::app
