#include "shellfrag/report/gnuplot_figure.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "shellfrag/core/backslash_quoted.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/report/html.hpp"

extern char** environ;

namespace shellfrag::report {

namespace {

// A private directory for the script and gnuplot's output, removed on every path out.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shellfrag-gnuplot-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw InputError("cannot create a temporary directory for gnuplot in " +
                       std::filesystem::temp_directory_path().string() + errno_reason());
    }
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] std::filesystem::path operator/(const char* name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_name_char(char c) { return is_letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.'; }

bool valid_block_name(const std::string& name) {
  if (name.empty() || !is_letter(name.front())) return false;
  for (const char c : name) {
    if (!is_letter(c) && !(c >= '0' && c <= '9') && c != '_') return false;
  }
  return true;
}

std::string script_text(const GnuplotFigure& figure) {
  std::ostringstream s;
  s << "set encoding utf8\n";
  for (const DataBlock& block : figure.data) {
    if (!valid_block_name(block.name)) {
      throw std::invalid_argument("gnuplot data block name '" + block.name + "' is not [A-Za-z][A-Za-z0-9_]*");
    }
    const std::size_t rows = block.columns.empty() ? 0 : block.columns.front().size();
    for (const auto& column : block.columns) {
      if (column.size() != rows) throw std::invalid_argument("gnuplot data block $" + block.name + ": ragged columns");
    }
    s << '$' << block.name << " << EOD\n";
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < block.columns.size(); ++c) {
        const double x = block.columns[c][r];
        s << (c ? " " : "") << (std::isfinite(x) ? shortest_decimal(x) : std::string("NaN"));
      }
      s << '\n';
    }
    s << "EOD\n";
  }
  s << "set terminal svg size " << figure.width_px << ',' << figure.height_px << " enhanced font "
    << backslash_quoted(figure.font)  // "sans,11": a gnuplot string
    << " background \"white\"\n"
    << "set output\n"  // stdout
    << figure.script << '\n';
  return s.str();
}

// The first line of gnuplot's stderr that says what went wrong, for the one-line message.
std::string first_error_line(const std::string& err) {
  std::istringstream lines(err);
  std::string line;
  std::string first;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    if (first.empty()) first = line;
    if (line.find("error") != std::string::npos || line.find("rror") != std::string::npos) return line;
  }
  return first;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs gnuplot on `script`, returns its stdout; stderr goes to `err`.
std::string run_gnuplot(const std::string& script, std::string& err) {
  const ScratchDir dir;
  const auto script_path = dir / "figure.gp";
  const auto out_path = dir / "figure.svg";
  const auto err_path = dir / "gnuplot.err";
  {
    std::ofstream out(script_path, std::ios::binary);
    out << script;
    if (!out) throw InputError("cannot write the gnuplot script " + script_path.string() + errno_reason());
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::string script_arg = script_path.string();
  char program[] = "gnuplot";
  char* argv[] = {program, script_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, program, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    throw InputError("cannot run gnuplot (" + std::string(std::strerror(spawn_error)) +
                     "): install Debian's gnuplot-nox (scripts/setup.sh does)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw NumericalError("waiting for gnuplot failed" + errno_reason());
  }
  err = read_file(err_path);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      throw InputError("cannot run gnuplot: install Debian's gnuplot-nox (scripts/setup.sh does)");
    }
    throw NumericalError("gnuplot failed: " + first_error_line(err));
  }
  return read_file(out_path);
}

// Every id="NAME" (or id='NAME') in `svg`, in order. (A scan, not <regex>: GCC 12's <regex>
// trips -Wmaybe-uninitialized under the sanitizers.)
std::vector<std::pair<std::size_t, std::size_t>> id_values(const std::string& svg) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;  // (start, length) of NAME
  for (std::size_t at = svg.find("id="); at != std::string::npos; at = svg.find("id=", at + 3)) {
    const bool attribute_start = at > 0 && (svg[at - 1] == ' ' || svg[at - 1] == '\t' || svg[at - 1] == '\n');
    if (!attribute_start || at + 3 >= svg.size() || (svg[at + 3] != '\'' && svg[at + 3] != '"')) continue;
    const char quote = svg[at + 3];
    const std::size_t close = svg.find(quote, at + 4);
    if (close == std::string::npos) break;
    spans.emplace_back(at + 4, close - at - 4);
  }
  return spans;
}

// Gives every id in `svg` (and every local reference to one, "#NAME" followed by a quote or a
// closing parenthesis) the prefix `prefix`.
std::string prefix_ids(const std::string& svg, const std::string& prefix) {
  std::set<std::string> ids;
  for (const auto& [start, length] : id_values(svg)) ids.insert(svg.substr(start, length));
  std::string out;
  out.reserve(svg.size() + 64 * ids.size());
  std::size_t i = 0;
  while (i < svg.size()) {
    const bool id_attribute = svg.compare(i, 3, "id=") == 0 && i > 0 &&
                              (svg[i - 1] == ' ' || svg[i - 1] == '\t' || svg[i - 1] == '\n') && i + 3 < svg.size() &&
                              (svg[i + 3] == '\'' || svg[i + 3] == '"');
    if (id_attribute) {
      out.append(svg, i, 4);
      out += prefix;
      i += 4;
      continue;
    }
    if (svg[i] == '#') {
      std::size_t end = i + 1;
      while (end < svg.size() && is_name_char(svg[end])) ++end;
      const bool closes = end < svg.size() && (svg[end] == '\'' || svg[end] == '"' || svg[end] == ')');
      if (closes && end > i + 1 && ids.count(svg.substr(i + 1, end - i - 1))) {
        out += '#';
        out += prefix;
        out.append(svg, i + 1, end - i - 1);
        i = end;
        continue;
      }
    }
    out += svg[i++];
  }
  return out;
}

std::atomic<unsigned> figure_counter{0};

}  // namespace

std::string render_svg(const GnuplotFigure& figure) {
  if (figure.width_px < 16 || figure.height_px < 16 || figure.width_px > 20000 || figure.height_px > 20000) {
    throw std::invalid_argument("gnuplot figure size " + std::to_string(figure.width_px) + "x" +
                                std::to_string(figure.height_px) + " is outside [16, 20000] px");
  }
  std::string err;
  const std::string raw = run_gnuplot(script_text(figure), err);
  const std::size_t start = raw.find("<svg");
  const std::size_t end = raw.rfind("</svg>");
  if (start == std::string::npos || end == std::string::npos || end < start) {
    throw NumericalError("gnuplot drew no SVG" + (err.empty() ? std::string() : ": " + first_error_line(err)));
  }
  std::string svg = raw.substr(start, end + 6 - start);
  const std::size_t title = svg.find("<title>Gnuplot</title>");
  if (title != std::string::npos) {
    svg.replace(title, 22, "<title>" + html_escape(figure.title.empty() ? "figure" : figure.title) + "</title>");
  }
  return prefix_ids(svg, "f" + std::to_string(++figure_counter) + "_");
}

std::string svg_file_text(const GnuplotFigure& figure) {
  return "<?xml version=\"1.0\" encoding=\"utf-8\" standalone=\"no\"?>\n" + render_svg(figure) + "\n";
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::istringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / "gnuplot";
    if (access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace shellfrag::report
