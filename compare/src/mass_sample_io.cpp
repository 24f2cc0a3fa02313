#include "shellfrag/compare/mass_sample_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "mass_sample_text.hpp"
#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/enum_names.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/io/h5.hpp"
#include "shellfrag/io/isolated_call.hpp"

namespace shellfrag {
namespace {

std::string extension_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// A SampleFile as bytes, for the trip from the reader process to its parent: lengths and
// doubles in this machine's byte order (both ends are the same program).
class Bytes {
 public:
  void put(std::uint64_t v) { text_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(double v) { text_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(const std::string& v) {
    put(static_cast<std::uint64_t>(v.size()));
    text_ += v;
  }
  [[nodiscard]] std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T v{};
    if (bytes_.size() - at_ < sizeof v) throw std::logic_error("isolated HDF5 read: short message");
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    if (bytes_.size() - at_ < n) throw std::logic_error("isolated HDF5 read: short message");
    std::string v = bytes_.substr(at_, n);
    at_ += n;
    return v;
  }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

std::string encode(const SampleFile& f) {
  Bytes b;
  b.put(static_cast<std::uint64_t>(f.sample.masses.size()));
  for (const double m : f.sample.masses) b.put(m);
  b.put(f.sample.unit);
  b.put(f.sample.total_mass);
  b.put(f.sample.resolution_limit);
  b.put(static_cast<std::uint64_t>(f.sample.provenance.size()));
  for (const auto& [key, value] : f.sample.provenance) {
    b.put(key);
    b.put(value);
  }
  b.put(f.written_by);
  b.put(static_cast<std::uint64_t>(f.total_mass_stated));
  return b.take();
}

SampleFile decode(const std::string& bytes) {
  Reader r(bytes);
  SampleFile f;
  f.format = SampleFormat::hdf5;
  f.sample.masses.resize(r.get<std::uint64_t>());
  for (double& m : f.sample.masses) m = r.get<double>();
  f.sample.unit = r.text();
  f.sample.total_mass = r.get<double>();
  f.sample.resolution_limit = r.get<double>();
  const auto entries = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < entries; ++k) {
    std::string key = r.text();
    f.sample.provenance.emplace_back(std::move(key), r.text());
  }
  f.written_by = r.text();
  f.total_mass_stated = r.get<std::uint64_t>() != 0;
  return f;
}

SampleFile read_hdf5_sample_here(const std::filesystem::path& path, const std::string& group_path) {
  const h5::File file = h5::File::open_read(path);
  if (!file.has(group_path)) {
    std::string groups;
    for (const auto& child : file.children()) groups += (groups.empty() ? "/" : ", /") + child;
    throw InputError(path.string() + ": no group '" + group_path +
                     "' holding a mass sample (top level: " + (groups.empty() ? "empty" : groups) + ")");
  }
  SampleFile result;
  result.format = SampleFormat::hdf5;
  result.written_by = file.string_attribute("written_by").value_or("");
  result.sample = read_mass_sample(file.open_group(group_path), &result.total_mass_stated);
  return result;
}

// HDF5 files come from any tool, and libhdf5 1.10 crashes or hangs on some corrupt ones: the
// read runs in a child process (isolated_call.hpp), whose result comes back as bytes.
SampleFile read_hdf5_sample(const std::filesystem::path& path, const std::string& group_path) {
  return decode(run_isolated([&] { return encode(read_hdf5_sample_here(path, group_path)); }, path.string()));
}

void write_hdf5_sample(const MassSample& sample, const AtomicFile& out, std::string_view group_path) {
  h5::File file = h5::File::create(out.temp_path(), out.final_path().string());
  file.set_attribute("shellfrag_kind", std::string_view("mass_sample"));
  file.set_attribute("written_by", std::string_view(written_by()));
  {
    h5::Group group = file.create_group(group_path);
    write_mass_sample(group, sample);
  }
  file.close();
}

}  // namespace

std::string_view format_name(SampleFormat format) {
  constexpr EnumNames<SampleFormat, 3> names{
      {{"hdf5", SampleFormat::hdf5}, {"text", SampleFormat::text}, {"csv", SampleFormat::csv}}};
  return name_in(names, format);
}

SampleFormat output_format_for(const std::filesystem::path& path) {
  const std::string ext = extension_of(path);
  if (ext == ".h5" || ext == ".hdf5") return SampleFormat::hdf5;
  if (ext == ".csv") return SampleFormat::csv;
  if (ext == ".txt" || ext == ".dat") return SampleFormat::text;
  throw UsageError(path.string() + ": cannot tell the output format from the extension '" + ext +
                   "'; use .h5 or .hdf5 (HDF5), .csv (CSV) or .txt or .dat (plain text)");
}

SampleFormat detect_format(const std::filesystem::path& path) {
  if (h5::has_hdf5_signature(path)) return SampleFormat::hdf5;
  const std::string ext = extension_of(path);
  if (ext == ".h5" || ext == ".hdf5") return SampleFormat::hdf5;  // reported as corrupt by the reader
  return ext == ".csv" ? SampleFormat::csv : SampleFormat::text;
}

SampleFile read_mass_sample(const std::filesystem::path& path, const SampleReadOptions& options) {
  require_regular_file(path);
  switch (detect_format(path)) {
    case SampleFormat::hdf5:
      return read_hdf5_sample(path, options.hdf5_group);
    case SampleFormat::csv:
      return read_text_sample(path, TextLayout::csv, options.csv_column);
    case SampleFormat::text:
      return read_text_sample(path, TextLayout::one_per_line, options.csv_column);
  }
  throw InputError(path.string() + ": unknown format");
}

void write_mass_sample(const MassSample& sample, const std::filesystem::path& path, SampleFormat format,
                       std::string_view hdf5_group) {
  validate(sample, path.string());
  AtomicFile out(path);
  switch (format) {
    case SampleFormat::hdf5:
      write_hdf5_sample(sample, out, hdf5_group);
      break;
    case SampleFormat::csv:
      write_text_sample(sample, out, TextLayout::csv);
      break;
    case SampleFormat::text:
      write_text_sample(sample, out, TextLayout::one_per_line);
      break;
  }
  out.commit();
}

}  // namespace shellfrag
