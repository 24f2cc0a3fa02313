#include "shellfrag/core/number_text.hpp"

#include <charconv>
#include <cstdio>

namespace shellfrag {

std::string shortest_decimal(double value) {
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc{} ? std::string(buffer, end) : std::string("?");
}

std::string significant(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

}  // namespace shellfrag
