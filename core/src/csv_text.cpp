#include "shellfrag/core/csv_text.hpp"

#include <cmath>

#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_number(double value) { return std::isfinite(value) ? shortest_decimal(value) : std::string(); }

}  // namespace shellfrag
