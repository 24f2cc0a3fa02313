#pragma once
// Private to imaging/src: bounds-checked reads of an image file's header bytes, shared by the
// resolution parser and the layout parser.
#include <cstdint>
#include <cstring>
#include <span>

namespace shellfrag::imaging {

// Reads past the end return 0 and turn `ok` false, so a parser can read a whole header and
// check once.
struct ByteReader {
  std::span<const unsigned char> data;
  bool big_endian = true;
  bool ok = true;

  [[nodiscard]] bool has(std::size_t offset, std::size_t n) const {
    return offset <= data.size() && n <= data.size() - offset;
  }
  std::uint32_t u8(std::size_t at) {
    if (!has(at, 1)) return ok = false, 0;
    return data[at];
  }
  std::uint32_t u16(std::size_t at) {
    if (!has(at, 2)) return ok = false, 0;
    return big_endian ? (std::uint32_t{data[at]} << 8) | data[at + 1] : (std::uint32_t{data[at + 1]} << 8) | data[at];
  }
  std::uint32_t u32(std::size_t at) {
    if (!has(at, 4)) return ok = false, 0;
    const std::uint32_t hi = u16(big_endian ? at : at + 2);
    const std::uint32_t lo = u16(big_endian ? at + 2 : at);
    return (hi << 16) | lo;
  }
};

inline bool starts_with(std::span<const unsigned char> bytes, const char* magic, std::size_t n) {
  return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

}  // namespace shellfrag::imaging
