#pragma once
// Tests read JSON output with core's strict parser (shellfrag/core/json_value.hpp); these
// names keep the tests short. parse() throws InputError (a std::runtime_error) on invalid JSON.
#include <string>

#include "shellfrag/core/json_value.hpp"

namespace shellfrag::testing {

using Json = JsonValue;

struct JsonParser {
  static Json parse(const std::string& text) { return parse_json(text, "command output"); }
};

}  // namespace shellfrag::testing
