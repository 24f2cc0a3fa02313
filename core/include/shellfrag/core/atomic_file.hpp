#pragma once
// Write-to-temporary-then-rename, so that a crash or an error never leaves a half-written
// result under the final name.
//
//   AtomicFile out(final_path);        // picks "<dir>/.tmp-<host>~<pid>-<n>-<name>" beside it
//   write_everything(out.temp_path());
//   out.commit();                      // rename(2): atomic within one file system
//
// If commit() is never reached (exception, early return) the destructor removes the
// temporary file; so does SIGINT, SIGTERM or SIGHUP (handlers installed with the first
// AtomicFile where the signal had its default action; the process then dies of the signal).
// The final file, if it existed before, is untouched until commit(). A final name that is an
// existing folder is an InputError at construction.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

namespace shellfrag {

// A process killed by SIGKILL (or a power cut) cannot remove its temporaries. Removes those of
// `folder` that a process of this host wrote and that no longer exists; temporaries of live
// processes and of other hosts (a shared folder) stay. Returns how many were removed.
std::size_t remove_dead_writers_temporaries(const std::filesystem::path& folder);

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] const std::filesystem::path& temp_path() const { return temp_; }
  [[nodiscard]] const std::filesystem::path& final_path() const { return final_; }

  // Flushes the temporary file to disk and renames it to the final name.
  // Throws InputError (naming the final path) if that fails.
  void commit();

  // Commits several files all or nothing (report.html with report.json, a run file with its
  // sidecar): all are flushed first, then renamed; when a rename fails, the files renamed
  // before it are put back as they were (an earlier result restored, a new one removed).
  // A crash between two renames can still leave a mix; readers that need the pair check both.
  static void commit_together(std::span<AtomicFile* const> files);

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
  int slot_ = -1;  // in the table of temporaries removed on a signal; -1 none
};

// The whole of `text` into `path` through an AtomicFile: the old file or the new one, never a
// part. InputError naming the path when it cannot be written.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace shellfrag
