#include "shellfrag/io/h5.hpp"

#include <hdf5.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "h5_global_heap.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/memory_budget.hpp"
#include "shellfrag/io/isolated_call.hpp"

namespace shellfrag::h5 {
namespace {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is carried as std::int64_t");

// HDF5 prints its error stack to stderr on every failed call; our messages replace it.
// Thread-safe HDF5 keeps this setting per thread, so every thread that calls HDF5 sets it once.
void silence_hdf5_errors() {
  // Before the library's first use: no HDF5 clean-up pass at exit. A file whose close failed
  // (disk full: the last flush fails) stays in HDF5's table, and closing it again from the
  // atexit handler crashes (segfault in H5F__close_cb) after our clear error was printed.
  // Every file is closed by its owner (File::close, Handle), so the pass has nothing else to do.
  static const bool no_atexit = [] { return H5dont_atexit() >= 0; }();
  (void)no_atexit;
  thread_local const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

std::string join(std::string_view base, std::string_view name) {
  if (name.empty()) return std::string(base);
  if (name.front() == '/') return std::string(name);
  if (base == "/") return "/" + std::string(name);
  return std::string(base) + "/" + std::string(name);
}

Handle check(hid_t id, const std::string& where, const char* what) {
  if (id < 0) throw InputError(where + ": " + what);
  return Handle(id);
}

std::vector<hsize_t> to_dims(std::span<const std::uint64_t> shape, std::size_t size, const std::string& where) {
  std::vector<hsize_t> dims =
      shape.empty() ? std::vector<hsize_t>{size} : std::vector<hsize_t>(shape.begin(), shape.end());
  std::uint64_t product = 1;
  for (auto d : dims) product *= d;
  if (product != size) {
    throw InputError(where + ": shape does not match the number of values (" + std::to_string(size) + ")");
  }
  return dims;
}

template <typename T>
void write_dataset(hid_t parent, const std::string& where, std::string_view name, std::span<const T> values,
                   std::vector<std::uint64_t> shape, hid_t file_type, hid_t memory_type) {
  const auto dims = to_dims(shape, values.size(), where);
  Handle space =
      check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), where, "cannot create dataspace");
  Handle link_props = check(H5Pcreate(H5P_LINK_CREATE), where, "cannot create property list");
  H5Pset_create_intermediate_group(link_props.id(), 1);
  const std::string n(name);
  Handle dataset =
      check(H5Dcreate2(parent, n.c_str(), file_type, space.id(), link_props.id(), H5P_DEFAULT, H5P_DEFAULT), where,
            "cannot create dataset");
  if (!values.empty() && H5Dwrite(dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw InputError(where + ": cannot write dataset");
  }
}

// The path the file of `object` was opened under (a message may name it otherwise).
std::filesystem::path opened_path(hid_t object) {
  const ssize_t length = H5Fget_name(object, nullptr, 0);
  if (length <= 0) return {};
  std::string name(static_cast<std::size_t>(length) + 1, '\0');
  H5Fget_name(object, name.data(), name.size());
  name.resize(static_cast<std::size_t>(length));
  return name;
}

template <typename T>
std::vector<T> read_dataset(hid_t parent, const std::string& where, std::string_view name, hid_t memory_type) {
  const std::string n(name);
  Handle dataset = check(H5Dopen2(parent, n.c_str(), H5P_DEFAULT), where, "no such dataset");
  Handle type = check(H5Dget_type(dataset.id()), where, "cannot read the data type");
  const H5T_class_t type_class = H5Tget_class(type.id());
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER) {
    throw InputError(where + ": dataset is not numeric");
  }
  Handle space = check(H5Dget_space(dataset.id()), where, "cannot read the dataspace");
  const hssize_t count = H5Sget_simple_extent_npoints(space.id());
  if (count < 0) throw InputError(where + ": cannot read the dataset size");
  // A compressed or corrupt dataset can claim far more values than its file holds.
  require_memory(static_cast<double>(count) * sizeof(T), where + ": a dataset of " + std::to_string(count) + " values");
  std::vector<T> values;
  try {
    values.resize(static_cast<std::size_t>(count));
  } catch (const std::exception&) {  // bad_alloc, length_error: a corrupt dataspace
    throw InputError(where + ": dataset claims " + std::to_string(count) + " values (corrupt?)");
  }
  if (count > 0 && H5Dread(dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw InputError(where + ": cannot read dataset (file truncated or corrupt?)");
  }
  return values;
}

// The callback of H5Literate and H5Aiterate2 that collects each name visited into the
// std::vector<std::string> at `names`.
template <typename Info>
herr_t append_name(hid_t, const char* name, const Info*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

Handle::Handle(std::int64_t id) : id_(id) {}
Handle::Handle(Handle&& other) noexcept : id_(other.id_) { other.id_ = -1; }
Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    Handle old(std::move(*this));
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE:
      H5Fclose(id_);
      break;
    case H5I_GROUP:
      H5Gclose(id_);
      break;
    case H5I_DATASET:
      H5Dclose(id_);
      break;
    case H5I_DATASPACE:
      H5Sclose(id_);
      break;
    case H5I_DATATYPE:
      H5Tclose(id_);
      break;
    case H5I_ATTR:
      H5Aclose(id_);
      break;
    case H5I_GENPROP_LST:
      H5Pclose(id_);
      break;
    default:
      break;
  }
}

Group::Group(std::shared_ptr<Handle> file, Handle self, std::string file_name, std::string path)
    : file_(std::move(file)), self_(std::move(self)), file_name_(std::move(file_name)), path_(std::move(path)) {}

std::string Group::where(std::string_view name) const { return file_name_ + ":" + join(path_, name); }

bool Group::has(std::string_view name) const {
  // Walk the path one link at a time: H5Lexists fails (rather than returning false) when an
  // intermediate link is missing.
  const std::string full(name);
  if (full.empty()) return false;
  std::size_t start = full.front() == '/' ? 1 : 0;
  const hid_t base = full.front() == '/' ? file_->id() : self_.id();
  while (start <= full.size()) {
    const std::size_t slash = full.find('/', start);
    const std::string prefix = full.substr(0, slash);
    if (H5Lexists(base, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

Group Group::open_group(std::string_view name) const {
  const std::string n(name);
  if (!has(name)) throw InputError(where(name) + ": no such group");
  Handle group = check(H5Gopen2(self_.id(), n.c_str(), H5P_DEFAULT), where(name), "not a group");
  return Group(file_, std::move(group), file_name_, join(path_, name));
}

Group Group::create_group(std::string_view name) {
  const std::string n(name);
  Handle link_props = check(H5Pcreate(H5P_LINK_CREATE), where(name), "cannot create property list");
  H5Pset_create_intermediate_group(link_props.id(), 1);
  Handle group_props = check(H5Pcreate(H5P_GROUP_CREATE), where(name), "cannot create property list");
  H5Pset_attr_creation_order(group_props.id(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  Handle group = check(H5Gcreate2(self_.id(), n.c_str(), link_props.id(), group_props.id(), H5P_DEFAULT), where(name),
                       "cannot create group");
  return Group(file_, std::move(group), file_name_, join(path_, name));
}

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  H5Literate(self_.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, append_name<H5L_info_t>, &names);
  return names;
}

void Group::write(std::string_view name, std::span<const double> values, std::vector<std::uint64_t> shape) {
  write_dataset(self_.id(), where(name), name, values, std::move(shape), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void Group::write(std::string_view name, std::span<const std::int64_t> values, std::vector<std::uint64_t> shape) {
  write_dataset(self_.id(), where(name), name, values, std::move(shape), H5T_STD_I64LE, H5T_NATIVE_INT64);
}

std::vector<double> Group::read_doubles(std::string_view name) const {
  return read_dataset<double>(self_.id(), where(name), name, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> Group::read_int64(std::string_view name) const {
  return read_dataset<std::int64_t>(self_.id(), where(name), name, H5T_NATIVE_INT64);
}

std::vector<std::uint64_t> Group::shape(std::string_view name) const {
  const std::string n(name);
  Handle dataset = check(H5Dopen2(self_.id(), n.c_str(), H5P_DEFAULT), where(name), "no such dataset");
  Handle space = check(H5Dget_space(dataset.id()), where(name), "cannot read the dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw InputError(where(name) + ": cannot read the dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

void Group::set_attribute(std::string_view name, std::string_view value) {
  const std::string n(name);
  // Fixed-length, null-terminated UTF-8 (size = length + 1), as h5dump's own test files.
  Handle type = check(H5Tcopy(H5T_C_S1), where(), "cannot create string type");
  H5Tset_size(type.id(), value.size() + 1);
  H5Tset_strpad(type.id(), H5T_STR_NULLTERM);
  H5Tset_cset(type.id(), H5T_CSET_UTF8);
  Handle space = check(H5Screate(H5S_SCALAR), where(), "cannot create dataspace");
  if (H5Aexists(self_.id(), n.c_str()) > 0) H5Adelete(self_.id(), n.c_str());
  Handle attribute = check(H5Acreate2(self_.id(), n.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                           where() + "@" + n, "cannot create attribute");
  const std::string buffer(value);  // provides the terminating null
  if (H5Awrite(attribute.id(), type.id(), buffer.c_str()) < 0) {
    throw InputError(where() + "@" + n + ": cannot write attribute");
  }
}

namespace {
template <typename T>
void set_number_attribute(hid_t object, const std::string& where, const std::string& name, T value, hid_t file_type,
                          hid_t memory_type) {
  Handle space = check(H5Screate(H5S_SCALAR), where, "cannot create dataspace");
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle attribute = check(H5Acreate2(object, name.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                           where + "@" + name, "cannot create attribute");
  if (H5Awrite(attribute.id(), memory_type, &value) < 0) {
    throw InputError(where + "@" + name + ": cannot write attribute");
  }
}
}  // namespace

void Group::set_attribute(std::string_view name, double value) {
  set_number_attribute(self_.id(), where(), std::string(name), value, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void Group::set_attribute(std::string_view name, std::int64_t value) {
  set_number_attribute(self_.id(), where(), std::string(name), value, H5T_STD_I64LE, H5T_NATIVE_INT64);
}

void Group::set_attribute(std::string_view name, std::span<const std::int64_t> values) {
  const std::string n(name);
  const hsize_t dims[1] = {values.size()};
  Handle space = check(H5Screate_simple(1, dims, nullptr), where(), "cannot create dataspace");
  if (H5Aexists(self_.id(), n.c_str()) > 0) H5Adelete(self_.id(), n.c_str());
  Handle attribute = check(H5Acreate2(self_.id(), n.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                           where() + "@" + n, "cannot create attribute");
  if (H5Awrite(attribute.id(), H5T_NATIVE_INT64, values.data()) < 0) {
    throw InputError(where() + "@" + n + ": cannot write attribute");
  }
}

std::optional<std::vector<std::int64_t>> Group::int64_attribute_values(std::string_view name) const {
  if (!has_attribute(name)) return std::nullopt;
  const std::string n(name);
  const std::string at = where() + "@" + n;
  Handle attribute = check(H5Aopen(self_.id(), n.c_str(), H5P_DEFAULT), at, "cannot open attribute");
  Handle type = check(H5Aget_type(attribute.id()), at, "cannot read the attribute type");
  if (H5Tget_class(type.id()) != H5T_INTEGER) throw InputError(at + ": not an integer attribute");
  Handle space = check(H5Aget_space(attribute.id()), at, "cannot read the attribute dataspace");
  const hssize_t count = H5Sget_simple_extent_npoints(space.id());
  if (count < 0) throw InputError(at + ": cannot read the attribute dataspace");
  std::vector<std::int64_t> values(static_cast<std::size_t>(count));
  if (count > 0 && H5Aread(attribute.id(), H5T_NATIVE_INT64, values.data()) < 0) {
    throw InputError(at + ": cannot read attribute");
  }
  return values;
}

bool Group::has_attribute(std::string_view name) const {
  const std::string n(name);
  return H5Aexists(self_.id(), n.c_str()) > 0;
}

std::optional<std::string> Group::string_attribute(std::string_view name) const {
  if (!has_attribute(name)) return std::nullopt;
  const std::string n(name);
  const std::string at = where() + "@" + n;
  Handle attribute = check(H5Aopen(self_.id(), n.c_str(), H5P_DEFAULT), at, "cannot open attribute");
  Handle type = check(H5Aget_type(attribute.id()), at, "cannot read attribute type");
  Handle space = check(H5Aget_space(attribute.id()), at, "cannot read attribute dataspace");
  if (H5Tget_class(type.id()) != H5T_STRING || H5Sget_simple_extent_npoints(space.id()) != 1) {
    throw InputError(at + ": attribute is not a single string");
  }
  if (H5Tis_variable_str(type.id()) > 0) {
    if (const std::string damage = global_heap_damage(opened_path(self_.id())); !damage.empty()) {
      throw InputError(at + ": corrupt file: " + damage);
    }
    Handle memory_type = check(H5Tcopy(H5T_C_S1), at, "cannot create string type");
    H5Tset_size(memory_type.id(), H5T_VARIABLE);
    // The file's character set (h5py writes UTF-8): HDF5 converts no string between sets.
    H5Tset_cset(memory_type.id(), H5Tget_cset(type.id()));
    // In a child process (isolated_call.hpp): libhdf5 crashes on a corrupt string descriptor.
    return run_isolated(
        [&] {
          char* text = nullptr;
          if (H5Aread(attribute.id(), memory_type.id(), &text) < 0) throw InputError(at + ": cannot read attribute");
          std::string value = text != nullptr ? text : "";
          H5free_memory(text);
          return value;
        },
        at + ": cannot read attribute");
  }
  const std::size_t size = H5Tget_size(type.id());
  std::string buffer(size, '\0');
  if (size > 0 && H5Aread(attribute.id(), type.id(), buffer.data()) < 0) {
    throw InputError(at + ": cannot read attribute");
  }
  buffer.resize(std::strlen(buffer.c_str()));  // strip null padding / terminator
  if (H5Tget_strpad(type.id()) == H5T_STR_SPACEPAD) buffer.erase(buffer.find_last_not_of(' ') + 1);
  return buffer;
}

std::optional<double> Group::number_attribute(std::string_view name) const {
  if (!has_attribute(name)) return std::nullopt;
  const std::string n(name);
  const std::string at = where() + "@" + n;
  Handle attribute = check(H5Aopen(self_.id(), n.c_str(), H5P_DEFAULT), at, "cannot open attribute");
  Handle type = check(H5Aget_type(attribute.id()), at, "cannot read attribute type");
  const H5T_class_t type_class = H5Tget_class(type.id());
  Handle space = check(H5Aget_space(attribute.id()), at, "cannot read attribute dataspace");
  if ((type_class != H5T_FLOAT && type_class != H5T_INTEGER) || H5Sget_simple_extent_npoints(space.id()) != 1) {
    throw InputError(at + ": attribute is not a single number");
  }
  double value = 0.0;
  if (H5Aread(attribute.id(), H5T_NATIVE_DOUBLE, &value) < 0) throw InputError(at + ": cannot read attribute");
  return value;
}

std::vector<std::string> Group::attribute_names() const {
  std::vector<std::string> names;
  // Creation order where the group tracks it (groups we create do), else name order.
  hid_t props = H5Gget_create_plist(self_.id());
  unsigned flags = 0;
  if (props >= 0) {
    H5Pget_attr_creation_order(props, &flags);
    H5Pclose(props);
  }
  const H5_index_t index = (flags & H5P_CRT_ORDER_INDEXED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  H5Aiterate2(self_.id(), index, H5_ITER_INC, nullptr, append_name<H5A_info_t>, &names);
  return names;
}

File File::create(const std::filesystem::path& path, std::string display_name) {
  silence_hdf5_errors();
  if (display_name.empty()) display_name = path.string();
  Handle props = check(H5Pcreate(H5P_FILE_CREATE), display_name, "cannot create property list");
  H5Pset_attr_creation_order(props.id(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  errno = 0;
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, props.id(), H5P_DEFAULT);
  if (id < 0) {
    throw InputError(display_name + ": cannot create HDF5 file" + errno_reason());
  }
  auto file = std::make_shared<Handle>(id);
  Handle root = check(H5Gopen2(id, "/", H5P_DEFAULT), display_name, "cannot open root group");
  return File(std::move(file), std::move(root), display_name, "/");
}

File File::open_read(const std::filesystem::path& path) {
  silence_hdf5_errors();
  require_regular_file(path);
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path.string() + ": not an HDF5 file (or its header is corrupt)");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path.string() + ": cannot open HDF5 file (truncated or corrupt?)");
  auto file = std::make_shared<Handle>(id);
  Handle root = check(H5Gopen2(id, "/", H5P_DEFAULT), path.string(), "cannot open root group (corrupt?)");
  return File(std::move(file), std::move(root), path.string(), "/");
}

void File::close() {
  if (!file_ || !file_->valid()) return;
  self_ = Handle();  // the root group
  const bool flushed = H5Fflush(file_->id(), H5F_SCOPE_GLOBAL) >= 0;
  const std::int64_t id = file_->release();  // closed here, with its result checked
  file_.reset();
  const bool closed = H5Fclose(id) >= 0;
  if (!flushed || !closed) throw InputError(file_name_ + ": writing the HDF5 file failed (disk full or I/O error?)");
}

std::int64_t open_identifier_count() {
  hsize_t dataspaces = 0, datatypes = 0, property_lists = 0;
  H5Inmembers(H5I_DATASPACE, &dataspaces);
  H5Inmembers(H5I_DATATYPE, &datatypes);
  H5Inmembers(H5I_GENPROP_LST, &property_lists);
  return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) +
         static_cast<std::int64_t>(dataspaces + datatypes + property_lists);
}

bool has_hdf5_signature(const std::filesystem::path& path) {
  static constexpr std::array<char, 8> signature = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  // A regular file only (a device such as /dev/zero seeks and reads forever), and offsets
  // inside it.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  const auto size = static_cast<std::streamoff>(std::filesystem::file_size(path, ec));
  if (ec) return false;
  std::ifstream in(path, std::ios::binary);
  std::array<char, 8> head{};
  for (std::streamoff offset = 0; offset + 8 <= size && in.seekg(offset) && in.read(head.data(), head.size());
       offset = offset ? 2 * offset : 512) {
    if (head == signature) return true;
  }
  return false;
}

}  // namespace shellfrag::h5
