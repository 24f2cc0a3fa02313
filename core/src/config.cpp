#include "shellfrag/core/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/nearest_name.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/utf8.hpp"

namespace shellfrag {
namespace {

// Every leaf (non-table) key of `table` as a dotted path.
void collect_leaf_keys(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      collect_leaf_keys(*sub, path, out);
    } else {
      out.push_back(path);
    }
  }
}

std::vector<std::string> split_dotted(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.emplace_back(key.substr(start, dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

bool NumberRange::contains(double x) const {
  if (std::isnan(x)) return false;
  if (std::isinf(x) && !(allow_infinity && x > 0 && std::isinf(max))) return false;
  const bool above_min = min_open ? x > min : x >= min;
  const bool below_max = max_open ? x < max : x <= max;
  return above_min && below_max;
}

std::string NumberRange::describe() const {
  const bool max_included = std::isinf(max) ? allow_infinity : !max_open;
  return std::string(min_open || std::isinf(min) ? "(" : "[") + shortest_decimal(min) + ", " + shortest_decimal(max) +
         (max_included ? "]" : ")");
}

struct Config::State {
  std::string source;
  toml::table document;
  toml::table resolved;                           // keys asked for, with the values used
  std::vector<std::string> asked;                 // in the order asked
  std::map<std::string, std::string> overridden;  // key -> what the user typed ("--set k=v", "--seed 3")

  const toml::node* find(std::string_view key) const { return document.at_path(key).node(); }

  void remember(std::string_view key, auto value) {
    const std::string k(key);
    if (std::find(asked.begin(), asked.end(), k) == asked.end()) asked.push_back(k);
    // Build the nested tables of the resolved document.
    const auto parts = split_dotted(key);
    toml::table* table = &resolved;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      auto [it, inserted] = table->insert(parts[i], toml::table{});
      table = it->second.as_table();
      // A consumer asked for both "a" and "a.b": a bug in the consumer, not in the input.
      if (table == nullptr) throw std::logic_error("config key '" + k + "' lies below a value");
    }
    table->insert_or_assign(parts.back(), value);
  }

  // "scene.toml: key 'mesh.nodes'" or "--set mesh.nodes=..." for messages.
  std::string where(std::string_view key) const {
    const auto it = overridden.find(std::string(key));
    if (it != overridden.end()) return it->second + ": key '" + std::string(key) + "'";
    return source + ": key '" + std::string(key) + "'";
  }
};

Config::Config(std::unique_ptr<State> state) : state_(std::move(state)) {}
Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;
Config::~Config() = default;

Config Config::from_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": no such configuration file");
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string() + ": cannot read configuration file");
  return from_string(text, path.string());
}

namespace {

// Limits that no real configuration comes near, checked before toml++ parses the text: its
// parser recurses once per dotted key part and per nested array or inline table, so a
// 200 KB key of 40000 parts would overflow the stack (a crash, not an error).
constexpr std::size_t kMaxConfigBytes = 4u << 20;
constexpr std::size_t kMaxKeyParts = 64;
constexpr std::size_t kMaxNesting = 64;

void check_toml_limits(std::string_view text, const std::string& source) {
  if (text.size() > kMaxConfigBytes) {
    throw InputError(source + ": " + std::to_string(text.size()) + " bytes; a configuration has at most " +
                     std::to_string(kMaxConfigBytes) + " bytes");
  }
  std::size_t line = 1, parts = 1, depth = 0;
  char quote = 0;        // the open string's quote character, 0 outside strings
  bool in_key = true;    // before the line's '=' (a key or a [table] header)
  bool comment = false;  // after '#' until the end of the line
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      parts = 1;
      in_key = depth == 0 && quote == 0;  // a new key starts unless inside an array or string
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;  // an escaped character
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      comment = true;
    } else if (c == '=' && depth == 0) {
      in_key = false;
    } else if (c == '.' && in_key && ++parts > kMaxKeyParts) {
      throw InputError(source + ":" + std::to_string(line) + ": a key of more than " + std::to_string(kMaxKeyParts) +
                       " dotted parts");
    } else if ((c == '[' || c == '{') && ++depth > kMaxNesting) {
      throw InputError(source + ":" + std::to_string(line) + ": arrays or tables nested more than " +
                       std::to_string(kMaxNesting) + " deep");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

Config Config::from_string(std::string_view toml_text, std::string source_name) {
  auto state = std::make_unique<State>();
  state->source = std::move(source_name);
  check_toml_limits(toml_text, state->source);
  try {
    state->document = toml::parse(toml_text, state->source);
  } catch (const toml::parse_error& e) {
    throw InputError(state->source + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
  return Config(std::move(state));
}

Config Config::empty(std::string source_name) {
  auto state = std::make_unique<State>();
  state->source = std::move(source_name);
  return Config(std::move(state));
}

void Config::set(std::string_view assignment, std::string_view given_as) {
  const auto eq = assignment.find('=');
  const std::string key(trim(assignment.substr(0, eq)));
  if (eq == std::string_view::npos || key.empty()) {
    throw UsageError("--set '" + std::string(assignment) + "': expected key=value, e.g. --set mesh.nodes=2000");
  }
  const std::string value(trim(assignment.substr(eq + 1)));
  // TOML text is UTF-8; a raw byte would be stored in the resolved configuration as another
  // character than the one given.
  if (!is_valid_utf8(assignment)) {
    throw UsageError("--set " + key.substr(0, std::min<std::size_t>(key.size(), 40)) + ": not valid UTF-8 text");
  }
  check_toml_limits(key + " = " + value, "--set " + std::string(assignment.substr(0, std::min<std::size_t>(eq, 40))) +
                                             (eq > 40 ? "..." : ""));
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed.insert_or_assign("v", value);  // a bare word: take it as a string
  }
  const auto parts = split_dotted(key);
  toml::table* table = &state_->document;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto [it, inserted] = table->insert(parts[i], toml::table{});
    table = it->second.as_table();
    if (table == nullptr) {
      throw UsageError("--set " + std::string(assignment) + ": '" + parts[i] + "' is a value, not a table");
    }
  }
  table->insert_or_assign(parts.back(), *parsed.get("v"));
  state_->overridden[key] = given_as.empty() ? "--set " + std::string(assignment) : std::string(given_as);
}

double Config::number(std::string_view key, double fallback, NumberRange range) {
  const toml::node* node = state_->find(key);
  double value = fallback;
  if (node != nullptr) {
    if (!node->is_number()) {
      throw InputError(state_->where(key) + " must be a number, allowed " + range.describe());
    }
    value = node->value<double>().value();
    if (!range.contains(value)) {
      throw InputError(state_->where(key) + " = " + shortest_decimal(value) + " is out of range, allowed " +
                       range.describe());
    }
  }
  state_->remember(key, value);
  return value;
}

double Config::required_number(std::string_view key, NumberRange range) {
  if (state_->find(key) == nullptr) {
    throw InputError(state_->source + ": key '" + std::string(key) + "' is required (a number in " + range.describe() +
                     ")");
  }
  return number(key, 0.0, range);
}

std::int64_t Config::integer(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max) {
  const toml::node* node = state_->find(key);
  std::int64_t value = fallback;
  const std::string allowed = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (node != nullptr) {
    if (!node->is_integer()) {
      throw InputError(state_->where(key) + " must be an integer in " + allowed);
    }
    value = node->value<std::int64_t>().value();
    if (value < min || value > max) {
      throw InputError(state_->where(key) + " = " + std::to_string(value) + " is out of range, allowed " + allowed);
    }
  }
  state_->remember(key, value);
  return value;
}

bool Config::boolean(std::string_view key, bool fallback) {
  const toml::node* node = state_->find(key);
  bool value = fallback;
  if (node != nullptr) {
    if (!node->is_boolean()) throw InputError(state_->where(key) + " must be true or false");
    value = node->value<bool>().value();
  }
  state_->remember(key, value);
  return value;
}

std::string Config::text(std::string_view key, std::string fallback) {
  const toml::node* node = state_->find(key);
  std::string value = std::move(fallback);
  if (node != nullptr) {
    if (!node->is_string()) throw InputError(state_->where(key) + " must be a string");
    value = node->value<std::string>().value();
  }
  state_->remember(key, value);
  return value;
}

std::string Config::choice(std::string_view key, std::string fallback, std::span<const std::string> allowed) {
  std::string value = text(key, std::move(fallback));
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(state_->where(key) + " = '" + value + "' is not one of: " + list + did_you_mean(value, allowed));
  }
  return value;
}

bool Config::contains(std::string_view key) const { return state_->find(key) != nullptr; }

bool Config::is_overridden(std::string_view key) const { return state_->overridden.contains(std::string(key)); }

void Config::erase(std::string_view key) {
  const auto parts = split_dotted(key);
  toml::table* table = &state_->document;
  for (std::size_t i = 0; i + 1 < parts.size() && table != nullptr; ++i) {
    toml::node* next = table->get(parts[i]);
    table = next != nullptr ? next->as_table() : nullptr;
  }
  if (table != nullptr) table->erase(parts.back());
}

bool Config::is_text(std::string_view key) const {
  const toml::node* node = state_->find(key);
  return node != nullptr && node->is_string();
}

void Config::finish() const {
  std::vector<std::string> present;
  collect_leaf_keys(state_->document, "", present);
  std::sort(present.begin(), present.end());
  for (const auto& key : present) {
    if (std::find(state_->asked.begin(), state_->asked.end(), key) == state_->asked.end()) {
      throw InputError(state_->where(key) + " is not a known key" + did_you_mean(key, state_->asked));
    }
  }
}

std::string Config::resolved() const {
  std::ostringstream out;
  out << toml::toml_formatter(state_->resolved);
  return out.str();
}

const std::string& Config::source() const { return state_->source; }

}  // namespace shellfrag
