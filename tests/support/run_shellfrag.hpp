#pragma once
// Runs the real build/shellfrag as a user runs it, for the end-to-end tests (tests/cli/).
// SHELLFRAG_EXE is defined by tests/CMakeLists.txt.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/temp_dir.hpp"

namespace shellfrag::testing {

struct Result {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line (arguments quoted by the caller), capturing stdout and stderr.
inline Result run_command(const std::string& command_line) {
  TempDir dir;
  const auto err_path = dir / "stderr";
  const std::string command = "{ " + command_line + "; } 2>'" + err_path.string() + "'";
  Result result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = read_file(err_path);
  return result;
}

// Runs `shellfrag ARGS` through the shell (arguments are quoted by the caller).
inline Result shellfrag(const std::string& args) { return run_command("'" + std::string(SHELLFRAG_EXE) + "' " + args); }

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Newlines in the text: 1 for a one-line error message.
inline std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace shellfrag::testing
