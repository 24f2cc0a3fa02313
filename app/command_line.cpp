#include "command_line.hpp"

namespace shellfrag::app {
namespace {

std::string& stored() {
  static std::string line;
  return line;
}

// Single-quotes an argument unless it is made only of characters no shell treats specially.
std::string shell_quoted(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                            "_-+=./:,@%") == std::string::npos) {
    return arg;
  }
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

void remember_command_line(int argc, char** argv) {
  std::string line = "shellfrag";
  for (int i = 1; i < argc; ++i) line += " " + shell_quoted(argv[i]);
  stored() = line;
}

const std::string& command_line() { return stored(); }

}  // namespace shellfrag::app
