#include "shellfrag/imaging/image_inputs.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <string_view>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::imaging {

namespace {

// The extensions a folder's image files have (compared in lower case).
constexpr std::array<std::string_view, 6> image_extensions{".png", ".tif", ".tiff", ".jpg", ".jpeg", ".bmp"};

std::string image_extension_list() {
  std::string list;
  for (const auto ext : image_extensions) list += (list.empty() ? "" : " ") + std::string(ext);
  return list;
}

}  // namespace

bool has_image_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return std::find(image_extensions.begin(), image_extensions.end(), ext) != image_extensions.end();
}

ImageInputs collect_image_inputs(const std::vector<std::string>& arguments) {
  ImageInputs inputs;
  for (const std::string& argument : arguments) {
    const std::filesystem::path path(argument);
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      std::vector<std::filesystem::path> found;
      std::size_t skipped = 0;
      for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file(ec) && name.front() != '.' && has_image_extension(entry.path())) {
          found.push_back(entry.path());
        } else {
          ++skipped;
        }
      }
      if (ec) throw InputError(argument + ": cannot list folder (" + ec.message() + ")");
      if (found.empty()) throw InputError(argument + ": folder holds no image (" + image_extension_list() + ")");
      std::sort(found.begin(), found.end(),
                [](const auto& a, const auto& b) { return a.filename().string() < b.filename().string(); });
      inputs.files.insert(inputs.files.end(), found.begin(), found.end());
      if (skipped > 0) {
        inputs.notes.push_back("skipped " + std::to_string(skipped) + " non-image entr" + (skipped == 1 ? "y" : "ies") +
                               " in " + argument);
      }
    } else if (std::filesystem::exists(path, ec)) {
      inputs.files.push_back(path);
    } else {
      throw InputError(argument + ": no such image file or folder");
    }
  }
  std::set<std::filesystem::path> seen;
  for (const auto& file : inputs.files) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(file, ec);
    if (!seen.insert(ec ? file : canonical).second) {
      throw InputError(file.string() + ": image given twice (its fragments would be counted twice)");
    }
  }
  return inputs;
}

}  // namespace shellfrag::imaging
