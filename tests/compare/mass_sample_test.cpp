#include "shellfrag/compare/mass_sample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

MassSample valid_sample() { return {{1.0, 2.0, 3.0}, "px", 10.0, 1.0, {{"source", "test"}}}; }

TEST(MassSample, ValidSamplePasses) { EXPECT_NO_THROW(validate(valid_sample(), "here")); }

TEST(MassSample, EmptySampleIsValid) { EXPECT_NO_THROW(validate(MassSample{}, "here")); }

TEST(MassSample, BadMassesAreRejectedNamingTheIndex) {
  // A subnormal value is another field's bit pattern (fuzzing: libhdf5 read one from a corrupt
  // object header), never a mass in any unit.
  for (const double bad : {-1.0, 0.0, std::nan(""), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::denorm_min(), 6.9213979e-310}) {
    MassSample s = valid_sample();
    s.masses[1] = bad;
    const std::string message = testing::error_message_of<InputError>([&] { validate(s, "file.h5"); });
    EXPECT_NE(message.find("file.h5: mass[1]"), std::string::npos) << message;
  }
}

TEST(MassSample, ASubnormalTotalMassIsRejected) {
  MassSample s;
  s.total_mass = 6.9213979e-310;  // what a corrupt file gave for an empty sample
  EXPECT_THROW(validate(s, "x"), InputError);
  s.total_mass = 0.0;
  EXPECT_NO_THROW(validate(s, "x"));
}

TEST(MassSample, TotalMassBelowTheSumOfFragmentsIsRejected) {
  MassSample s = valid_sample();
  s.total_mass = 5.9;
  EXPECT_THROW(validate(s, "x"), InputError);
  s.total_mass = 6.0;  // exactly the sum: no dust
  EXPECT_NO_THROW(validate(s, "x"));
}

TEST(MassSample, BadMetadataIsRejected) {
  MassSample s = valid_sample();
  s.resolution_limit = -1;
  EXPECT_THROW(validate(s, "x"), InputError);
  s = valid_sample();
  s.total_mass = std::nan("");
  EXPECT_THROW(validate(s, "x"), InputError);
  s = valid_sample();
  s.provenance.emplace_back("", "empty key");
  EXPECT_THROW(validate(s, "x"), InputError);
  s = valid_sample();
  s.provenance.emplace_back("key", "two\nlines");
  EXPECT_THROW(validate(s, "x"), InputError);
  s = valid_sample();
  s.unit = "px\n5";  // would inject a mass line into a text file
  EXPECT_THROW(validate(s, "x"), InputError);
  for (const std::string key : {"source", "a:b", "a/b", " lead", "trail ", " "}) {
    s = valid_sample();
    s.provenance.emplace_back(key, "v");  // "source" is there already: a duplicate
    EXPECT_THROW(validate(s, "x"), InputError) << "key '" << key << "'";
  }
}

TEST(MassSample, CompensatedSumKeepsSmallTerms) {
  std::vector<double> masses{1e16, 1.0, 1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(sum_of_masses(masses), 1e16 + 4.0);
  std::vector<double> many(1'000'000, 0.1);
  EXPECT_NEAR(sum_of_masses(many), 100000.0, 1e-9);
}

TEST(MassSample, IntegerValuedDetection) {
  EXPECT_TRUE(is_integer_valued(std::vector<double>{1, 2, 300000}));
  EXPECT_FALSE(is_integer_valued(std::vector<double>{1, 2.5}));
  EXPECT_TRUE(is_integer_valued(std::vector<double>{}));
}

}  // namespace
}  // namespace shellfrag
