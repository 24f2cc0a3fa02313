#pragma once
// Checks that every command makes before it reads or writes anything:
//   - an input is an existing regular file (a folder, /dev/zero or a FIFO is refused by name,
//     not read forever);
//   - no output is one of the inputs or another output of the same command (the same file
//     under any spelling: relative, absolute, through links), so that a mistyped option
//     cannot overwrite a scan, a scene or a run file, or make two outputs clobber each other.
// Both throw one-line errors naming the paths: InputError for inputs, UsageError for outputs.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace shellfrag {

// InputError "PATH: no such file" or "PATH: not a regular file (a directory|a device|...)".
void require_regular_file(const std::filesystem::path& path);

// For an output folder, checked before the work (a study of minutes used to end in "cannot
// create directory"): InputError "DIR: exists and is not a folder" when DIR or the nearest of
// its ancestors that exists is not a folder. Creates nothing.
void require_output_folder(const std::filesystem::path& dir);

// A named path of a command line: the option that gave it ("-o", "--csv", "scene") and the path.
struct NamedPath {
  std::string option;
  std::filesystem::path path;
};

// UsageError when an output is the same file as an input or as another output (empty paths
// are skipped). Compared by their absolute, normalised form with links resolved as far as
// the file exists.
void refuse_overwriting_inputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// UsageError "NAMED_AS PATH: WHAT; use the extension .h5 or .hdf5" when the output's name does
// not end in one of `extensions` (compared in any case), so that a file of one format is not
// written under another's name. named_as: "-o", "--truth", Python's "output".
void require_output_extension(const std::filesystem::path& path, std::string_view named_as, std::string_view what,
                              std::initializer_list<std::string_view> extensions);

}  // namespace shellfrag
