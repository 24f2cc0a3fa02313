// End-to-end tests of the real command line: build/shellfrag run as a user runs it.
#include <gtest/gtest.h>

#include <string>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

TEST(Cli, HelpListsTheSubcommands) {
  const Result r = shellfrag("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.out, "\n  info ")) << r.out;
  EXPECT_TRUE(contains(r.out, "\n  convert ")) << r.out;
}

TEST(Cli, VersionPrintsVersionAndCommit) {
  const Result r = shellfrag("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.out, "shellfrag 0.")) << r.out;
  EXPECT_TRUE(contains(r.out, "(commit ")) << r.out;
}

TEST(Cli, UsageErrorsExitWithTwoAndSuggestTheNearestName) {
  Result r = shellfrag("infoo x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "unknown subcommand 'infoo' (did you mean 'info'?)")) << r.err;

  r = shellfrag("info --grop /x file.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "unknown option '--grop' (did you mean '--group'?)")) << r.err;

  r = shellfrag("");
  EXPECT_EQ(r.exit_code, 2);
  r = shellfrag("info");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "file is required")) << r.err;
  // One line.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Cli, RepeatableOptionsTakeOneValueEach) {
  testing::TempDir dir;
  testing::write_file(dir / "p.txt", "1\n2\n3\n");
  // The input after a repeatable option stays the input.
  const Result r =
      shellfrag("convert --provenance a=b --provenance c=d " + q(dir / "p.txt") + " -o " + q(dir / "p.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto file = read_mass_sample(dir / "p.h5");
  EXPECT_EQ(file.sample.masses.size(), 3u);
  bool found = false;
  for (const auto& [key, value] : file.sample.provenance) found = found || (key == "c" && value == "d");
  EXPECT_TRUE(found);
}

TEST(Cli, InputErrorsExitWithOneNamingTheFile) {
  testing::TempDir dir;
  Result r = shellfrag("info " + q(dir / "absent.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "absent.h5: no such file")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  testing::write_file(dir / "bad.txt", "1\n2\n-3\n");
  r = shellfrag("convert " + q(dir / "bad.txt") + " -o " + q(dir / "out.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "bad.txt:3: -3 is not a mass")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.h5"));
  EXPECT_EQ(dir.entry_count(), 1u);  // no half-written output either
}

TEST(Cli, UnknownOutputExtensionIsAUsageErrorAndWritesNothing) {
  testing::TempDir dir;
  testing::write_file(dir / "m.txt", "1\n2\n");
  const Result r = shellfrag("convert " + q(dir / "m.txt") + " -o " + q(dir / "out.xlsx"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "out.xlsx")) << r.err;
  EXPECT_EQ(dir.entry_count(), 1u);
}

TEST(Cli, TotalMassBelowTheSumIsAUsageErrorNamingTheOption) {
  testing::TempDir dir;
  testing::write_file(dir / "m.txt", "10\n20\n");
  const Result r = shellfrag("convert " + q(dir / "m.txt") + " -o " + q(dir / "m.h5") + " --total-mass 25");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--total-mass 25: must be finite and at least the sum of the masses")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.h5"));
}

TEST(Cli, ImagesAreDescribedAndADamagedOneFailsInOneLine) {
  testing::TempDir dir;
  imaging::GreyImage image{64, 48, 8, 1, std::vector<std::uint16_t>(64 * 48, 200)};
  imaging::write_grey_image(image, dir / "scan.png");
  Result r = shellfrag("info " + q(dir / "scan.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "kind: image, 64 x 48 px, 8-bit, grey")) << r.out;
  EXPECT_EQ(r.err, "");

  const std::string bytes = testing::read_file(dir / "scan.png");
  testing::write_file(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  r = shellfrag("info " + q(dir / "cut.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "cut.png: cannot decode image")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // no "libpng error" line
}

TEST(Cli, ConvertChainAndInfoReadEveryFormat) {
  testing::TempDir dir;
  testing::write_file(dir / "pieces.txt", "# pixel counts\n12\n5\n300\n7\n");
  Result r = shellfrag("convert " + q(dir / "pieces.txt") + " -o " + q(dir / "a.h5") +
                       " --unit px --total-mass 400 --resolution-limit 5 --provenance eggs=12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = shellfrag("convert " + q(dir / "a.h5") + " -o " + q(dir / "b.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = shellfrag("convert " + q(dir / "b.csv") + " -o " + q(dir / "c.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  for (const auto& [name, kind] : std::vector<std::pair<std::string, std::string>>{
           {"a.h5", "(hdf5, group /fragments)"}, {"b.csv", "(csv)"}, {"c.txt", "(text)"}}) {
    r = shellfrag("info " + q(dir / name));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "kind: fragment-mass sample " + kind)) << r.out;
    EXPECT_TRUE(contains(r.out, "count: 4\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "unit: px\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "total mass: 400 px\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "resolution limit: 5 px\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "masses: min 5, median 9.5, max 300, sum 324 (81% of total)")) << r.out;
    EXPECT_TRUE(contains(r.out, "integers (discrete data)")) << r.out;
    EXPECT_TRUE(contains(r.out, "eggs: 12")) << r.out;
    EXPECT_TRUE(contains(r.out, "written by: shellfrag ")) << r.out;
  }
  // The command that wrote the file is in its provenance, quoted so that a shell can re-run it.
  EXPECT_TRUE(contains(r.out, "command: shellfrag convert '" + (dir / "b.csv").string() + "' -o '" +
                                  (dir / "c.txt").string() + "'\n") ||
              contains(r.out, "command: shellfrag convert " + (dir / "b.csv").string() + " -o " +
                                  (dir / "c.txt").string() + "\n"))
      << r.out;
  // The conversion chain is kept in the provenance.
  EXPECT_TRUE(contains(r.out, "b.csv (csv) <- " + (dir / "a.h5").string() + " (hdf5) <- ")) << r.out;
  const SampleFile last = read_mass_sample(dir / "c.txt");
  EXPECT_EQ(last.sample.masses, (std::vector<double>{12, 5, 300, 7}));
}

TEST(Cli, RecordedCommandIsQuotedForTheShell) {
  testing::TempDir dir;
  testing::write_file(dir / "m.txt", "1\n2\n");
  ASSERT_EQ(
      shellfrag("convert " + q(dir / "m.txt") + " -o " + q(dir / "my file.h5") + " --provenance \"it's=x\"").exit_code,
      0);
  const Result r = shellfrag("info " + q(dir / "my file.h5"));
  EXPECT_TRUE(contains(r.out, " -o '" + (dir / "my file.h5").string() + "' --provenance 'it'\\''s=x'\n")) << r.out;
}

TEST(Cli, InfoOnAForeignListSaysWhatIsAssumed) {
  testing::TempDir dir;
  testing::write_file(dir / "m.txt", "1.5\n2.5\n");
  const Result r = shellfrag("info " + q(dir / "m.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "written by: (another tool)")) << r.out;
  EXPECT_TRUE(contains(r.out, "unit: (not stated)")) << r.out;
  EXPECT_TRUE(contains(r.out, "total mass: 4 (not stated in the file: sum of the masses)")) << r.out;
  EXPECT_TRUE(contains(r.out, "real (continuous data)")) << r.out;
}

TEST(Cli, InfoOnACorruptHdf5FileFailsCleanly) {
  testing::TempDir dir;
  testing::write_file(dir / "x.txt", "1\n2\n3\n");
  ASSERT_EQ(shellfrag("convert " + q(dir / "x.txt") + " -o " + q(dir / "x.h5")).exit_code, 0);
  const std::string bytes = testing::read_file(dir / "x.h5");
  testing::write_file(dir / "cut.h5", bytes.substr(0, bytes.size() / 2));
  const Result r = shellfrag("info " + q(dir / "cut.h5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "cut.h5")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Cli, BundledDemoDataReads) {
  const Result r = shellfrag(std::string("info '") + SHELLFRAG_SOURCE_DIR + "/data/samples/synthetic-impact-px.txt'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "unit: px")) << r.out;
  EXPECT_TRUE(contains(r.out, "origin: synthetic")) << r.out;
}

}  // namespace
}  // namespace shellfrag
