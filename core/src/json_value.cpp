#include "shellfrag/core/json_value.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {

namespace {

[[noreturn]] void wrong_kind(const char* expected, const JsonValue& found) {
  throw InputError(std::string("JSON: expected ") + expected + ", found " + found.kind_name());
}

// Appends code point `cp` as UTF-8.
void append_utf8(std::string& s, unsigned cp) {
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Recursive descent over the text; nesting deeper than max_depth is refused so that a hostile
// file cannot overflow the stack.
class Parser {
 public:
  Parser(std::string_view text, std::string_view source) : t_(text), source_(source) {}

  JsonValue document() {
    ws();
    JsonValue v = value(0);
    ws();
    if (i_ != t_.size()) fail("trailing characters");
    return v;
  }

 private:
  static constexpr int max_depth = 512;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(std::string(source_) + ": invalid JSON at byte " + std::to_string(i_) + ": " + what);
  }
  [[nodiscard]] bool at(char c) const { return i_ < t_.size() && t_[i_] == c; }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t')) ++i_;
  }
  bool eat(std::string_view word) {
    if (t_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }
  void expect(char c, const char* what) {
    if (!at(c)) fail(what);
    ++i_;
  }

  JsonValue value(int depth) {
    if (depth > max_depth) fail("nested too deeply");
    if (i_ >= t_.size()) fail("unexpected end");
    switch (t_[i_]) {
      case '{':
        return object(depth);
      case '[':
        return array(depth);
      case '"':
        return JsonValue(string());
      default:
        break;
    }
    if (eat("null")) return JsonValue();
    if (eat("true")) return JsonValue(true);
    if (eat("false")) return JsonValue(false);
    return number();
  }

  JsonValue number() {
    const std::size_t start = i_;
    if (at('-')) ++i_;
    if (i_ >= t_.size() || !is_digit(t_[i_])) fail("expected a value");
    if (at('0')) {
      ++i_;
    } else {
      while (i_ < t_.size() && is_digit(t_[i_])) ++i_;
    }
    if (at('.')) {
      ++i_;
      if (i_ >= t_.size() || !is_digit(t_[i_])) fail("expected a digit after '.'");
      while (i_ < t_.size() && is_digit(t_[i_])) ++i_;
    }
    if (at('e') || at('E')) {
      ++i_;
      if (at('+') || at('-')) ++i_;
      if (i_ >= t_.size() || !is_digit(t_[i_])) fail("expected a digit in the exponent");
      while (i_ < t_.size() && is_digit(t_[i_])) ++i_;
    }
    double x = 0;
    const auto [end, ec] = std::from_chars(t_.data() + start, t_.data() + i_, x);
    if (ec == std::errc::result_out_of_range) {
      // from_chars leaves x untouched here; strtod tells underflow (0 or subnormal, fine) from
      // overflow (inf, which JSON cannot mean).
      x = std::strtod(std::string(t_.substr(start, i_ - start)).c_str(), nullptr);
      if (std::isinf(x)) fail("number out of range");
    } else if (ec != std::errc() || end != t_.data() + i_) {
      fail("malformed number");
    }
    return JsonValue(x);
  }

  unsigned hex4() {
    if (i_ + 4 > t_.size()) fail("short \\u escape");
    unsigned code = 0;
    const auto [end, ec] = std::from_chars(t_.data() + i_, t_.data() + i_ + 4, code, 16);
    if (ec != std::errc() || end != t_.data() + i_ + 4) fail("bad \\u escape");
    i_ += 4;
    return code;
  }

  std::string string() {
    ++i_;  // opening quote
    std::string s;
    for (;;) {
      if (i_ >= t_.size()) fail("unterminated string");
      const char c = t_[i_++];
      if (c == '"') return s;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        s += c;
        continue;
      }
      if (i_ >= t_.size()) fail("unterminated escape");
      switch (const char e = t_[i_++]) {
        case '"':
        case '\\':
        case '/':
          s += e;
          break;
        case 'b':
          s += '\b';
          break;
        case 'f':
          s += '\f';
          break;
        case 'n':
          s += '\n';
          break;
        case 'r':
          s += '\r';
          break;
        case 't':
          s += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {  // high surrogate: a low one must follow
            if (!eat("\\u")) fail("unpaired surrogate");
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("unpaired surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            fail("unpaired surrogate");
          }
          append_utf8(s, cp);
          break;
        }
        default:
          --i_;
          fail("bad escape");
      }
    }
  }

  // What follows the opening bracket of an array or object: members separated by commas, each
  // read by `read_member`, up to the closing bracket `close` (at once for an empty one).
  template <typename ReadMember>
  void members(char close, const char* expected_after_member, ReadMember&& read_member) {
    ++i_;
    ws();
    if (at(close)) {
      ++i_;
      return;
    }
    for (;;) {
      ws();
      read_member();
      ws();
      if (at(',')) {
        ++i_;
        continue;
      }
      expect(close, expected_after_member);
      return;
    }
  }

  JsonValue array(int depth) {
    JsonValue::Array a;
    members(']', "expected ',' or ']'", [&] { a.push_back(value(depth + 1)); });
    return JsonValue(std::move(a));
  }

  JsonValue object(int depth) {
    JsonValue::Object o;
    members('}', "expected ',' or '}'", [&] {
      if (!at('"')) fail("expected a key in quotes");
      std::string key = string();
      ws();
      expect(':', "expected ':'");
      ws();
      o.insert_or_assign(std::move(key), value(depth + 1));
    });
    return JsonValue(std::move(o));
  }

  std::string_view t_;
  std::string_view source_;
  std::size_t i_ = 0;
};

}  // namespace

double JsonValue::number() const {
  if (!is_number()) wrong_kind("a number", *this);
  return std::get<double>(v_);
}

double JsonValue::number_or_nan() const { return is_null() ? std::nan("") : number(); }

bool JsonValue::boolean() const {
  if (!std::holds_alternative<bool>(v_)) wrong_kind("true or false", *this);
  return std::get<bool>(v_);
}

const std::string& JsonValue::string() const {
  if (!is_string()) wrong_kind("a string", *this);
  return std::get<std::string>(v_);
}

const JsonValue::Array& JsonValue::array() const {
  if (!is_array()) wrong_kind("an array", *this);
  return *std::get<std::shared_ptr<const Array>>(v_);
}

const JsonValue::Object& JsonValue::object() const {
  if (!is_object()) wrong_kind("an object", *this);
  return *std::get<std::shared_ptr<const Object>>(v_);
}

const JsonValue& JsonValue::operator[](std::string_view key) const {
  const Object& o = object();
  const auto it = o.find(key);
  if (it == o.end()) throw InputError("JSON: no key \"" + std::string(key) + "\"");
  return it->second;
}

bool JsonValue::has(std::string_view key) const { return is_object() && object().find(key) != object().end(); }

const char* JsonValue::kind_name() const {
  constexpr const char* names[] = {"null", "boolean", "number", "string", "array", "object"};
  return names[v_.index()];
}

JsonValue parse_json(std::string_view text, std::string_view source) { return Parser(text, source).document(); }

}  // namespace shellfrag
