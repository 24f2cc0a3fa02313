#pragma once
// The outputs of a command that writes several files into a folder (numerics, criticality,
// report):
// each is written to its temporary name as it is made, and all are renamed together at the
// end (AtomicFile::commit_together), so that a failure (a full disk at the third file) leaves
// none of them, and the folder is removed again when this command made it and it stays empty.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"

namespace shellfrag {

class OutputFiles {
 public:
  // Creates `folder` if it does not exist (InputError when it cannot, or when it is a file).
  explicit OutputFiles(std::filesystem::path folder) : folder_(std::move(folder)) {
    require_output_folder(folder_);
    std::error_code ec;
    made_folder_ = !std::filesystem::exists(folder_, ec);
    std::filesystem::create_directories(folder_, ec);
    if (ec || !std::filesystem::is_directory(folder_)) {
      throw InputError(folder_.string() + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
    }
  }
  ~OutputFiles() {
    if (committed_) return;
    files_.clear();  // removes the temporaries
    std::error_code ec;
    if (made_folder_) std::filesystem::remove(folder_, ec);  // only if empty
  }
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }

  // Writes `text` to the temporary of folder/name.
  void add(const std::string& name, const std::string& text) {
    files_.push_back(std::make_unique<AtomicFile>(folder_ / name));
    std::ofstream out(files_.back()->temp_path(), std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError((folder_ / name).string() + ": cannot write" + errno_reason());
  }

  // Renames every file into place, all or none.
  void commit() {
    std::vector<AtomicFile*> all;
    for (auto& f : files_) all.push_back(f.get());
    AtomicFile::commit_together(all);
    committed_ = true;
  }

 private:
  std::filesystem::path folder_;
  bool made_folder_ = false;
  bool committed_ = false;
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace shellfrag
