#include "h5_global_heap.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <system_error>
#include <tuple>
#include <vector>

namespace shellfrag::h5 {
namespace {

// Layout (HDF5 file format, "Global Heap"): signature "GCOL", version 1, 3 reserved bytes,
// the collection size (8 bytes with the default 8-byte lengths), then objects of a 16-byte
// header (index u16, reference count u16, 4 reserved, size u64) and their data padded to 8.
// Index 0 is the free space, whose size includes its header and is not padded. A remainder
// smaller than a header is free space too. Collections are at least 4096 bytes.
constexpr std::size_t header_size = 16;
constexpr std::size_t object_header_size = 16;
constexpr std::uint64_t min_collection_size = 4096;

std::uint64_t little_endian(const unsigned char* p, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// What is wrong with the collection at `at`, "" if it walks to its end or is no collection.
std::string collection_damage(const std::vector<unsigned char>& bytes, std::size_t at) {
  if (bytes.size() - at < header_size || bytes[at + 4] != 1) return "";
  const std::uint64_t size = little_endian(&bytes[at + 8], 8);
  if (size < min_collection_size || size > bytes.size() - at) return "";  // not a collection we can judge
  const std::size_t end = at + static_cast<std::size_t>(size);
  const std::string where = "the global heap collection at byte " + std::to_string(at);
  for (std::size_t p = at + header_size; p < end;) {
    if (end - p < object_header_size) break;  // trailing free space
    const std::uint64_t index = little_endian(&bytes[p], 2);
    const std::uint64_t object_size = little_endian(&bytes[p + 8], 8);
    // object_size is checked first: the padded size of a huge one would wrap around.
    if (object_size > end - p) return where + " holds an object that runs past its end";
    const std::uint64_t need = index > 0 ? object_header_size + ((object_size + 7) / 8) * 8 : object_size;
    if (need == 0) return where + " holds an object of size 0";
    if (need > end - p) return where + " holds an object that runs past its end";
    p += static_cast<std::size_t>(need);
  }
  return "";
}

std::string scan(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  static constexpr unsigned char signature[4] = {'G', 'C', 'O', 'L'};
  for (auto it = bytes.begin(); (it = std::search(it, bytes.end(), signature, signature + 4)) != bytes.end(); ++it) {
    const std::string damage = collection_damage(bytes, static_cast<std::size_t>(it - bytes.begin()));
    if (!damage.empty()) return damage;
  }
  return "";
}

}  // namespace

std::string global_heap_damage(const std::filesystem::path& file) {
  // One walk per version of a file: a reader asks once per string attribute.
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  const auto time = std::filesystem::last_write_time(file, ec).time_since_epoch().count();
  using Key = std::tuple<std::string, std::uintmax_t, long long>;
  static std::mutex mutex;
  static std::map<Key, std::string> walked;
  const Key key{std::filesystem::absolute(file, ec).string(), size, static_cast<long long>(time)};
  const std::lock_guard lock(mutex);
  if (const auto it = walked.find(key); it != walked.end()) return it->second;
  return walked[key] = scan(file);
}

}  // namespace shellfrag::h5
