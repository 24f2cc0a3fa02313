#pragma once
// UTF-8 validity (RFC 3629): the text of TOML documents, HDF5 string attributes and JSON is
// UTF-8, so a string that enters one of them from raw bytes is checked first.
#include <string_view>

namespace shellfrag {

// True when `text` is well-formed UTF-8: no stray continuation byte, no truncated sequence,
// no overlong form, no surrogate (U+D800..U+DFFF), nothing above U+10FFFF.
[[nodiscard]] bool is_valid_utf8(std::string_view text);

}  // namespace shellfrag
