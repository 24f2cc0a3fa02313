#pragma once
// A small streaming JSON writer (RFC 8259) for machine-readable output (`--json`, reports).
//
//   JsonWriter json(std::cout);
//   json.begin_object();
//   json.key("tau").value(1.35);      // shortest round-trip decimal (shortest_decimal)
//   json.key("xmax").value(NAN);      // non-finite numbers are written as null
//   json.key("fits").begin_array(); ... json.end_array();
//   json.end_object();
//
// Strings are escaped (quote, backslash, control characters as \uXXXX); bytes >= 0x80 are
// passed through, so UTF-8 input stays UTF-8. Commas and nesting are tracked; a key outside an
// object, a value where a key is due, or unbalanced ends throw std::logic_error (a bug in the
// caller, not a user error).
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shellfrag {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out, int indent = 2) : out_(out), indent_(indent) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);

  JsonWriter& value(double x);  // null when not finite
  JsonWriter& value(std::int64_t x);
  JsonWriter& value(std::size_t x) { return value(static_cast<std::int64_t>(x)); }
  JsonWriter& value(int x) { return value(static_cast<std::int64_t>(x)); }
  JsonWriter& value(bool x);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& null();
  JsonWriter& values(std::span<const double> numbers);  // one array of them

  // One array of objects, one per item: `write_members(item)` writes the keys and values of each.
  template <typename Items, typename WriteMembers>
  JsonWriter& objects(const Items& items, WriteMembers&& write_members) {
    begin_array();
    for (const auto& item : items) {
      begin_object();
      write_members(item);
      end_object();
    }
    return end_array();
  }

  // True once the outermost value is complete.
  [[nodiscard]] bool complete() const { return stack_.empty() && wrote_root_; }

 private:
  enum class Frame : std::uint8_t { object_expect_key, object_expect_value, array };
  void before_value();
  // What begin_object and begin_array, end_object and end_array share (the ends check first).
  JsonWriter& open(char bracket, Frame frame);
  JsonWriter& close(char bracket);
  void newline();
  void write_string(std::string_view text);

  std::ostream& out_;
  int indent_;
  std::vector<Frame> stack_;
  std::vector<bool> first_;
  bool wrote_root_ = false;
};

// The JSON string literal for `text`, quotes included: "a\"b" for a"b.
std::string json_quoted(std::string_view text);

}  // namespace shellfrag
