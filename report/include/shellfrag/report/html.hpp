#pragma once
// Text into HTML: everything a report shows that came from a user or a file (names, paths,
// commands, settings) goes through html_escape.
#include <string>
#include <string_view>

namespace shellfrag::report {

// & < > " ' as character references; other bytes (UTF-8 included) unchanged.
std::string html_escape(std::string_view text);

}  // namespace shellfrag::report
