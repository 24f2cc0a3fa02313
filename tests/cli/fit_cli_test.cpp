// End-to-end tests of `shellfrag fit`: the real command line on Clauset et al.'s example data
// and on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/json_parse.hpp"
#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

std::string example(const std::string& name) {
  return q(std::string(SHELLFRAG_SOURCE_DIR) + "/tests/data/clauset-examples/" + name);
}

const Json& fit_of(const Json& doc, const std::string& method) {
  for (const auto& f : doc["fits"].array()) {
    if (f["method"].string() == method) return f;
  }
  throw std::runtime_error("no fit " + method);
}

TEST(FitCli, JsonOnClausetsContinuousExampleIsValidAndReproducesThePaper) {
  const Result r = shellfrag("fit " + example("continuous_data.txt") +
                             " --json --bootstrap 20 --gof 20 --seed 5 --threads 2 --permutations 9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json doc = JsonParser::parse(r.out);  // throws on invalid JSON
  EXPECT_EQ(doc["seed"].number(), 5.0);
  EXPECT_TRUE(contains(doc["written_by"].string(), "shellfrag "));
  EXPECT_TRUE(contains(doc["command"].string(), "shellfrag fit "));
  ASSERT_EQ(doc["fits"].array().size(), 4u);
  const Json& mle = fit_of(doc, "mle");
  EXPECT_NEAR(mle["tau"].number(), 2.53282, 5e-6);
  EXPECT_NEAR(mle["xmin"].number(), 1.43628, 5e-6);
  EXPECT_NEAR(mle["log_likelihood"].number(), -9276.42, 5e-3);
  EXPECT_EQ(mle["kind"].string(), "continuous");
  EXPECT_EQ(mle["n"].number(), 10000.0);
  EXPECT_EQ(mle["n_tail"].number(), 5844.0);
  EXPECT_TRUE(mle["xmax"].is_null());
  EXPECT_TRUE(mle["m0"].is_null());
  EXPECT_GT(mle["p_value"].number(), 0.0);  // CSN: this sample is a power law
  EXPECT_LT(mle["tau_low"].number(), mle["tau"].number());
  EXPECT_GT(mle["tau_high"].number(), mle["tau"].number());
  for (const char* key : {"sample", "method", "n", "n_tail", "tau", "tau_err", "xmin", "xmax", "ks", "p_value", "m0"}) {
    for (const auto& f : doc["fits"].array()) EXPECT_TRUE(f.has(key)) << key;
  }
  EXPECT_FALSE(fit_of(doc, "mle_bounded")["xmax"].is_null());
  EXPECT_FALSE(fit_of(doc, "mle_cutoff")["m0"].is_null());
  EXPECT_NEAR(fit_of(doc, "ls_logbin")["tau"].number(), 2.5, 0.2);
  EXPECT_EQ(doc["vuong"].array().size(), 3u);
  // The nested test also gives the plain chi^2_1 p that CSN report, twice the boundary one.
  const Json& nested = doc["vuong"].array()[2];
  EXPECT_TRUE(nested["nested"].boolean());
  EXPECT_DOUBLE_EQ(nested["p_value_chi2"].number(), 2.0 * nested["p_value"].number());
  EXPECT_TRUE(doc["vuong"].array()[0]["p_value_chi2"].is_null());
  EXPECT_EQ(doc["moments"]["events"].array().size(), 1u);
  EXPECT_TRUE(doc["comparisons"].array().empty());
  EXPECT_FALSE(doc["log_bins"].array()[0]["bins"].array().empty());
}

TEST(FitCli, DiscreteByDefaultForIntegersAndTheTableNamesEveryMethod) {
  const Result r = shellfrag("fit " + example("discrete_data.txt") + " --xmin 10 --bootstrap 10 --gof 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "(10000 masses, discrete)")) << r.out;
  for (const char* m : {"mle ", "mle_bounded ", "mle_cutoff ", "ls_logbin ", "lognormal", "exponential",
                        "cutoff_power_law", "M2/M1 = "}) {
    EXPECT_TRUE(contains(r.out, m)) << m << "\n" << r.out;
  }
  EXPECT_FALSE(contains(r.out, "no fit")) << r.out;
  EXPECT_FALSE(contains(r.out, "not run")) << r.out;
  // Above xmin = 10 the exact discrete power law is not rejected in favour of a log-normal.
  EXPECT_FALSE(contains(r.out, " lognormal\n")) << r.out;  // the favoured model ends the row
  const Result scanned = shellfrag("fit " + example("discrete_data.txt") + " --bootstrap 0 --gof 0");
  EXPECT_TRUE(contains(scanned.out, "2.5833")) << scanned.out;
  // At the scanned xmin = 2 the midpoint-rule models would be bent by ~9% (they "favoured" a
  // log-normal at p = 1e-6 on this exact discrete power law): refused, each saying why.
  const Result small = shellfrag("fit " + example("discrete_data.txt") + " --bootstrap 0 --gof 0 --json");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  const Json doc = JsonParser::parse(small.out);
  for (const char* m : {"mle_bounded", "mle_cutoff"}) {
    EXPECT_TRUE(contains(fit_of(doc, m)["error"].string(), "midpoint")) << m;
  }
  EXPECT_TRUE(contains(doc["vuong"].array()[0]["error"].string(), "midpoint")) << small.out;
  // --continuous forces the continuous estimator.
  const Result c = shellfrag("fit " + example("discrete_data.txt") + " --continuous --bootstrap 0 --gof 0 --json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(fit_of(JsonParser::parse(c.out), "mle")["kind"].string(), "continuous");
}

// The bundled cut-off sample rejects the pure power law: the table says p < 1/replicates, not
// p = 0, and the cut-off fit recovers the model's exponent.
TEST(FitCli, ARejectedPowerLawShowsItsPValueBound) {
  const std::string sample = q(std::string(SHELLFRAG_SOURCE_DIR) + "/data/samples/synthetic-impact-px.txt");
  const Result r = shellfrag("fit " + sample + " --bootstrap 0 --gof 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, " <0.05 ")) << r.out;
  const Result j = shellfrag("fit " + sample + " --bootstrap 0 --gof 20 --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const Json doc = JsonParser::parse(j.out);
  EXPECT_EQ(fit_of(doc, "mle")["p_value"].number(), 0.0);
  const Json& cut = fit_of(doc, "mle_cutoff");
  EXPECT_NEAR(cut["tau"].number(), 1.35, 4.0 * cut["tau_err"].number());
}

TEST(FitCli, SameSeedSameResultWhateverTheThreadCount) {
  const std::string args = "fit " + example("discrete_data.txt") + " --json --bootstrap 16 --gof 16 --seed 9";
  const Result a = shellfrag(args + " --threads 1");
  const Result b = shellfrag(args + " --threads 3");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const Json ja = JsonParser::parse(a.out);
  const Json jb = JsonParser::parse(b.out);
  for (const char* key : {"tau_low", "tau_high", "p_value"}) {
    EXPECT_EQ(fit_of(ja, "mle")[key].number(), fit_of(jb, "mle")[key].number()) << key;
  }
}

TEST(FitCli, TwoSamplesAreCompared) {
  testing::TempDir dir;
  std::string a;
  std::string b;
  for (int k = 1; k <= 300; ++k) a += std::to_string(std::floor(1000.0 / k)) + "\n";
  for (int k = 1; k <= 200; ++k) b += std::to_string(std::floor(3000.0 / (k * std::sqrt(k)))) + "\n";
  testing::write_file(dir / "a.txt", a);
  testing::write_file(dir / "b.txt", b);
  const Result r = shellfrag("fit " + q(dir / "a.txt") + " " + q(dir / "b.txt") +
                             " --json --bootstrap 0 --gof 0 --permutations 99 --min-tail 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json doc = JsonParser::parse(r.out);
  ASSERT_EQ(doc["comparisons"].array().size(), 1u);
  const Json& c = doc["comparisons"].array()[0];
  EXPECT_EQ(c["normalisation"].string(), "total");
  EXPECT_GT(c["ks"].number(), 0.0);
  EXPECT_GE(c["ad_p"].number(), 0.01);
  EXPECT_LE(c["ad_p"].number(), 1.0);
  EXPECT_LE(c["tau_difference_low"].number(), c["tau_difference"].number());
  ASSERT_EQ(doc["moments"]["averages"].array().size(), 1u);  // both samples have the same unit
  EXPECT_EQ(doc["moments"]["averages"].array()[0]["events"].number(), 2.0);
  // By the mean mass instead: another scale, so another common cut.
  const Result m = shellfrag("fit " + q(dir / "a.txt") + " " + q(dir / "b.txt") +
                             " --json --bootstrap 0 --gof 0 --permutations 9 --min-tail 5 --normalise mean");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const Json mean_doc = JsonParser::parse(m.out);
  const Json& cm = mean_doc["comparisons"].array()[0];
  EXPECT_EQ(cm["normalisation"].string(), "mean");
  EXPECT_NE(cm["cut"].number(), c["cut"].number());
}

// A secondary method that cannot run (here: fewer than 3 log bins above xmin for the line)
// says why in its row; the other fits stand.
TEST(FitCli, MomentsAreAveragedOnlyOverSamplesOfOneUnit) {
  testing::TempDir dir;
  std::string a;
  for (int k = 1; k <= 300; ++k) a += std::to_string(std::floor(1000.0 / k)) + "\n";
  testing::write_file(dir / "a.txt", a);
  for (const char* unit : {"px", "kg"}) {
    const Result c =
        shellfrag("convert " + q(dir / "a.txt") + " -o " + q(dir / (std::string(unit) + ".h5")) + " --unit " + unit);
    ASSERT_EQ(c.exit_code, 0) << c.err;
  }
  const std::string common = " --bootstrap 0 --gof 0 --permutations 9 --min-tail 5";
  // px and kg: no average (they are different ensembles) ...
  Result r = shellfrag("fit " + q(dir / "px.h5") + " " + q(dir / "kg.h5") + " --json" + common);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(JsonParser::parse(r.out)["moments"]["averages"].array().empty()) << r.out;
  // ... px, px and kg: one average, over the two px samples.
  r = shellfrag("fit " + q(dir / "px.h5") + " " + q(dir / "px.h5") + " " + q(dir / "kg.h5") + common);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "averages over the 2 samples (events) in px")) << r.out;
  EXPECT_FALSE(contains(r.out, " in kg,")) << r.out;
}

TEST(FitCli, ASecondaryMethodThatCannotRunSaysWhy) {
  testing::TempDir dir;
  std::string narrow;
  for (int k = 0; k < 60; ++k) narrow += std::to_string(100 + k % 7) + "\n";
  testing::write_file(dir / "narrow.txt", narrow);
  const Result r = shellfrag("fit " + q(dir / "narrow.txt") + " --json --bootstrap 0 --gof 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json doc = JsonParser::parse(r.out);
  EXPECT_TRUE(fit_of(doc, "mle")["error"].is_null());
  EXPECT_TRUE(contains(fit_of(doc, "ls_logbin")["error"].string(), "at least 3 needed"));
  EXPECT_TRUE(fit_of(doc, "ls_logbin")["tau"].is_null());
  const Result t = shellfrag("fit " + q(dir / "narrow.txt") + " --bootstrap 0 --gof 0");
  EXPECT_TRUE(contains(t.out, "ls_logbin    no fit: least-squares line:")) << t.out;
}

TEST(FitCli, BadInputFailsInOneLineWithExitOne) {
  testing::TempDir dir;
  testing::write_file(dir / "empty.txt", "# nothing\n");
  testing::write_file(dir / "negative.txt", "1\n2\n-3\n");
  testing::write_file(dir / "nan.txt", "1\nnan\n");
  std::string equal;
  for (int k = 0; k < 40; ++k) equal += "5\n";
  testing::write_file(dir / "equal.txt", equal);
  testing::write_file(dir / "few.txt", "1\n2\n3\n4\n");
  testing::write_file(dir / "real.txt", "1.5\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"empty.txt", "empty sample"},          {"negative.txt", "-3 is not a mass"}, {"nan.txt", "nan.txt:2"},
      {"equal.txt", "all 40 masses equal 5"}, {"few.txt", "too few masses"},
  };
  for (const auto& [file, message] : cases) {
    const Result r = shellfrag("fit " + q(dir / file) + " --bootstrap 0 --gof 0");
    EXPECT_EQ(r.exit_code, 1) << file << ": " << r.err;
    EXPECT_TRUE(contains(r.err, message)) << file << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "") << file;
  }
  Result r = shellfrag("fit " + q(dir / "real.txt") + " --discrete --min-tail 2 --bootstrap 0 --gof 0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "1.5 is not an integer")) << r.err;
  r = shellfrag("fit " + q(dir / "real.txt") + " --discrete --continuous");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "exclude each other")) << r.err;
  r = shellfrag("fit " + q(dir / "real.txt") + " --ls-range 3-4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--ls-range")) << r.err;
  r = shellfrag("fit " + q(dir / "real.txt") + " --normalise median");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "median not in {mean,total}")) << r.err;
}

}  // namespace
}  // namespace shellfrag
