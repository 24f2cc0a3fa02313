#include "shellfrag/core/file_guards.hpp"

#include <cctype>
#include <string>
#include <system_error>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

std::string kind_of(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::fifo:
      return "a FIFO";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "not a plain file";
  }
}

// One spelling per file: absolute, normalised, links resolved where the path exists.
std::filesystem::path identity(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path resolved = std::filesystem::weakly_canonical(p, ec);
  if (ec) resolved = std::filesystem::absolute(p, ec).lexically_normal();
  return resolved;
}

}  // namespace

void require_regular_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || status.type() == std::filesystem::file_type::not_found) {
    throw InputError(path.string() + ": no such file");
  }
  if (status.type() != std::filesystem::file_type::regular) {
    throw InputError(path.string() + ": not a regular file (" + kind_of(status.type()) + ")");
  }
}

void require_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  for (std::filesystem::path p = dir; !p.empty(); p = p.parent_path()) {
    const auto status = std::filesystem::status(p, ec);
    if (status.type() == std::filesystem::file_type::not_found) {
      if (p == p.parent_path()) break;
      continue;
    }
    if (status.type() != std::filesystem::file_type::directory) {
      throw InputError(p.string() + ": exists and is not a folder" + (p == dir ? "" : " (above " + dir.string() + ")"));
    }
    break;
  }
}

void refuse_overwriting_inputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const NamedPath& out = outputs[k];
    if (out.path.empty()) continue;
    const std::filesystem::path id = identity(out.path);
    for (const NamedPath& in : inputs) {
      if (!in.path.empty() && identity(in.path) == id) {
        throw UsageError(out.option + " " + out.path.string() + ": is the input " + in.path.string() + " (" +
                         in.option + "); choose another output, nothing was written");
      }
    }
    for (std::size_t m = 0; m < k; ++m) {
      if (!outputs[m].path.empty() && identity(outputs[m].path) == id) {
        throw UsageError(out.option + " " + out.path.string() + ": is also the output of " + outputs[m].option +
                         "; give each output its own file");
      }
    }
  }
}

void require_output_extension(const std::filesystem::path& path, std::string_view named_as, std::string_view what,
                              std::initializer_list<std::string_view> extensions) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string listed;
  for (const std::string_view e : extensions) {
    if (ext == e) return;
    listed += (listed.empty() ? "" : " or ") + std::string(e);
  }
  throw UsageError(std::string(named_as) + " " + path.string() + ": " + std::string(what) + "; use the extension " +
                   listed);
}

}  // namespace shellfrag
