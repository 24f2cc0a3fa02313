#pragma once
// Error messages as one line of readable length for the terminal.
#include <string>
#include <string_view>

namespace shellfrag {

// A run of more than 200 non-blank characters (a 5 MB number or string echoed from the input)
// is cut to its first 60 and its length, and line breaks become spaces, so that an error is
// never a 5 MB line: "x = 123...(5000000 characters)".
std::string for_display(std::string_view message);

}  // namespace shellfrag
