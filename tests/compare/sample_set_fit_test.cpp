#include "shellfrag/compare/sample_set_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

// Three samples on disk: two power laws in kg (tau 1.5 and 2.0), one in px (tau 1.5).
struct ThreeSamples {
  testing::TempDir dir;
  std::vector<std::string> paths;
  ThreeSamples() {
    const auto write = [&](const std::string& name, double tau, const std::string& unit, std::uint64_t seed) {
      Rng rng(seed);
      MassSample s;
      s.masses = draw_sample(1500, [&] { return draw_power_law(rng, tau, 1.0); });
      s.unit = unit;
      for (const double m : s.masses) s.total_mass += m;
      const auto path = dir / name;
      write_mass_sample(s, path, SampleFormat::text);
      paths.push_back(path.string());
    };
    write("a.txt", 1.5, "kg", 1);
    write("b.txt", 2.0, "kg", 2);
    write("c.txt", 1.5, "px", 3);
  }
};

SampleSetOptions quick() {
  SampleSetOptions o;
  o.fit.bootstrap = 20;
  o.fit.gof = 0;
  o.permutations = 49;
  return o;
}

TEST(SampleSetFit, FitsEverySampleComparesEveryPairAndAveragesPerUnit) {
  const ThreeSamples files;
  const SampleSetFit fit = fit_sample_files(files.paths, quick());
  ASSERT_EQ(fit.samples.size(), 3u);
  EXPECT_NEAR(fit.samples[0].table.mle.tau, 1.5, 0.1);
  EXPECT_NEAR(fit.samples[1].table.mle.tau, 2.0, 0.1);
  ASSERT_EQ(fit.pairs.size(), 3u);
  EXPECT_EQ(fit.pairs[0].a, 0u);
  EXPECT_EQ(fit.pairs[0].b, 1u);
  EXPECT_EQ(fit.pairs[2].a, 1u);
  EXPECT_EQ(fit.pairs[2].b, 2u);
  // The tau-1.5 pair differs by less than the 1.5-against-2.0 pairs.
  EXPECT_LT(std::abs(fit.pairs[1].comparison.tau_difference), std::abs(fit.pairs[0].comparison.tau_difference));
  EXPECT_LT(fit.pairs[0].comparison.tau_difference, -0.3);
  // Only kg has two events to average.
  ASSERT_EQ(fit.averages.size(), 1u);
  EXPECT_EQ(fit.averages[0].unit, "kg");
  EXPECT_EQ(fit.averages[0].average.events, 2u);
}

TEST(SampleSetFit, TheJsonAndTheTableCarryTheSameFits) {
  const ThreeSamples files;
  SampleSetOptions o = quick();
  o.normalisation = Normalisation::mean;
  const SampleSetFit fit = fit_sample_files(files.paths, o);
  std::ostringstream text;
  JsonWriter writer(text);
  write_json(writer, fit, "shellfrag fit a b c");
  const JsonValue json = parse_json(text.str(), "fit json");
  EXPECT_EQ(json["command"].string(), "shellfrag fit a b c");
  EXPECT_EQ(json["bootstrap_replicates"].number(), 20.0);
  EXPECT_EQ(json["fits"].array().size(), 3u * fit.samples[0].table.rows.size());
  EXPECT_EQ(json["fits"].array()[0]["tau"].number(), fit.samples[0].table.mle.tau);
  EXPECT_EQ(json["comparisons"].array().size(), 3u);
  EXPECT_EQ(json["comparisons"].array()[0]["normalisation"].string(), "mean");
  EXPECT_EQ(json["moments"]["averages"].array().size(), 1u);
  EXPECT_EQ(json["log_bins"].array().size(), 3u);

  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  write_text(out, fit);
  std::fclose(out);
  const std::string table(buffer, size);
  std::free(buffer);
  EXPECT_NE(table.find("sample: " + files.paths[1] + " (1500 masses, continuous, unit kg)"), std::string::npos)
      << table;
  EXPECT_NE(table.find("averages over the 2 samples (events) in kg"), std::string::npos) << table;
  EXPECT_NE(table.find("(masses / mean mass, above"), std::string::npos) << table;
}

TEST(SampleSetFit, RefusesAnOptionByItsCallersNameAndAFileByItsName) {
  const ThreeSamples files;
  SampleSetOptions o = quick();
  o.fit.min_tail = 1;
  EstimatorOptionNames flags;
  flags.min_tail = "--min-tail";
  EXPECT_THROW(
      {
        try {
          fit_sample_files(files.paths, o, flags);
        } catch (const UsageError& e) {
          EXPECT_EQ(std::string(e.what()), "--min-tail 1: must be at least 2");
          throw;
        }
      },
      UsageError);
  const std::vector<std::string> missing{files.paths[0], (files.dir / "missing.txt").string()};
  const std::string message = testing::error_message_of<InputError>([&] { fit_sample_files(missing, quick()); });
  EXPECT_NE(message.find("missing.txt"), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag
