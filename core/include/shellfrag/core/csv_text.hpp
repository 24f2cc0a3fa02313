#pragma once
// Fields of the CSV tables the tools write (RFC 4180 quoting).
#include <string>
#include <string_view>

namespace shellfrag {

// The text as one field: quoted, with quotes doubled, when it holds a comma, a quote or a
// line break (\n or \r); as it is otherwise.
std::string csv_field(std::string_view text);

// A number as one field: its shortest exact decimal; empty when it is not finite (a missing value).
std::string csv_number(double value);

}  // namespace shellfrag
