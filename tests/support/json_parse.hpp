#pragma once
// A strict, minimal JSON (RFC 8259) parser for tests: checks that output is valid JSON and
// gives access to its values. Throws std::runtime_error with the offset on invalid input
// (trailing garbage, NaN/Infinity literals, bad escapes, unquoted keys, trailing commas).
#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace shellfrag::testing {

struct Json {
  using Object = std::map<std::string, Json>;
  using Array = std::vector<Json>;
  std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<Array>, std::shared_ptr<Object>> v;

  [[nodiscard]] bool is_null() const { return std::holds_alternative<std::nullptr_t>(v); }
  [[nodiscard]] double number() const { return std::get<double>(v); }
  [[nodiscard]] const std::string& string() const { return std::get<std::string>(v); }
  [[nodiscard]] bool boolean() const { return std::get<bool>(v); }
  [[nodiscard]] const Array& array() const { return *std::get<std::shared_ptr<Array>>(v); }
  [[nodiscard]] const Object& object() const { return *std::get<std::shared_ptr<Object>>(v); }
  [[nodiscard]] const Json& operator[](const std::string& key) const {
    const auto& o = object();
    const auto it = o.find(key);
    if (it == o.end()) throw std::runtime_error("JSON: no key '" + key + "'");
    return it->second;
  }
  [[nodiscard]] bool has(const std::string& key) const { return object().count(key) > 0; }
};

class JsonParser {
 public:
  static Json parse(const std::string& text) {
    JsonParser p(text);
    p.ws();
    Json j = p.value();
    p.ws();
    if (p.i_ != text.size()) p.fail("trailing characters");
    return j;
  }

 private:
  explicit JsonParser(const std::string& t) : t_(t) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("invalid JSON at offset " + std::to_string(i_) + ": " + what);
  }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t')) ++i_;
  }
  bool eat(const char* word) {
    const std::string w(word);
    if (t_.compare(i_, w.size(), w) == 0) {
      i_ += w.size();
      return true;
    }
    return false;
  }
  Json value() {
    if (i_ >= t_.size()) fail("unexpected end");
    const char c = t_[i_];
    if (c == '{') return object();
    if (c == '[') return array();
    if (c == '"') return Json{string()};
    if (eat("null")) return Json{nullptr};
    if (eat("true")) return Json{true};
    if (eat("false")) return Json{false};
    return number();
  }
  Json number() {
    const std::size_t start = i_;
    if (i_ < t_.size() && t_[i_] == '-') ++i_;
    if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("expected a value");
    if (t_[i_] == '0') {
      ++i_;
    } else {
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("digit after '.'");
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("digit in exponent");
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    return Json{std::strtod(t_.substr(start, i_ - start).c_str(), nullptr)};
  }
  std::string string() {
    ++i_;  // opening quote
    std::string s;
    for (;;) {
      if (i_ >= t_.size()) fail("unterminated string");
      const char c = t_[i_++];
      if (c == '"') return s;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
      if (c != '\\') {
        s += c;
        continue;
      }
      if (i_ >= t_.size()) fail("unterminated escape");
      const char e = t_[i_++];
      switch (e) {
        case '"':
          s += '"';
          break;
        case '\\':
          s += '\\';
          break;
        case '/':
          s += '/';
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
          if (i_ + 4 > t_.size()) fail("short \\u escape");
          for (int k = 0; k < 4; ++k) {
            if (!std::isxdigit(static_cast<unsigned char>(t_[i_ + k]))) fail("bad \\u escape");
          }
          const long code = std::strtol(t_.substr(i_, 4).c_str(), nullptr, 16);
          i_ += 4;
          if (code < 0x80) {
            s += static_cast<char>(code);
          } else {
            s += '?';  // tests only need ASCII back
          }
          break;
        }
        default:
          fail("bad escape");
      }
    }
  }
  Json array() {
    ++i_;
    auto a = std::make_shared<Json::Array>();
    ws();
    if (i_ < t_.size() && t_[i_] == ']') {
      ++i_;
      return Json{a};
    }
    for (;;) {
      ws();
      a->push_back(value());
      ws();
      if (i_ < t_.size() && t_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < t_.size() && t_[i_] == ']') {
        ++i_;
        return Json{a};
      }
      fail("expected ',' or ']'");
    }
  }
  Json object() {
    ++i_;
    auto o = std::make_shared<Json::Object>();
    ws();
    if (i_ < t_.size() && t_[i_] == '}') {
      ++i_;
      return Json{o};
    }
    for (;;) {
      ws();
      if (i_ >= t_.size() || t_[i_] != '"') fail("expected a key");
      const std::string k = string();
      ws();
      if (i_ >= t_.size() || t_[i_] != ':') fail("expected ':'");
      ++i_;
      ws();
      (*o)[k] = value();
      ws();
      if (i_ < t_.size() && t_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < t_.size() && t_[i_] == '}') {
        ++i_;
        return Json{o};
      }
      fail("expected ',' or '}'");
    }
  }
  const std::string& t_;
  std::size_t i_ = 0;
};

}  // namespace shellfrag::testing
