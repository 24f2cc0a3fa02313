#include "shellfrag/io/h5.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <vector>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag::h5 {
namespace {

TEST(H5, DatasetsAttributesAndGroupsRoundTrip) {
  testing::TempDir dir;
  const auto path = dir / "t.h5";
  {
    File file = File::create(path);
    file.set_attribute("title", std::string_view("shell"));
    Group g = file.create_group("a/b");
    const std::vector<double> xs{1.5, -2.0, 3.25, 4, 5, 6};
    g.write("x", std::span<const double>(xs), {2, 3});
    const std::vector<std::int64_t> ids{7, 8, 9};
    g.write("ids", std::span<const std::int64_t>(ids));
    g.set_attribute("z_first", 1.0);
    g.set_attribute("a_second", std::int64_t{42});
    g.set_attribute("m_third", std::string_view(""));
  }
  const File file = File::open_read(path);
  EXPECT_EQ(file.string_attribute("title"), "shell");
  EXPECT_TRUE(file.has("a/b/x"));
  EXPECT_TRUE(file.has("/a/b"));
  EXPECT_FALSE(file.has("a/c/x"));  // missing intermediate group: false, not an error
  const Group g = file.open_group("a/b");
  EXPECT_EQ(g.path(), "/a/b");
  EXPECT_EQ(g.shape("x"), (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(g.read_doubles("x"), (std::vector<double>{1.5, -2.0, 3.25, 4, 5, 6}));
  EXPECT_EQ(g.read_int64("ids"), (std::vector<std::int64_t>{7, 8, 9}));
  EXPECT_EQ(g.read_doubles("ids"), (std::vector<double>{7, 8, 9}));  // converted on read
  EXPECT_EQ(g.number_attribute("a_second"), 42.0);
  EXPECT_EQ(g.string_attribute("m_third"), "");
  EXPECT_FALSE(g.number_attribute("absent").has_value());
  // Creation order, not name order.
  EXPECT_EQ(g.attribute_names(), (std::vector<std::string>{"z_first", "a_second", "m_third"}));
  EXPECT_EQ(file.children(), (std::vector<std::string>{"a"}));
}

TEST(H5, Int64ArrayAttributesRoundTrip) {
  testing::TempDir dir;
  const auto path = dir / "v.h5";
  {
    File file = File::create(path);
    const std::vector<std::int64_t> version{1, 1};
    file.set_attribute("version", std::span<const std::int64_t>(version));
    file.set_attribute("scalar", std::int64_t{-5});
    file.set_attribute("real", 2.5);
  }
  const File file = File::open_read(path);
  EXPECT_EQ(file.int64_attribute_values("version"), (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(file.int64_attribute_values("scalar"), (std::vector<std::int64_t>{-5}));
  EXPECT_FALSE(file.int64_attribute_values("absent").has_value());
  EXPECT_THROW((void)file.int64_attribute_values("real"), InputError);
}

TEST(H5, ShapeMismatchIsRejected) {
  testing::TempDir dir;
  File file = File::create(dir / "t.h5");
  const std::vector<double> xs{1, 2, 3};
  EXPECT_THROW(file.write("x", std::span<const double>(xs), {2, 2}), InputError);
}

TEST(H5, WrongAttributeTypeIsAnInputError) {
  testing::TempDir dir;
  {
    File file = File::create(dir / "t.h5");
    file.set_attribute("n", 3.0);
    file.set_attribute("s", std::string_view("text"));
  }
  const File file = File::open_read(dir / "t.h5");
  EXPECT_THROW((void)file.string_attribute("n"), InputError);
  EXPECT_THROW((void)file.number_attribute("s"), InputError);
}

// What h5py writes for `d.attrs['unit'] = 'g'`: a variable-length UTF-8 string. HDF5 converts
// no string between character sets, so it must be read in its own (it was refused).
TEST(H5, VariableLengthUtf8StringAttributesAsH5pyWritesThemAreRead) {
  testing::TempDir dir;
  const std::string path = (dir / "py.h5").string();
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t group = H5Gcreate2(file, "fragments", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(group, "unit", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = "\xC2\xB5g";  // "µg"
    ASSERT_GE(H5Awrite(attribute, type, &text), 0);
    const double masses[] = {1.0, 2.0, 3.0};
    const hsize_t n = 3;
    const hid_t data_space = H5Screate_simple(1, &n, nullptr);
    const hid_t data = H5Dcreate2(group, "mass", H5T_IEEE_F64LE, data_space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, masses), 0);
    H5Dclose(data);
    H5Sclose(data_space);
    H5Aclose(attribute);
    H5Sclose(space);
    H5Tclose(type);
    H5Gclose(group);
    H5Fclose(file);
  }
  const File file = File::open_read(path);
  EXPECT_EQ(file.open_group("fragments").string_attribute("unit"), "\xC2\xB5g");
  const SampleFile sample = read_mass_sample(path);
  EXPECT_EQ(sample.sample.unit, "\xC2\xB5g");
  EXPECT_EQ(sample.sample.masses.size(), 3u);
}

// Found by fuzz_mass_sample_hdf5: libhdf5 1.10 loops forever on a global heap object of size
// 0 while it reads a variable-length string. The reader walks the collections first.
TEST(H5, AGlobalHeapThatWouldHangLibhdf5IsRefused) {
  testing::TempDir dir;
  const std::string path = (dir / "py.h5").string();
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(file, "unit", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = "g";
    ASSERT_GE(H5Awrite(attribute, type, &text), 0);
    H5Aclose(attribute);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
  }
  EXPECT_EQ(File::open_read(path).string_attribute("unit"), "g");  // intact: read as before
  // The first object of the collection becomes free space (index 0) of size 0.
  std::string bytes = testing::read_file(path);
  const auto at = bytes.find("GCOL");
  ASSERT_NE(at, std::string::npos);
  for (std::size_t k = 0; k < 16; ++k) bytes[at + 16 + k] = '\0';
  testing::write_file(path, bytes);
  const std::string message =
      testing::error_message_of<InputError>([&] { (void)File::open_read(path).string_attribute("unit"); });
  EXPECT_NE(message.find("py.h5:/@unit: corrupt file: the global heap collection at byte " + std::to_string(at) +
                         " holds an object of size 0"),
            std::string::npos)
      << message;
}

// Found by fuzz_mass_sample_hdf5 (the files are its inputs): a variable-length string whose
// heap index is corrupt crashed libhdf5 (SIGSEGV in H5HG_read), one whose length is corrupt made
// it allocate 4 GiB for 20 s. The read runs in a child process: a one-line error, no crash.
// The child's address-space limit makes the 4 GiB read fail at once; the sanitizer build has no
// such limit (ASan reserves terabytes), and there the child may instead reach its 30 s alarm on a
// busy machine: that is the other contained outcome, also an error naming the file.
TEST(H5, CorruptVariableLengthStringsAreErrorsNotCrashes) {
  for (const char* name : {"vlen-index-crash.h5", "vlen-length-4gib.h5"}) {
    SCOPED_TRACE(name);
    const auto path = std::filesystem::path(SHELLFRAG_SOURCE_DIR) / "tests/data/hostile" / name;
    const std::string message = testing::error_message_of<InputError>([&] { (void)read_mass_sample(path); });
    const std::string what = message;
    const bool refused = what.find(std::string(name) + ":/fragments@unit: cannot read attribute") != std::string::npos;
    const bool timed_out = what.find(std::string(name) + ": libhdf5 took more than 30 s on it") != std::string::npos;
    EXPECT_TRUE(refused || (timed_out && std::string(name) == "vlen-length-4gib.h5")) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);  // nothing left open in this process
  }
}

TEST(H5, MissingAndNonHdf5FilesAreInputErrorsNamingTheFile) {
  testing::TempDir dir;
  testing::write_file(dir / "text.h5", "not hdf5 at all\n");
  for (const auto& path : {dir / "missing.h5", dir / "text.h5"}) {
    const std::string message = testing::error_message_of<InputError>([&] { (void)File::open_read(path); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  }
  EXPECT_FALSE(has_hdf5_signature(dir / "text.h5"));
  EXPECT_FALSE(has_hdf5_signature(dir / "missing.h5"));
}

TEST(H5, NoHandleOutlivesItsOwner) {
  testing::TempDir dir;
  MassSample sample{{1, 2, 3}, "px", 6, 1, {{"k", "v"}}};
  write_mass_sample(sample, dir / "s.h5", SampleFormat::hdf5);  // the library's own ids now exist
  const std::int64_t before = open_identifier_count();
  write_mass_sample(sample, dir / "s.h5", SampleFormat::hdf5);
  EXPECT_EQ(open_identifier_count(), before) << "after a write";
  (void)read_mass_sample(dir / "s.h5");
  EXPECT_EQ(open_identifier_count(), before) << "after a read";
  SampleReadOptions elsewhere;
  elsewhere.hdf5_group = "/none";
  EXPECT_THROW((void)read_mass_sample(dir / "s.h5", elsewhere), InputError);
  EXPECT_EQ(open_identifier_count(), before) << "after a failed read";
  const std::string bytes = testing::read_file(dir / "s.h5");
  testing::write_file(dir / "cut.h5", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW((void)read_mass_sample(dir / "cut.h5"), InputError);
  EXPECT_EQ(open_identifier_count(), before) << "after reading a truncated file";
  {
    File file = File::create(dir / "open.h5");
    Group group = file.create_group("g");
    EXPECT_GT(open_identifier_count(), before);  // the count does see open objects
  }
  EXPECT_EQ(open_identifier_count(), before) << "after File and Group went out of scope";
}

TEST(H5, EmptyNameIsNotAChild) {
  testing::TempDir dir;
  File file = File::create(dir / "t.h5");
  EXPECT_FALSE(file.has(""));
}

TEST(H5, SignatureAfterAUserBlockIsRecognised) {
  testing::TempDir dir;
  { File file = File::create(dir / "plain.h5"); }
  const std::string bytes = testing::read_file(dir / "plain.h5");
  testing::write_file(dir / "padded.h5", std::string(512, '\0') + bytes);
  EXPECT_TRUE(has_hdf5_signature(dir / "plain.h5"));
  EXPECT_TRUE(has_hdf5_signature(dir / "padded.h5"));
}

}  // namespace
}  // namespace shellfrag::h5
