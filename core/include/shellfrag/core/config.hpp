#pragma once
// A TOML configuration (a scene, scan settings, a sweep) read through validated getters.
//
// Every getter reads a key and at the same time declares it known. Once a consumer has read
// everything it understands, finish() rejects any key of the file (or of a --set override)
// that no getter asked for, and suggests the nearest known key. So the list of valid keys is
// the code that reads them, written once. resolved() gives back every key that was asked
// for with the value actually used (defaults included): the resolved configuration that
// output files store.
//
// Keys are dotted paths: "mesh.nodes" is key `nodes` in table [mesh].
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "shellfrag/core/enum_names.hpp"

namespace shellfrag {

// An interval of allowed real values, e.g. NumberRange::positive() = (0, inf). An infinite
// bound is never a value ("[0, inf)" refuses inf, as it says) unless allow_infinity, for the
// few keys where inf means "no limit" (monitor.energy_tolerance = inf: "(0, inf]").
struct NumberRange {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  double min = -inf;
  double max = inf;
  bool min_open = false;  // true: min itself is not allowed
  bool max_open = false;
  bool allow_infinity = false;  // +inf allowed when max is inf

  static NumberRange any() { return {}; }
  static NumberRange positive() { return {0.0, inf, true, false}; }
  static NumberRange positive_or_infinite() { return {0.0, inf, true, false, true}; }
  static NumberRange non_negative() { return {0.0, inf, false, false}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }

  [[nodiscard]] bool contains(double x) const;
  [[nodiscard]] std::string describe() const;  // "(0, inf)", "[0, 1]", "(0, inf]"
};

class Config {
 public:
  // Throws InputError naming the file (and line:column for syntax errors).
  static Config from_file(const std::filesystem::path& path);
  // `source_name` stands for the file in messages ("<string>", "--set").
  static Config from_string(std::string_view toml_text, std::string source_name);
  // An empty configuration: every value comes from defaults and --set overrides.
  static Config empty(std::string source_name);

  Config(Config&&) noexcept;
  Config& operator=(Config&&) noexcept;
  ~Config();

  // Applies a "key=value" override; value in TOML syntax (1e-3, true, "text"); a value that
  // is not valid TOML is taken as a string. Throws UsageError when there is no '=' or no key.
  // `given_as` is what the user typed when an option stands for the key ("--seed -1"), so that
  // messages name it; by default "--set KEY=VALUE".
  void set(std::string_view assignment, std::string_view given_as = {});

  // Getters: `fallback` when the key is absent; InputError (naming source, key, value and
  // the allowed range or choices) when present but of the wrong type or out of range.
  double number(std::string_view key, double fallback, NumberRange range = {});
  double required_number(std::string_view key, NumberRange range = {});
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max);
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string fallback);
  std::string choice(std::string_view key, std::string fallback, std::span<const std::string> allowed);
  // choice() over a table of names (enum_names.hpp, or a span of one): the value named, `fallback`
  // when the key is absent; the choices listed in the table's order.
  template <typename Names, typename E>
  E choose(std::string_view key, const Names& names, E fallback) {
    return *value_in(names, choice(key, std::string(name_in(names, fallback)), names_of(names)));
  }
  [[nodiscard]] bool contains(std::string_view key) const;
  [[nodiscard]] bool is_text(std::string_view key) const;        // present and a string
  [[nodiscard]] bool is_overridden(std::string_view key) const;  // given by set()
  // Removes a key of the document (a file's value that an override of an alternative key
  // replaces, e.g. damping.gamma when --set damping.ratio=...).
  void erase(std::string_view key);

  // Throws InputError for the first key (sorted) that no getter asked for.
  void finish() const;

  // TOML text of every key asked for, with the value used.
  [[nodiscard]] std::string resolved() const;
  [[nodiscard]] const std::string& source() const;

 private:
  struct State;
  explicit Config(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace shellfrag
