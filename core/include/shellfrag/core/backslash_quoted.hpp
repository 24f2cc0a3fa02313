#pragma once
// A string literal of the kind TOML (basic strings) and gnuplot (double-quoted strings) share.
#include <string>
#include <string_view>

namespace shellfrag {

// The text in double quotes, each double quote and backslash escaped with a backslash:
// a"b\c -> "a\"b\\c".
std::string backslash_quoted(std::string_view text);

}  // namespace shellfrag
