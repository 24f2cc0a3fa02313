#pragma once
// Numbers in files and messages: the shortest decimal text that reads back to exactly the
// same double (std::to_chars), e.g. 0.1 -> "0.1", 1e-9 -> "1e-09", inf -> "inf".
#include <string>

namespace shellfrag {

std::string shortest_decimal(double value);

// Numbers for people to read: `digits` significant digits (printf %g), e.g.
// significant(0.8154779487674482, 4) -> "0.8155", significant(1.5666e6, 4) -> "1.567e+06".
// Files keep shortest_decimal; this is for summaries on the terminal.
std::string significant(double value, int digits = 4);

}  // namespace shellfrag
