// libFuzzer harness: the TOML configuration (core/config) that every scene, scan setting and
// sweep goes through. The input is a TOML document; a line "%%" ends it, and each later line
// is applied as a --set override ("key=value"). Then the getters a consumer calls read a few
// keys of each type, resolved() is rendered and parsed back, and finish() judges the rest.
#include <array>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "shellfrag/core/config.hpp"

namespace {

using shellfrag::Config;
using shellfrag::NumberRange;

// The document before a "%%" line, and the override lines after it.
struct Parts {
  std::string_view document;
  std::string_view overrides;
};

Parts split(std::string_view input) {
  const auto at = input.find("\n%%\n");
  if (at == std::string_view::npos) return {input, {}};
  return {input.substr(0, at + 1), input.substr(at + 4)};
}

// Reads a few keys of each type, as a consumer does; false when any was refused.
bool read_like_a_consumer(Config& config) {
  static const std::array<std::string, 3> choices{"gear", "verlet", "none"};
  bool all_read = true;
  const auto read = [&](auto&& getter) {
    shellfrag::fuzz::expect_only_shellfrag_errors([&] {
      try {
        getter();
      } catch (const shellfrag::Error&) {
        all_read = false;
        throw;
      }
    });
  };
  read([&] { (void)config.number("time.dt", 1e-7, NumberRange::positive()); });
  read([&] { (void)config.number("a.b", 0.0, NumberRange::closed(0, 1)); });
  read([&] { (void)config.number("monitor.energy_tolerance", 1.0, NumberRange::positive_or_infinite()); });
  read([&] { (void)config.integer("mesh.nodes", 100, 4, 1000000); });
  read([&] { (void)config.integer("a.c", 0, -5, 5); });
  read([&] { (void)config.boolean("x", false); });
  read([&] { (void)config.text("name", ""); });
  read([&] { (void)config.choice("time.integrator", "gear", choices); });
  read([&] { (void)config.number("load.energy", 1.0, NumberRange::non_negative()); });
  (void)config.contains("a");
  (void)config.is_text("name");
  return all_read;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const Parts parts = split(input);
  shellfrag::fuzz::expect_only_shellfrag_errors([&] {
    Config config = Config::from_string(parts.document, "<fuzz>");
    std::string_view rest = parts.overrides;
    while (!rest.empty()) {
      const auto end = rest.find('\n');
      const std::string_view line = rest.substr(0, end);
      shellfrag::fuzz::expect_only_shellfrag_errors([&] { config.set(line); });
      rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    }
    const bool all_read = read_like_a_consumer(config);
    // The resolved configuration is what output files store and what a rerun reads back:
    // when every key was read, it must parse, read again, and give the same text again.
    const std::string resolved = config.resolved();
    if (!all_read) {
      config.finish();
      return;
    }
    Config again = Config::from_string(resolved, "<resolved>");
    if (!read_like_a_consumer(again)) shellfrag::fuzz::finding("resolved() is refused when read back:\n" + resolved);
    if (again.resolved() != resolved) {
      shellfrag::fuzz::finding("resolved() does not read back as itself:\n" + resolved + "\n---\n" + again.resolved());
    }
    config.finish();
  });
  return 0;
}
