#include "shellfrag/core/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

// This machine's name as it goes into a temporary's name: letters, digits, '-' and '.' only
// (anything else becomes '_'), so that the name parses back (remove_dead_writers_temporaries).
const std::string& host_tag() {
  static const std::string tag = [] {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return std::string("host");
    std::string t(name);
    for (char& c : t) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
    }
    return t;
  }();
  return tag;
}

std::filesystem::path temporary_name_beside(const std::filesystem::path& final_path) {
  static std::atomic<unsigned> counter{0};
  // Same directory as the final file, so that rename(2) stays within one file system.
  // Hidden (leading dot) so that a half-written file does not look like a result; the final
  // name stays at the end, so that tools choosing a format by extension (OpenCV) still can.
  // The host and process id tell whose it is: remove_dead_writers_temporaries() removes only
  // those of this host's processes that no longer exist (sweep shards may share a folder
  // across machines).
  const std::string name = ".tmp-" + host_tag() + "~" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                           "-" + final_path.filename().string();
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

// The temporaries alive in this process, so that SIGINT, SIGTERM and SIGHUP remove them
// before the process dies of the signal (Ctrl-C during a write left a .tmp-* file behind).
// Async-signal-safe: fixed slots of C strings, unlink(2) in the handler. More files at once
// than slots are still removed by their destructors, just not on a signal.
constexpr std::size_t kSlots = 64;
std::array<std::atomic<char*>, kSlots> live_temporaries{};

extern "C" void remove_temporaries_and_die(int signal_number) {
  for (auto& slot : live_temporaries) {
    if (char* path = slot.load()) ::unlink(path);
  }
  ::signal(signal_number, SIG_DFL);  // then die of the signal, as without us
  ::raise(signal_number);
}

void install_signal_handlers() {
  static const bool installed = [] {
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) ::signal(s, remove_temporaries_and_die);
    }
    return true;
  }();
  (void)installed;
}

int register_temporary(const std::filesystem::path& path) {
  install_signal_handlers();
  char* copy = ::strdup(path.c_str());
  for (std::size_t k = 0; k < kSlots; ++k) {
    char* expected = nullptr;
    if (copy != nullptr && live_temporaries[k].compare_exchange_strong(expected, copy)) return static_cast<int>(k);
  }
  std::free(copy);
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::free(live_temporaries[static_cast<std::size_t>(slot)].exchange(nullptr));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)), temp_(temporary_name_beside(final_)) {
  const auto dir = final_.parent_path().empty() ? std::filesystem::path(".") : final_.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(final_.string() + ": cannot write here, directory '" + dir.string() + "' does not exist");
  }
  // Found now, not after the work: a folder under the final name cannot be replaced by a file
  // (run.xdmf or report.json as a folder left the first of two outputs written).
  if (std::filesystem::is_directory(final_, ec)) {
    throw InputError(final_.string() + ": is a folder, not a file name");
  }
  slot_ = register_temporary(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
  unregister_temporary(slot_);
}

void AtomicFile::commit() {
  flush_to_disk(temp_, final_);
  if (::rename(temp_.c_str(), final_.c_str()) != 0) {
    throw InputError(final_.string() + ": cannot rename the finished temporary file into place" + errno_reason());
  }
  committed_ = true;
}

void AtomicFile::commit_together(std::span<AtomicFile* const> files) {
  // Everything that can fail slowly (the data reaching the disk) happens before any rename.
  for (AtomicFile* f : files) flush_to_disk(f->temp_, f->final_);
  // A result that existed before is kept under a hard link until every rename has succeeded,
  // so that a failed rename can put the earlier ones back.
  std::vector<std::filesystem::path> backups(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto backup = temporary_name_beside(files[i]->final_);
    if (::link(files[i]->final_.c_str(), backup.c_str()) == 0) backups[i] = backup;
  }
  const auto drop_backups = [&] {
    for (const auto& b : backups) {
      if (!b.empty()) ::unlink(b.c_str());
    }
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    AtomicFile& f = *files[i];
    errno = 0;
    if (::rename(f.temp_.c_str(), f.final_.c_str()) == 0) continue;
    const std::string reason = errno_reason();
    for (std::size_t j = 0; j < i; ++j) {  // undo the renames done: old content back, or none
      if (!backups[j].empty()) {
        if (::rename(backups[j].c_str(), files[j]->final_.c_str()) == 0) backups[j].clear();
      } else {
        ::unlink(files[j]->final_.c_str());
      }
    }
    drop_backups();
    throw InputError(f.final_.string() + ": cannot rename the finished temporary file into place" + reason +
                     (i > 0 ? " (the other outputs of this command were rolled back)" : ""));
  }
  drop_backups();
  for (AtomicFile* f : files) f->committed_ = true;
}

std::size_t remove_dead_writers_temporaries(const std::filesystem::path& folder) {
  std::size_t removed = 0;
  std::error_code ec;
  const std::string prefix = ".tmp-" + host_tag() + "~";
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_regular_file(ec)) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || *end != '-' || pid == ::getpid()) continue;
    // kill(pid, 0) only asks: ESRCH means no such process (EPERM: alive, someone else's).
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    if (std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFile out(path);
  {
    std::ofstream f(out.temp_path(), std::ios::binary);
    f << text;
    f.close();
    if (!f) throw InputError(path.string() + ": cannot write" + errno_reason());
  }
  out.commit();
}

}  // namespace shellfrag
