#include "mass_sample_text.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "mass_check.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag {
namespace {

constexpr std::string_view header_magic = "# shellfrag mass sample";

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

// The whole token must be a number; a leading '+' is accepted, as in most tools' output.
std::optional<double> parse_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc{} || end != token.data() + token.size()) return std::nullopt;
  return value;
}

// Splits one CSV line at commas outside double quotes; fields are trimmed and unquoted. A quote
// left open is an error (a quoted field across lines is not supported: it would swallow rows).
std::vector<std::string> split_csv(std::string_view line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      fields.emplace_back(trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (quoted) throw InputError(where + ": a double quote is not closed on this line");
  fields.emplace_back(trim(field));
  return fields;
}

std::string read_whole_file(const std::filesystem::path& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string() + ": read error");
  if (content.find('\0') != std::string::npos) {
    throw InputError(path.string() + ": binary data, not a text or CSV mass list");
  }
  return content;
}

// Parses a "# key: value" line of shellfrag's own header into `file`. `comment` is the text
// after '#'; the value is kept exactly as written after ": ", so that it round-trips.
void read_header_line(std::string_view comment, SampleFile& file, const std::string& where) {
  const auto colon = comment.find(':');
  if (colon == std::string_view::npos) return;
  const std::string key(trim(comment.substr(0, colon)));
  std::string_view raw_value = comment.substr(colon + 1);
  if (raw_value.starts_with(' ')) raw_value.remove_prefix(1);
  const std::string value(raw_value);
  auto metadata_number = [&] {
    const auto x = parse_number(trim(value));
    if (!x || !std::isfinite(*x) || *x < 0) {
      throw InputError(where + ": header value '" + value + "' of '" + key + "' must be a finite number >= 0");
    }
    return *x;
  };
  if (key == "written_by") {
    file.written_by = value;
  } else if (key == "unit") {
    file.sample.unit = value;
  } else if (key == "total_mass") {
    file.sample.total_mass = metadata_number();
    file.total_mass_stated = true;
  } else if (key == "resolution_limit") {
    file.sample.resolution_limit = metadata_number();
  } else if (key.starts_with("provenance.")) {
    file.sample.provenance.emplace_back(key.substr(11), value);
  }
}

}  // namespace

SampleFile read_text_sample(const std::filesystem::path& path, TextLayout layout, const std::string& csv_column) {
  const std::string name = path.string();
  std::string content = read_whole_file(path);
  std::string_view rest(content);
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // UTF-8 byte-order mark

  SampleFile file;
  file.format = layout == TextLayout::csv ? SampleFormat::csv : SampleFormat::text;
  bool own_header = false;
  bool seen_data = false;                 // a data (or CSV header) line has been read
  std::size_t header_fields = 0;          // fields of the CSV header row
  std::optional<std::size_t> mass_index;  // CSV: column of the masses
  std::size_t line_number = 0;
  while (!rest.empty()) {
    const auto newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest = newline == std::string_view::npos ? std::string_view{} : rest.substr(newline + 1);
    ++line_number;
    const std::string where = name + ":" + std::to_string(line_number);

    if (line.ends_with('\r')) line.remove_suffix(1);
    std::string_view body = trim(line);
    if (body.starts_with('#')) {
      if (line_number == 1 && body == header_magic) {
        own_header = true;
      } else if (own_header && !seen_data) {
        read_header_line(line.substr(line.find('#') + 1), file, where);
      }
      continue;
    }
    if (layout == TextLayout::one_per_line) body = trim(body.substr(0, body.find('#')));
    if (body.empty()) continue;

    std::string_view token = body;
    std::vector<std::string> fields;
    if (layout == TextLayout::csv) {
      fields = split_csv(body, where);
      if (!mass_index) {  // the header row
        for (std::size_t i = 0; i < fields.size(); ++i) {
          if (lowercase(fields[i]) != lowercase(csv_column)) continue;
          // Two columns of that name: which one holds the masses is a guess (it was the last).
          if (mass_index) throw InputError(where + ": the header row names the '" + csv_column + "' column twice");
          mass_index = i;
        }
        header_fields = fields.size();
        if (!mass_index) {
          std::string list;
          for (const auto& f : fields) list += (list.empty() ? "'" : ", '") + f + "'";
          throw InputError(where + ": no column named '" + csv_column + "' in the header row (columns: " + list + ")");
        }
        seen_data = true;
        continue;
      }
      // A row of another width is a shifted row (an unquoted comma, a lost field): its mass
      // field would be another column's value.
      if (fields.size() != header_fields) {
        throw InputError(where + ": row has " + std::to_string(fields.size()) + " fields, the header row " +
                         std::to_string(header_fields) + " (the '" + csv_column + "' column is field " +
                         std::to_string(*mass_index + 1) + ")");
      }
      token = fields[*mass_index];
      if (token.empty()) throw InputError(where + ": empty '" + csv_column + "' field");
    }
    seen_data = true;
    const auto mass = parse_number(token);
    if (!mass) {
      throw InputError(where + ": '" + std::string(token) + "' is not a number" +
                       (layout == TextLayout::one_per_line ? " (expected one mass per line)" : ""));
    }
    const std::string problem = mass_problem(*mass);
    if (!problem.empty()) throw InputError(where + ": " + std::string(token) + " " + problem);
    file.sample.masses.push_back(*mass);
  }
  if (layout == TextLayout::csv && !mass_index) {
    throw InputError(name + ": no header row; a CSV mass list needs a header naming the '" + csv_column + "' column");
  }
  if (!file.total_mass_stated) file.sample.total_mass = sum_of_masses(file.sample.masses);
  validate(file.sample, name);  // the header's total against the masses, provenance keys
  return file;
}

void write_text_sample(const MassSample& sample, const AtomicFile& file, TextLayout layout) {
  const std::string name = file.final_path().string();
  errno = 0;
  std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(name + ": cannot open for writing" + errno_reason());
  std::string text;
  text.reserve(sample.masses.size() * 12 + 512);
  text += std::string(header_magic) + "\n";
  text += "# written_by: " + written_by() + "\n";
  text += "# unit: " + sample.unit + "\n";
  text += "# total_mass: " + shortest_decimal(sample.total_mass) + "\n";
  text += "# resolution_limit: " + shortest_decimal(sample.resolution_limit) + "\n";
  for (const auto& [key, value] : sample.provenance) text += "# provenance." + key + ": " + value + "\n";
  text += layout == TextLayout::csv ? "mass\n" : "# one mass per line\n";
  char buffer[32];
  for (const double m : sample.masses) {
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, m);
    text.append(buffer, end);
    text += '\n';
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw InputError(name + ": write failed" + errno_reason());
}

}  // namespace shellfrag
