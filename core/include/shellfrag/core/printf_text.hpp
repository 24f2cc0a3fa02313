#pragma once
// printf's formatting into a std::string, for tables written to a std::ostream (the text
// writers of the studies take the stream, so that a command, a test or a file gets the same
// text).
#include <string>

namespace shellfrag {

// The text std::printf(format, ...) would print; the compiler checks the arguments.
std::string printf_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace shellfrag
