#include "shellfrag/core/whole_number.hpp"

#include <exception>

namespace shellfrag {

std::optional<double> parse_whole_number(const std::string& text) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return x;
}

}  // namespace shellfrag
