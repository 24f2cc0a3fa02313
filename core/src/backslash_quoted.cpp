#include "shellfrag/core/backslash_quoted.hpp"

namespace shellfrag {

std::string backslash_quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace shellfrag
