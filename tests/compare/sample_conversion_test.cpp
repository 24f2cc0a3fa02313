#include "shellfrag/compare/sample_conversion.hpp"

#include <gtest/gtest.h>

#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

std::string provenance_of(const MassSample& sample, const std::string& key) {
  for (const auto& [k, v] : sample.provenance) {
    if (k == key) return v;
  }
  return "(absent)";
}

std::string usage_error_of(const SampleConversion& c) {
  return testing::error_message_of<UsageError>([&] { convert_sample(c); });
}

// A conversion of the sample 1, 2, 3, written to a.txt in `dir`, to `output` in `dir`.
SampleConversion conversion_of_a_small_sample(const testing::TempDir& dir, const std::string& output) {
  testing::write_file(dir / "a.txt", "1\n2\n3\n");
  SampleConversion c;
  c.input = (dir / "a.txt").string();
  c.output = (dir / output).string();
  return c;
}

TEST(SampleConversion, AddsTheMetadataAndKeepsTheChainOfConversions) {
  testing::TempDir dir;
  SampleConversion c = conversion_of_a_small_sample(dir, "b.csv");
  c.unit = "mm2";
  c.total_mass = 10;
  c.resolution_limit = 0.5;
  c.provenance = {"lab=Stuttgart", "command=overridden"};
  c.command = "shellfrag convert a.txt -o b.csv";
  const ConvertedSample written = convert_sample(c);
  EXPECT_EQ(written.format, SampleFormat::csv);
  EXPECT_EQ(written.masses, 3u);
  const MassSample b = read_mass_sample(dir / "b.csv").sample;
  EXPECT_EQ(b.unit, "mm2");
  EXPECT_EQ(b.total_mass, 10);
  EXPECT_EQ(b.resolution_limit, 0.5);
  EXPECT_EQ(provenance_of(b, "converted_from"), c.input + " (text)");
  EXPECT_EQ(provenance_of(b, "lab"), "Stuttgart");
  EXPECT_EQ(provenance_of(b, "command"), "overridden");  // --provenance comes last

  SampleConversion again;
  again.input = c.output;
  again.output = (dir / "c.txt").string();
  convert_sample(again);
  const MassSample back = read_mass_sample(dir / "c.txt").sample;
  EXPECT_EQ(provenance_of(back, "converted_from"), c.output + " (csv) <- " + c.input + " (text)");
  EXPECT_EQ(back.masses, (std::vector<double>{1, 2, 3}));
}

TEST(SampleConversion, RefusesValuesThatContradictTheSample) {
  testing::TempDir dir;
  SampleConversion c = conversion_of_a_small_sample(dir, "b.txt");
  c.total_mass = 5;
  EXPECT_EQ(usage_error_of(c),
            "--total-mass 5: must be finite and at least the sum of the masses in " + c.input + " (6)");
  c.total_mass.reset();
  c.resolution_limit = -1;
  EXPECT_EQ(usage_error_of(c), "--resolution-limit -1: must be finite and >= 0");
  c.resolution_limit.reset();
  c.provenance = {"=x"};
  EXPECT_EQ(usage_error_of(c), "--provenance '=x': expected key=value");
  EXPECT_FALSE(std::filesystem::exists(dir / "b.txt"));
  c.provenance.clear();
  c.output = c.input;
  EXPECT_THROW(convert_sample(c), UsageError);  // would overwrite its input
}

TEST(SampleConversion, SetProvenanceReplacesInPlace) {
  Provenance p{{"a", "1"}, {"b", "2"}};
  set_provenance(p, "a", "3");
  set_provenance(p, "c", "4");
  EXPECT_EQ(p, (Provenance{{"a", "3"}, {"b", "2"}, {"c", "4"}}));
}

}  // namespace
}  // namespace shellfrag
