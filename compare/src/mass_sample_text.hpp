#pragma once
// Private to compare/src: plain-text and CSV codecs (see mass_sample_io.hpp for the formats).
#include <filesystem>
#include <string>

#include "shellfrag/compare/mass_sample_io.hpp"

namespace shellfrag {

enum class TextLayout { one_per_line, csv };

SampleFile read_text_sample(const std::filesystem::path& path, TextLayout layout, const std::string& csv_column);

// Writes to `path` as is (the caller provides the temporary name).
void write_text_sample(const MassSample& sample, const std::filesystem::path& path, TextLayout layout);

}  // namespace shellfrag
