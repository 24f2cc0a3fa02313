#pragma once
// A number given as text on a command line or in a small syntax (LO:HI, NAME=SECONDS): the
// whole text must be the number, so "5x" or "" is not 5 or 0.
#include <optional>
#include <string>

namespace shellfrag {

// The whole text as a number (std::stod, leading blanks allowed, nothing after it); nullopt
// otherwise. Not finite values (inf, nan) are returned: the callers decide on them.
std::optional<double> parse_whole_number(const std::string& text);

}  // namespace shellfrag
