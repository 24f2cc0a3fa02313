#pragma once
// Private to compare/src: plain-text and CSV codecs (see mass_sample_io.hpp for the formats).
#include <filesystem>
#include <string>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/atomic_file.hpp"

namespace shellfrag {

enum class TextLayout { one_per_line, csv };

SampleFile read_text_sample(const std::filesystem::path& path, TextLayout layout, const std::string& csv_column);

// Writes to out.temp_path(); messages name out.final_path(). The caller commits.
void write_text_sample(const MassSample& sample, const AtomicFile& out, TextLayout layout);

}  // namespace shellfrag
