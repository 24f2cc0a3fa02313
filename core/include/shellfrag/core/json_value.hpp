#pragma once
// Reading JSON (RFC 8259) that another shellfrag command wrote (numerics.json,
// criticality.json, fit --json), strictly: trailing characters, NaN/Infinity literals, bad
// escapes, unquoted keys and trailing commas are errors.
//
//   const JsonValue doc = parse_json(text, "out/numerics.json");
//   double tau = doc["fits"].array()[0]["tau"].number();
//
// Errors are InputError: parse errors name the source and the byte offset; an accessor of the
// wrong kind or a missing key names what was expected and what was found.
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace shellfrag {

class JsonValue {
 public:
  using Object = std::map<std::string, JsonValue, std::less<>>;
  using Array = std::vector<JsonValue>;

  JsonValue() = default;  // null
  explicit JsonValue(bool b) : v_(b) {}
  explicit JsonValue(double x) : v_(x) {}
  explicit JsonValue(std::string s) : v_(std::move(s)) {}
  explicit JsonValue(Array a) : v_(std::make_shared<const Array>(std::move(a))) {}
  explicit JsonValue(Object o) : v_(std::make_shared<const Object>(std::move(o))) {}

  [[nodiscard]] bool is_null() const { return std::holds_alternative<std::nullptr_t>(v_); }
  [[nodiscard]] bool is_number() const { return std::holds_alternative<double>(v_); }
  [[nodiscard]] bool is_string() const { return std::holds_alternative<std::string>(v_); }
  [[nodiscard]] bool is_array() const { return std::holds_alternative<std::shared_ptr<const Array>>(v_); }
  [[nodiscard]] bool is_object() const { return std::holds_alternative<std::shared_ptr<const Object>>(v_); }

  [[nodiscard]] double number() const;
  // A number, or NaN for null (JsonWriter writes non-finite numbers as null).
  [[nodiscard]] double number_or_nan() const;
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] const std::string& string() const;
  [[nodiscard]] const Array& array() const;
  [[nodiscard]] const Object& object() const;

  // Member of an object; throws InputError naming the key when it is absent.
  [[nodiscard]] const JsonValue& operator[](std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const;
  // "null", "boolean", "number", "string", "array" or "object".
  [[nodiscard]] const char* kind_name() const;

 private:
  std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<const Array>, std::shared_ptr<const Object>>
      v_ = nullptr;
};

// Parses one JSON text; `source` (a file name) is named in error messages.
JsonValue parse_json(std::string_view text, std::string_view source);

}  // namespace shellfrag
