#include "shellfrag/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

std::filesystem::path temporary_name_beside(const std::filesystem::path& final_path) {
  static std::atomic<unsigned> counter{0};
  // Same directory as the final file, so that rename(2) stays within one file system.
  // Hidden (leading dot) so that a half-written file does not look like a result; the final
  // name stays at the end, so that tools choosing a format by extension (OpenCV) still can.
  const std::string name =
      ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + final_path.filename().string();
  return final_path.parent_path() / name;
}

// fsync the file so that after rename the final name never refers to unwritten data.
// Throws InputError naming `final_path` (the name the user knows) with the system's reason.
void flush_to_disk(const std::filesystem::path& path, const std::filesystem::path& final_path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw InputError(final_path.string() + ": the finished temporary file cannot be opened" + errno_reason());
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  ::close(fd);
  if (!synced) {
    throw InputError(final_path.string() + ": flushing to disk failed: " + std::strerror(sync_errno));
  }
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)), temp_(temporary_name_beside(final_)) {
  const auto dir = final_.parent_path().empty() ? std::filesystem::path(".") : final_.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(final_.string() + ": cannot write here, directory '" + dir.string() + "' does not exist");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void AtomicFile::commit() {
  flush_to_disk(temp_, final_);
  if (::rename(temp_.c_str(), final_.c_str()) != 0) {
    throw InputError(final_.string() + ": cannot rename the finished temporary file into place" + errno_reason());
  }
  committed_ = true;
}

}  // namespace shellfrag
