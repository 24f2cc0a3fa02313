#include "shellfrag/core/display_text.hpp"

namespace shellfrag {

std::string for_display(std::string_view message) {
  constexpr std::size_t kLongRun = 200, kKept = 60;
  std::string out;
  std::size_t k = 0;
  while (k < message.size()) {
    std::size_t end = k;
    while (end < message.size() && message[end] != ' ' && message[end] != '\n') ++end;
    const std::size_t run = end - k;
    if (run > kLongRun) {
      out.append(message.substr(k, kKept));
      out += "...(" + std::to_string(run) + " characters)";
    } else {
      out.append(message.substr(k, run));
    }
    if (end < message.size()) out += ' ';
    k = end + 1;
  }
  return out;
}

}  // namespace shellfrag
