#pragma once
// Numbers in files and messages: the shortest decimal text that reads back to exactly the
// same double (std::to_chars), e.g. 0.1 -> "0.1", 1e-9 -> "1e-09", inf -> "inf".
#include <string>

namespace shellfrag {

std::string shortest_decimal(double value);

}  // namespace shellfrag
