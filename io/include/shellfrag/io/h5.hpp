#pragma once
// A small RAII layer over the HDF5 C API: files, groups, 1-D and 2-D datasets, attributes.
// hdf5.h stays inside io/src; the other modules read and write their HDF5 files (run files,
// experiment files) through this header. Every failure throws InputError naming the file and
// the object path, never prints HDF5's error stack.
//
// Datasets are row-major; a 2-D dataset of shape (rows, cols) is passed as a flat span of
// rows * cols values.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shellfrag::h5 {

// An open HDF5 identifier, closed by the destructor with the close call matching its kind.
class Handle {
 public:
  Handle() = default;
  explicit Handle(std::int64_t id);  // takes ownership; id < 0 means empty
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  [[nodiscard]] std::int64_t id() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }
  // Gives up ownership without closing; the caller closes (and can check the result).
  [[nodiscard]] std::int64_t release() {
    const std::int64_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  std::int64_t id_ = -1;
};

// A file or a group: anything that holds datasets, groups and attributes.
class Group {
 public:
  [[nodiscard]] const std::string& file_name() const { return file_name_; }
  [[nodiscard]] const std::string& path() const { return path_; }  // "/" or "/a/b"

  // Child access. `name` may be a relative path ("a/b").
  [[nodiscard]] bool has(std::string_view name) const;
  [[nodiscard]] Group open_group(std::string_view name) const;
  Group create_group(std::string_view name);  // attribute creation order is tracked
  [[nodiscard]] std::vector<std::string> children() const;

  // Datasets of float64 or int64. `shape` = {n} or {rows, cols}; span size must match.
  void write(std::string_view name, std::span<const double> values, std::vector<std::uint64_t> shape = {});
  void write(std::string_view name, std::span<const std::int64_t> values, std::vector<std::uint64_t> shape = {});
  [[nodiscard]] std::vector<double> read_doubles(std::string_view name) const;  // any numeric type
  [[nodiscard]] std::vector<std::int64_t> read_int64(std::string_view name) const;
  [[nodiscard]] std::vector<std::uint64_t> shape(std::string_view name) const;

  // Attributes on this group.
  void set_attribute(std::string_view name, std::string_view value);
  void set_attribute(std::string_view name, double value);
  void set_attribute(std::string_view name, std::int64_t value);
  // A 1-D int64 array attribute (H5MD's `version` = [1, 1]).
  void set_attribute(std::string_view name, std::span<const std::int64_t> values);
  [[nodiscard]] bool has_attribute(std::string_view name) const;
  // nullopt when absent; InputError when present with another type.
  [[nodiscard]] std::optional<std::string> string_attribute(std::string_view name) const;
  [[nodiscard]] std::optional<double> number_attribute(std::string_view name) const;
  // The values of an integer attribute (scalar or 1-D); nullopt when absent.
  [[nodiscard]] std::optional<std::vector<std::int64_t>> int64_attribute_values(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> attribute_names() const;  // in creation order when tracked

 protected:
  Group(std::shared_ptr<Handle> file, Handle self, std::string file_name, std::string path);
  [[nodiscard]] std::string where(std::string_view name = {}) const;  // "f.h5:/a/b" for messages

  std::shared_ptr<Handle> file_;  // keeps the file open while any group of it lives
  Handle self_;
  std::string file_name_;
  std::string path_;
};

class File : public Group {
 public:
  // Creates (truncates) `path`. Write results through AtomicFile: create its temp_path() and
  // pass the final path as `display_name`, so that messages name the file the user asked for.
  static File create(const std::filesystem::path& path, std::string display_name = {});
  // Opens read-only. InputError when missing, not HDF5, truncated or corrupt.
  static File open_read(const std::filesystem::path& path);
  // Flushes and closes the file; throws InputError if that fails (disk full, I/O error), so
  // that a writer never renames a file whose last writes were lost. Close every Group of
  // the file before. Further use of the File is an error.
  void close();

 private:
  using Group::Group;
};

// Number of HDF5 identifiers open in this process: objects in files (files, groups,
// datasets, attributes) plus dataspaces, datatypes and property lists (the library keeps
// some of the last two for itself, so compare counts before and after). For leak tests.
std::int64_t open_identifier_count();

// True when the file carries the HDF5 signature where HDF5 looks for it: at offset 0, or
// after a user block at 512, 1024, 2048, ... bytes (cheap sniff, no HDF5 call).
bool has_hdf5_signature(const std::filesystem::path& path);

}  // namespace shellfrag::h5
