#include "shellfrag/core/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

void JsonWriter::newline() {
  if (indent_ <= 0) return;
  out_ << '\n' << std::string(static_cast<std::size_t>(indent_) * stack_.size(), ' ');
}

void JsonWriter::before_value() {
  if (stack_.empty()) {
    if (wrote_root_) throw std::logic_error("JsonWriter: a second top-level value");
    wrote_root_ = true;
    return;
  }
  switch (stack_.back()) {
    case Frame::object_expect_key:
      throw std::logic_error("JsonWriter: value where an object key is due");
    case Frame::object_expect_value:
      stack_.back() = Frame::object_expect_key;
      return;
    case Frame::array:
      if (!first_.back()) out_ << ',';
      first_.back() = false;
      newline();
      return;
  }
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (stack_.empty() || stack_.back() != Frame::object_expect_key) {
    throw std::logic_error("JsonWriter: key outside an object or where a value is due");
  }
  if (!first_.back()) out_ << ',';
  first_.back() = false;
  newline();
  write_string(name);
  out_ << (indent_ > 0 ? ": " : ":");
  stack_.back() = Frame::object_expect_value;
  return *this;
}

JsonWriter& JsonWriter::open(char bracket, Frame frame) {
  before_value();
  out_ << bracket;
  stack_.push_back(frame);
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::close(char bracket) {
  const bool empty = first_.back();
  stack_.pop_back();
  first_.pop_back();
  if (!empty) newline();
  out_ << bracket;
  if (stack_.empty() && indent_ > 0) out_ << '\n';
  return *this;
}

JsonWriter& JsonWriter::begin_object() { return open('{', Frame::object_expect_key); }

JsonWriter& JsonWriter::end_object() {
  if (stack_.empty() || stack_.back() != Frame::object_expect_key) {
    throw std::logic_error("JsonWriter: end_object without an open object (or a key without value)");
  }
  return close('}');
}

JsonWriter& JsonWriter::begin_array() { return open('[', Frame::array); }

JsonWriter& JsonWriter::end_array() {
  if (stack_.empty() || stack_.back() != Frame::array) throw std::logic_error("JsonWriter: end_array without an array");
  return close(']');
}

JsonWriter& JsonWriter::value(double x) {
  before_value();
  if (!std::isfinite(x)) {
    out_ << "null";
  } else {
    // to_chars gives "1e+20"-style exponents, which JSON accepts; integral values print
    // without a fraction ("3"), also valid JSON.
    out_ << shortest_decimal(x);
  }
  return *this;
}

JsonWriter& JsonWriter::value(std::int64_t x) {
  before_value();
  out_ << x;
  return *this;
}

JsonWriter& JsonWriter::value(bool x) {
  before_value();
  out_ << (x ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
  before_value();
  write_string(text);
  return *this;
}

JsonWriter& JsonWriter::null() {
  before_value();
  out_ << "null";
  return *this;
}

JsonWriter& JsonWriter::values(std::span<const double> numbers) {
  begin_array();
  for (const double x : numbers) value(x);
  return end_array();
}

void JsonWriter::write_string(std::string_view text) { out_ << json_quoted(text); }

std::string json_quoted(std::string_view text) {
  std::string q;
  q.reserve(text.size() + 2);
  q += '"';
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        q += "\\\"";
        break;
      case '\\':
        q += "\\\\";
        break;
      case '\n':
        q += "\\n";
        break;
      case '\r':
        q += "\\r";
        break;
      case '\t':
        q += "\\t";
        break;
      case '\b':
        q += "\\b";
        break;
      case '\f':
        q += "\\f";
        break;
      default:
        if (u < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", u);
          q += buffer;
        } else {
          q += c;
        }
    }
  }
  q += '"';
  return q;
}

}  // namespace shellfrag
