#pragma once
// SHA-256 (FIPS 180-4) of bytes and of files, as lower-case hex: the checksums a report lists
// for its input files, so that a reader can tell which data a result came from.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace shellfrag {

class Sha256 {
 public:
  Sha256();
  Sha256& update(std::span<const unsigned char> bytes);
  Sha256& update(std::string_view text);
  // The digest as 64 hex digits; the object is spent afterwards (update throws std::logic_error).
  std::string hex_digest();

 private:
  void block(const unsigned char* p);
  std::array<std::uint32_t, 8> h_;
  std::array<unsigned char, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes so far
  bool finished_ = false;
};

std::string sha256_hex(std::string_view bytes);
// InputError naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace shellfrag
