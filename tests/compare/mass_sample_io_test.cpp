#include "shellfrag/compare/mass_sample_io.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <random>
#include <string>
#include <tuple>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/io/h5.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using testing::TempDir;
using testing::write_file;

// The InputError message reading `path` gives, or "(no error)" when it reads fine.
std::string read_error(const std::filesystem::path& path, const SampleReadOptions& options = {}) {
  return testing::error_message_of<InputError>([&] { read_mass_sample(path, options); });
}

// Writes each case's content to `path` and expects reading it to fail with a message that
// contains the case's expected text.
void expect_read_errors(const std::filesystem::path& path,
                        const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [content, expected] : cases) {
    write_file(path, content);
    const std::string message = read_error(path);
    EXPECT_NE(message.find(expected), std::string::npos) << "content: " << content << "\nmessage: " << message;
  }
}

std::string extension(SampleFormat format) {
  switch (format) {
    case SampleFormat::hdf5:
      return ".h5";
    case SampleFormat::csv:
      return ".csv";
    case SampleFormat::text:
      return ".txt";
  }
  return "";
}

// Masses spread over 30 decades, so that the round trip must be exact, not 6-digit.
MassSample sample_of_size(std::size_t n) {
  std::mt19937_64 engine(n);
  std::uniform_real_distribution<double> exponent(-15.0, 15.0);
  MassSample s;
  s.unit = "kg";
  for (std::size_t i = 0; i < n; ++i) s.masses.push_back(std::pow(10.0, exponent(engine)));
  s.total_mass = sum_of_masses(s.masses) * 1.25 + 1.0;
  s.resolution_limit = n > 0 ? s.masses.front() * 0.5 : 0.0;
  s.provenance = {{"source", "round-trip test"},
                  {"seed", std::to_string(n)},
                  {"a key", "value: with colon"},
                  {"padded", "  blanks kept  "},
                  {"empty", ""}};
  return s;
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<SampleFormat, std::size_t>> {};

TEST_P(RoundTrip, EveryFormatGivesBackTheWholeSample) {
  const auto [format, size] = GetParam();
  TempDir dir;
  const auto path = dir / ("sample" + extension(format));
  const MassSample original = sample_of_size(size);
  write_mass_sample(original, path, format);
  EXPECT_EQ(dir.entry_count(), 1u);  // no temporary file left behind
  const SampleFile back = read_mass_sample(path);
  EXPECT_EQ(back.format, format);
  EXPECT_TRUE(back.total_mass_stated);
  EXPECT_NE(back.written_by.find("shellfrag"), std::string::npos);
  EXPECT_EQ(back.sample.masses.size(), original.masses.size());
  EXPECT_EQ(back.sample, original);  // exact: every double, unit, limits, provenance in order
}

INSTANTIATE_TEST_SUITE_P(FormatsAndSizes, RoundTrip,
                         ::testing::Combine(::testing::Values(SampleFormat::hdf5, SampleFormat::text,
                                                              SampleFormat::csv),
                                            ::testing::Values(std::size_t{0}, std::size_t{1}, std::size_t{1'000'000})),
                         [](const auto& info) {
                           return std::string(format_name(std::get<0>(info.param))) + "_" +
                                  std::to_string(std::get<1>(info.param));
                         });

TEST(TextFormat, ForeignListWithCommentsBlankLinesAndCrlf) {
  TempDir dir;
  write_file(dir / "m.txt", "\xEF\xBB\xBF# masses from some scanner\r\n12\r\n\r\n  +3.5e2  # a comment\r\n7\r\n");
  const SampleFile file = read_mass_sample(dir / "m.txt");
  EXPECT_EQ(file.format, SampleFormat::text);
  EXPECT_EQ(file.sample.masses, (std::vector<double>{12, 350, 7}));
  EXPECT_EQ(file.sample.unit, "");
  EXPECT_FALSE(file.total_mass_stated);
  EXPECT_DOUBLE_EQ(file.sample.total_mass, 369.0);
  EXPECT_EQ(file.sample.resolution_limit, 0.0);
  EXPECT_EQ(file.written_by, "");
}

TEST(TextFormat, BadEntriesAreRejectedNamingTheLine) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"1\n2\nnan\n", "m.txt:3: nan is not a finite number"},
      {"1\n-4\n", "m.txt:2: -4 is not a mass"},
      {"0\n", "m.txt:1: 0 is not a mass"},
      {"1\ninf\n", "m.txt:2: inf is not a finite number"},
      {"# header\n1\nabc\n", "m.txt:3: 'abc' is not a number"},
      {"1 2\n", "m.txt:1: '1 2' is not a number (expected one mass per line)"},
      {"1e999\n", "m.txt:1: '1e999' is not a number"},
  };
  expect_read_errors(dir / "m.txt", cases);
}

TEST(TextFormat, BadHeaderValuesAreRejectedNamingTheLine) {
  TempDir dir;
  const std::string magic = "# shellfrag mass sample\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {magic + "# total_mass: -5\n1\n", "m.txt:2: header value '-5' of 'total_mass' must be a finite number >= 0"},
      {magic + "# unit: px\n# resolution_limit: nan\n1\n", "m.txt:3: header value 'nan' of 'resolution_limit'"},
      {magic + "# total_mass: 2\n1\n5\n", "m.txt: total_mass = 2 is less than the sum of the fragment masses (6)"},
      {magic + "# provenance.k: a\n# provenance.k: b\n1\n", "m.txt: provenance key 'k' appears twice"},
  };
  expect_read_errors(dir / "m.txt", cases);
}

TEST(TextFormat, HeaderLinesOfForeignFilesAreJustComments) {
  TempDir dir;
  write_file(dir / "m.txt", "# total_mass: -5\n# unit: whatever\n3\n");  // no shellfrag header line
  const SampleFile file = read_mass_sample(dir / "m.txt");
  EXPECT_EQ(file.sample.unit, "");
  EXPECT_FALSE(file.total_mass_stated);
}

TEST(TextFormat, BinaryDataIsRejected) {
  TempDir dir;
  write_file(dir / "m.txt", std::string("1\n\0\x01\x02", 5));
  EXPECT_NE(read_error(dir / "m.txt").find("binary data"), std::string::npos);
}

TEST(TextFormat, EmptyFileIsAnEmptySample) {
  TempDir dir;
  write_file(dir / "m.txt", "");
  EXPECT_TRUE(read_mass_sample(dir / "m.txt").sample.masses.empty());
}

TEST(CsvFormat, MassColumnIsFoundAmongOthers) {
  TempDir dir;
  write_file(dir / "f.csv",
             "# fragment table\nimage,label,\"Mass\",note\nscan1.png,1,120,\"big, cracked\"\nscan1.png,2,  7 ,x\n");
  const SampleFile file = read_mass_sample(dir / "f.csv");
  EXPECT_EQ(file.format, SampleFormat::csv);
  EXPECT_EQ(file.sample.masses, (std::vector<double>{120, 7}));
}

TEST(CsvFormat, AnotherColumnCanBeChosen) {
  TempDir dir;
  write_file(dir / "f.csv", "label,area_px\n1,40\n2,9\n");
  SampleReadOptions options;
  options.csv_column = "area_px";
  EXPECT_EQ(read_mass_sample(dir / "f.csv", options).sample.masses, (std::vector<double>{40, 9}));
}

TEST(CsvFormat, BadFilesAreRejectedWithAClearMessage) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"label,area\n1,2\n", "f.csv:1: no column named 'mass' in the header row (columns: 'label', 'area')"},
      {"label,mass\n1\n", "f.csv:2: row has 1 fields"},
      {"mass,mass\n1,2\n", "f.csv:1: the header row names the 'mass' column twice"},
      {"name,mass\na,5,9\n", "f.csv:2: row has 3 fields, the header row 2"},
      {"label,mass\n1,\n", "f.csv:2: empty 'mass' field"},
      {"mass\n3\n-2\n", "f.csv:3: -2 is not a mass"},
      {"mass\nNaN\n", "f.csv:2: NaN is not a finite number"},
      {"# only comments\n", "f.csv: no header row"},
  };
  expect_read_errors(dir / "f.csv", cases);
}

class Hdf5Damage : public ::testing::Test {
 protected:
  void SetUp() override {
    write_mass_sample(sample_of_size(100'000), good_, SampleFormat::hdf5);
    bytes_ = testing::read_file(good_);
  }
  TempDir dir_;
  std::filesystem::path good_ = dir_ / "good.h5";
  std::filesystem::path bad_ = dir_ / "bad.h5";
  std::string bytes_;
};

TEST_F(Hdf5Damage, TruncatedFileIsRejectedNamingTheFile) {
  for (const double fraction : {0.0, 0.001, 0.5, 0.99}) {
    write_file(bad_, bytes_.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(bytes_.size()))));
    const std::string message = read_error(bad_);
    EXPECT_NE(message.find("bad.h5"), std::string::npos) << "kept " << fraction << ": '" << message << "'";
  }
}

TEST_F(Hdf5Damage, CorruptBytesAreRejectedCleanly) {
  // Overwrite the superblock, then (separately) the object headers after it.
  for (const std::size_t offset : {std::size_t{0}, std::size_t{8}, std::size_t{96}, std::size_t{800}}) {
    std::string damaged = bytes_;
    for (std::size_t i = offset; i < offset + 64 && i < damaged.size(); ++i) damaged[i] = static_cast<char>(0xA5);
    write_file(bad_, damaged);
    const std::string message = read_error(bad_);
    EXPECT_NE(message.find("bad.h5"), std::string::npos) << "offset " << offset << ": '" << message << "'";
  }
}

TEST_F(Hdf5Damage, MissingGroupOrDatasetIsNamed) {
  SampleReadOptions options;
  options.hdf5_group = "/elsewhere";
  EXPECT_NE(read_error(good_, options).find("no group '/elsewhere'"), std::string::npos);
  {
    h5::File file = h5::File::create(bad_);
    file.create_group("fragments").set_attribute("unit", std::string_view("px"));
  }
  EXPECT_NE(read_error(bad_).find("no dataset 'mass'"), std::string::npos) << read_error(bad_);
}

TEST(Hdf5Format, ForeignFileWithIntegerMassesAndNoAttributes) {
  TempDir dir;
  const std::vector<std::int64_t> pixels{5, 17, 300};
  {
    h5::File file = h5::File::create(dir / "other.h5");
    file.create_group("fragments").write("mass", std::span<const std::int64_t>(pixels));
  }
  const SampleFile back = read_mass_sample(dir / "other.h5");
  EXPECT_EQ(back.sample.masses, (std::vector<double>{5, 17, 300}));
  EXPECT_FALSE(back.total_mass_stated);
  EXPECT_DOUBLE_EQ(back.sample.total_mass, 322.0);
  EXPECT_EQ(back.written_by, "");
}

// Another tool's layout: an array of strings where a single string is expected must be an
// error, not a buffer overflow; space-padded strings lose their padding.
TEST(Hdf5Format, ForeignStringAttributesAreReadSafely) {
  TempDir dir;
  const auto path = dir / "foreign.h5";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t group = H5Gcreate2(file, "fragments", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = 3;
    const double masses[3] = {1, 2, 3};
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t dataset = H5Dcreate2(group, "mass", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, masses);
    const hid_t padded = H5Tcopy(H5T_C_S1);
    H5Tset_size(padded, 8);
    H5Tset_strpad(padded, H5T_STR_SPACEPAD);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const hid_t unit = H5Acreate2(group, "unit", padded, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(unit, padded, "px      ");
    const hid_t text = H5Tcopy(H5T_C_S1);
    H5Tset_size(text, H5T_VARIABLE);
    const hid_t pair = H5Screate_simple(1, &n, nullptr);
    const hid_t root = H5Gopen2(file, "/", H5P_DEFAULT);
    const hid_t by = H5Acreate2(root, "written_by", text, pair, H5P_DEFAULT, H5P_DEFAULT);
    const char* names[3] = {"a", "b", "c"};
    H5Awrite(by, text, names);
    for (const hid_t id : {by, root, pair, text, unit, scalar, padded, dataset, space}) H5Idec_ref(id);
    H5Gclose(group);
    H5Fclose(file);
  }
  const h5::File file = h5::File::open_read(path);
  EXPECT_EQ(file.open_group("fragments").string_attribute("unit"), "px");
  EXPECT_THROW((void)file.string_attribute("written_by"), InputError);
  EXPECT_THROW((void)read_mass_sample(path), InputError);  // written_by is an array: said so, no crash
}

TEST(Hdf5Format, NegativeMassInsideTheFileIsNamedByIndex) {
  TempDir dir;
  const std::vector<double> masses{1.0, -2.0};
  {
    h5::File file = h5::File::create(dir / "neg.h5");
    file.create_group("fragments").write("mass", std::span<const double>(masses));
  }
  EXPECT_NE(read_error(dir / "neg.h5").find("neg.h5:/fragments/mass[1] = -2 is not a mass"), std::string::npos)
      << read_error(dir / "neg.h5");
}

TEST(Hdf5Format, SampleCanSitInAnotherGroup) {
  TempDir dir;
  const MassSample s = sample_of_size(10);
  write_mass_sample(s, dir / "x.h5", SampleFormat::hdf5, "/experiment/pooled");
  SampleReadOptions options;
  options.hdf5_group = "/experiment/pooled";
  EXPECT_EQ(read_mass_sample(dir / "x.h5", options).sample, s);
}

TEST(Formats, OutputFormatFollowsTheExtension) {
  EXPECT_EQ(output_format_for("a.h5"), SampleFormat::hdf5);
  EXPECT_EQ(output_format_for("a.HDF5"), SampleFormat::hdf5);
  EXPECT_EQ(output_format_for("dir/a.csv"), SampleFormat::csv);
  EXPECT_EQ(output_format_for("a.txt"), SampleFormat::text);
  EXPECT_EQ(output_format_for("a.dat"), SampleFormat::text);
  EXPECT_THROW(output_format_for("a.xlsx"), UsageError);
  EXPECT_THROW(output_format_for("noextension"), UsageError);
}

TEST(Formats, InvalidSampleIsNotWrittenAtAll) {
  TempDir dir;
  MassSample s = sample_of_size(3);
  s.masses[2] = -1.0;
  for (const auto format : {SampleFormat::hdf5, SampleFormat::text, SampleFormat::csv}) {
    EXPECT_THROW(write_mass_sample(s, dir / ("x" + extension(format)), format), InputError);
  }
  EXPECT_EQ(dir.entry_count(), 0u);
}

TEST(Formats, WriteFailuresNameTheFinalFileNotTheTemporaryOne) {
  TempDir dir;
  std::filesystem::create_directory(dir / "taken.h5");  // a directory where the result should go
  for (const auto format : {SampleFormat::hdf5, SampleFormat::text}) {
    const std::string message =
        testing::error_message_of<InputError>([&] { write_mass_sample(sample_of_size(3), dir / "taken.h5", format); });
    EXPECT_NE(message.find("taken.h5"), std::string::npos) << message;
    EXPECT_EQ(message.find(".tmp-"), std::string::npos) << message;
  }
  EXPECT_EQ(dir.entry_count(), 1u);  // only the directory: the temporary files are gone
}

TEST(Formats, MissingFileIsNamed) {
  TempDir dir;
  EXPECT_NE(read_error(dir / "nothing.csv").find("nothing.csv: no such file"), std::string::npos);
}

}  // namespace
}  // namespace shellfrag
