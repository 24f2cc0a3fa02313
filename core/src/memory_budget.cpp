#include "shellfrag/core/memory_budget.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

// MemAvailable of /proc/meminfo in bytes (the line is in kB).
std::optional<std::uint64_t> machine_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:") return kb * 1024;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> read_number(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0') return std::nullopt;
  return v;
}

// memory.max - memory.current of this process's cgroup v2 ("0::/path" in /proc/self/cgroup).
std::optional<std::uint64_t> cgroup_headroom() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("0::")) continue;
    const std::string folder = "/sys/fs/cgroup" + line.substr(3);
    const auto max = read_number(folder + "/memory.max");
    if (!max) return std::nullopt;
    const std::uint64_t current = read_number(folder + "/memory.current").value_or(0);
    return *max > current ? *max - current : 0;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> user_limit() {
  const char* text = std::getenv("SHELLFRAG_MEMORY_LIMIT");
  if (text == nullptr || *text == '\0') return std::nullopt;
  const std::string_view s(text);
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  std::string_view suffix(end, static_cast<std::size_t>(text + s.size() - end));
  double scale = 1;
  if (suffix.size() == 1) {
    const auto at = std::string_view("KMGT").find(static_cast<char>(std::toupper(suffix[0])));
    if (at != std::string_view::npos) {
      for (std::size_t i = 0; i <= at; ++i) scale *= 1024;
      suffix = {};
    }
  }
  if (end == text || !suffix.empty() || !(value > 0) || value * scale > 1e19) {
    throw InputError("SHELLFRAG_MEMORY_LIMIT = '" + std::string(s.substr(0, 40)) +
                     "': expected a positive number of bytes, optionally with K, M, G or T (e.g. 4G)");
  }
  return static_cast<std::uint64_t>(value * scale);
}

}  // namespace

std::optional<std::uint64_t> memory_budget_bytes() {
  std::optional<std::uint64_t> budget;
  for (const auto part : {machine_available(), cgroup_headroom(), user_limit()}) {
    if (part) budget = budget ? std::min(*budget, *part) : *part;
  }
  return budget;
}

std::string memory_text(double bytes) {
  static constexpr const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  std::size_t u = 0;
  while (bytes >= 1000 && u + 1 < std::size(units)) bytes /= 1000, ++u;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, u == 0 ? "%.0f %s" : (bytes < 10 ? "%.1f %s" : "%.0f %s"), bytes, units[u]);
  return buffer;
}

void require_memory(double bytes, const std::string& what) {
  const auto budget = memory_budget_bytes();
  if (!budget || bytes <= static_cast<double>(*budget)) return;
  throw InputError(what + " needs about " + memory_text(bytes) + " of memory; " +
                   memory_text(static_cast<double>(*budget)) +
                   " are available (the machine's free memory, its cgroup limit or SHELLFRAG_MEMORY_LIMIT)");
}

}  // namespace shellfrag
