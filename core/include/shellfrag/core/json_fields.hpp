#pragma once
// One table of (key, member) per struct that a JSON file holds: its writer and its reader go
// through the same table, so that each key is spelled once and the two cannot drift apart.
//
//   constexpr auto point_fields = std::tuple{json_field("dt", &Point::dt), json_field("steps", &Point::steps)};
//   write_json_fields(json, point, point_fields);  // "dt": 3e-07, "steps": 1200
//   read_json_fields(value, point, point_fields);   // InputError naming a missing key
//
// Members: double (written as null when not finite, read back as NaN), bool, std::string and
// integers (read back from a number). What a table cannot say (a value derived on writing, a
// key older files lack) the caller writes and reads beside it.
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"

namespace shellfrag {

template <typename S, typename M>
struct JsonField {
  std::string_view key;
  M S::*member;
};

template <typename S, typename M>
constexpr JsonField<S, M> json_field(std::string_view key, M S::*member) {
  return {key, member};
}

// Each member of `s` as "key": value, in the table's order.
template <typename S, typename... M>
void write_json_fields(JsonWriter& json, const S& s, const std::tuple<JsonField<S, M>...>& fields) {
  std::apply([&](const auto&... f) { (json.key(f.key).value(s.*f.member), ...); }, fields);
}

template <typename M>
void read_json_member(const JsonValue& v, M& out) {
  if constexpr (std::is_same_v<M, double>) {
    out = v.number_or_nan();
  } else if constexpr (std::is_same_v<M, bool>) {
    out = v.boolean();
  } else if constexpr (std::is_same_v<M, std::string>) {
    out = v.string();
  } else {
    static_assert(std::is_integral_v<M>, "a JSON field is a number, a boolean or a string");
    out = static_cast<M>(v.number());
  }
}

// Each member of `s` from the object `v`.
template <typename S, typename... M>
void read_json_fields(const JsonValue& v, S& s, const std::tuple<JsonField<S, M>...>& fields) {
  std::apply([&](const auto&... f) { (read_json_member(v[f.key], s.*f.member), ...); }, fields);
}

}  // namespace shellfrag
