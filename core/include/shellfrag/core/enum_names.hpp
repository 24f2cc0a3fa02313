#pragma once
// The names of an enumeration's values, one table per enumeration: what its values are written
// as (run files, JSON, messages) and read back by (configuration, options, files), so that
// writing and reading cannot drift apart.
//
//   constexpr EnumNames<Venting, 2> venting_names{{{"broken_edge", Venting::broken_edge},
//                                                  {"open_crack", Venting::open_crack}}};
//   name_in(venting_names, Venting::open_crack) == "open_crack"
//   value_in(venting_names, "broken_edge") == Venting::broken_edge (std::nullopt: not a name)
//
// The functions take any range of (name, value) pairs, so a part of a table (a std::span) is one
// too: the values a configuration may choose, of those a file may hold.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shellfrag {

template <typename E, std::size_t N>
using EnumNames = std::array<std::pair<std::string_view, E>, N>;

// The name of `value`; "?" for a value that the table does not list.
template <typename Names, typename E>
constexpr std::string_view name_in(const Names& names, E value) {
  for (const auto& [name, v] : names) {
    if (v == value) return name;
  }
  return "?";
}

// The value named `name`, or std::nullopt.
template <typename Names>
constexpr auto value_in(const Names& names, std::string_view name)
    -> std::optional<typename Names::value_type::second_type> {
  for (const auto& [n, v] : names) {
    if (n == name) return v;
  }
  return std::nullopt;
}

// Every name, in the table's order (Config::choice's allowed values).
template <typename Names>
std::vector<std::string> names_of(const Names& names) {
  std::vector<std::string> out;
  for (const auto& [name, v] : names) out.emplace_back(name);
  return out;
}

// "a, b, c": the names for a message.
template <typename Names>
std::string joined_names(const Names& names, std::string_view separator = ", ") {
  std::string out;
  for (const auto& [name, v] : names) {
    if (!out.empty()) out += separator;
    out += name;
  }
  return out;
}

}  // namespace shellfrag
