// fit_samples and the section builders on seeded synthetic samples: tau recovered within its
// error, common bins, per-event normalisation, sections present only with their data.
#include "shellfrag/report/sample_fits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "support/error_message.hpp"

namespace shellfrag::report {
namespace {

LabelledSample power_law(const std::string& label, const std::string& role, double tau, std::uint64_t seed,
                         double scale, std::size_t events = 1) {
  Rng rng(seed);
  LabelledSample s{label, role, {}, events, false, label + ".h5", {}};
  s.sample.masses = draw_sample(1500, [&] { return scale * draw_power_law(rng, tau, 1.0); });
  s.sample.unit = role == "model" ? "kg" : "px";
  double sum = 0;
  for (const double m : s.sample.masses) sum += m;
  s.sample.total_mass = sum;
  s.sample.resolution_limit = scale;
  return s;
}

FitOptions quick() {
  FitOptions o;
  o.bootstrap = 20;
  o.gof = 0;
  o.permutations = 99;
  o.threads = 1;
  return o;
}

TEST(FitSamples, RecoversTauAndComparesExperimentWithModelOnOneEventsMass) {
  // Same law in px (pooled over 3 events) and in kg: the comparison must not see a difference.
  const auto exp = power_law("egg", "experiment", 1.8, 1, 1.0, 3);
  const auto mod = power_law("run", "model", 1.8, 2, 1e-4);
  const FitResults r = fit_samples({exp, mod}, quick());
  ASSERT_EQ(r.samples.size(), 2U);
  for (const SampleFit& f : r.samples) {
    EXPECT_NEAR(f.table.mle.tau, 1.8, 4 * f.table.mle.tau_err) << f.label;
    ASSERT_TRUE(f.table.ls.has_value()) << f.table.row("ls_logbin")->error;
    EXPECT_GT(f.table.interval.replicates, 0U);
  }
  EXPECT_EQ(r.samples[0].events, 3U);
  EXPECT_DOUBLE_EQ(r.samples[0].event_mass, exp.sample.total_mass / 3);
  // Common bins: the edges of both samples lie on one grid lower * 10^(k / 5).
  for (const SampleFit& f : r.samples) {
    for (const LogBin& b : f.bins) {
      const double k = std::log10(b.lower / r.common_lower) * 5;
      EXPECT_NEAR(k, std::round(k), 1e-6);
    }
  }
  ASSERT_EQ(r.comparisons.size(), 1U);
  ASSERT_TRUE(r.comparisons[0].result.has_value()) << r.comparisons[0].error;
  EXPECT_EQ(r.comparisons[0].a, "egg");
  EXPECT_EQ(r.comparisons[0].b, "run");
  // Divided by one event's mass the scales match; the pooled total would shift them by 3.
  EXPECT_NEAR(r.comparisons[0].result->scale_a, exp.sample.total_mass / 3, 1e-9 * exp.sample.total_mass);
  // Both fitted again above the larger of their two xmins: same law, so tau agree there.
  const CommonRangeTau& t = r.comparisons[0].common;
  ASSERT_TRUE(t.error_text.empty()) << t.error_text;
  EXPECT_EQ(t.xmin, std::max(r.comparisons[0].result->fit_a.xmin, r.comparisons[0].result->fit_b.xmin));
  EXPECT_EQ(t.a.xmin, t.xmin);
  EXPECT_EQ(t.b.xmin, t.xmin);
  EXPECT_NEAR(t.difference, t.a.tau - t.b.tau, 1e-12);
  EXPECT_NEAR(t.high - t.low, 2 * 1.959964 * t.error, 1e-5);
  EXPECT_TRUE(r.comparisons[0].tau_agree());
}

// The paper's moments are per event: each event's M2/M1 and Mmax/Mtot, then mean +- standard
// error (compare's average_moments), not the moments of the pooled sample.
TEST(FitSamples, MomentsArePerEventAveragesAndAPooledSampleWithoutTablesHasNone) {
  LabelledSample s = power_law("egg", "experiment", 1.8, 5, 1.0, 2);
  // Two events: {1, 2, 5} of total 10 and {3, 4} of total 8 (Mmax/Mtot 0.5 and 0.5, M2/M1 5/3 and 3).
  s.per_event = {{{1, 2, 5}, 10}, {{3, 4}, 8}};
  LabelledSample pooled = power_law("pool", "experiment", 1.8, 6, 1.0, 3);
  const FitResults r = fit_samples({s, pooled}, quick());
  ASSERT_EQ(r.samples.size(), 2U);
  ASSERT_TRUE(r.samples[0].moments.has_value());
  const MomentAverages& m = *r.samples[0].moments;
  EXPECT_EQ(m.events, 2U);
  EXPECT_DOUBLE_EQ(m.largest_fraction.mean, 0.5);
  EXPECT_NEAR(m.average_mass.mean, (5.0 / 3 + 3.0) / 2, 1e-12);
  EXPECT_NEAR(m.second_fraction.mean, (0.2 + 0.375) / 2, 1e-12);
  EXPECT_NEAR(m.second_fraction.error, std::abs(0.375 - 0.2) / 2, 1e-12);  // SE of two values: |a - b| / 2
  EXPECT_FALSE(r.samples[1].moments.has_value());                          // pooled, no per-event tables
}

// A sample that cannot be fitted is a "no fit" entry naming its file; the others are fitted,
// compared and shown.
TEST(FitSamples, ASampleThatCannotBeFittedIsANoFitRowNotAnAbort) {
  LabelledSample tiny{"tiny", "experiment", {}, 1, false, "some/dir/tiny.txt", {}};
  tiny.sample.masses = {1, 2, 3};
  tiny.sample.total_mass = 6;
  tiny.sample.unit = "px";
  const FitResults r = fit_samples(
      {power_law("egg", "experiment", 1.8, 1, 1.0, 3), tiny, power_law("run", "model", 1.8, 2, 1e-3)}, quick());
  ASSERT_EQ(r.failed.size(), 1U);
  EXPECT_EQ(r.failed[0].label, "tiny");
  EXPECT_EQ(r.failed[0].input, 1U);
  EXPECT_NE(r.failed[0].error.find("some/dir/tiny.txt"), std::string::npos) << r.failed[0].error;
  ASSERT_EQ(r.samples.size(), 2U);
  EXPECT_EQ(r.samples[1].input, 2U);
  ASSERT_EQ(r.comparisons.size(), 1U);  // egg vs run only
  EXPECT_EQ(r.comparisons[0].a, "egg");
  if (!gnuplot_available()) return;
  const auto table = fit_table_section(r);
  ASSERT_TRUE(table.has_value());
  EXPECT_NE(table->html.find("no fit: "), std::string::npos);
  const auto summary = summary_section(r, nullptr);
  ASSERT_TRUE(summary.has_value());
  EXPECT_NE(summary->html.find("tiny: no fit ("), std::string::npos);
}

TEST(FitSamples, ADifferentLawIsSeenAsDifferent) {
  const FitResults r =
      fit_samples({power_law("a", "experiment", 1.5, 3, 1.0), power_law("b", "model", 2.5, 4, 1.0)}, quick());
  ASSERT_TRUE(r.comparisons[0].result.has_value());
  EXPECT_FALSE(r.comparisons[0].tau_agree());
  EXPECT_LT(r.comparisons[0].result->ks_p, 0.05);
}

TEST(Sections, AppearOnlyWithTheirData) {
  const FitResults none = fit_samples({}, quick());
  EXPECT_FALSE(summary_section(none).has_value());
  EXPECT_FALSE(mass_distribution_section(none).has_value());
  EXPECT_FALSE(fit_table_section(none).has_value());
  EXPECT_FALSE(diagnostics_section({}).has_value());
  EXPECT_FALSE(rescaled_section({}, none).has_value());
  EXPECT_FALSE(scan_overlays_section({}, {"/nonexistent"}).has_value());
  const FitResults one = fit_samples({power_law("a", "experiment", 1.7, 5, 1.0)}, quick());
  std::vector<std::string> lines;
  const auto summary = summary_section(one, &lines);
  ASSERT_TRUE(summary.has_value());
  ASSERT_EQ(lines.size(), 1U);  // one sample, nothing to compare
  EXPECT_NE(lines[0].find("experiment a: tau = "), std::string::npos) << lines[0];
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)";
  const auto fm = mass_distribution_section(one);
  ASSERT_TRUE(fm.has_value());
  EXPECT_EQ(fm->id, "mass-distribution");
  EXPECT_NE(fm->html.find("<svg"), std::string::npos);
  EXPECT_NE(fm->html.find("ML τ = "), std::string::npos);
}

// The report fits each sample with compare's estimator table, the one `shellfrag fit` prints:
// same rows, same numbers for the same options and seed, and one set of defaults.
TEST(FitSamples, EachSampleGetsFitsEstimatorTableWithItsDefaults) {
  EXPECT_EQ(FitOptions().gof, EstimatorOptions().gof);
  EXPECT_EQ(FitOptions().bootstrap, EstimatorOptions().bootstrap);
  const auto s = power_law("egg", "experiment", 1.8, 3, 1.0);
  FitOptions o = quick();
  o.gof = 20;
  const FitResults r = fit_samples({s}, o);
  ASSERT_EQ(r.samples.size(), 1U);
  const EstimatorTable direct = fit_every_estimator(s.sample.masses, s.sample.total_mass, o);
  const EstimatorTable& table = r.samples[0].table;
  ASSERT_EQ(table.rows.size(), direct.rows.size());
  for (std::size_t k = 0; k < direct.rows.size(); ++k) {
    EXPECT_EQ(table.rows[k].method, direct.rows[k].method);
    EXPECT_EQ(table.rows[k].error, direct.rows[k].error);
    if (direct.rows[k].error.empty()) {
      EXPECT_EQ(table.rows[k].tau, direct.rows[k].tau) << direct.rows[k].method;
    }
  }
  EXPECT_EQ(table.gof.replicates, 20U);
  EXPECT_EQ(table.gof.p_value, direct.gof.p_value);
  ASSERT_EQ(table.vuong.size(), direct.vuong.size());
  ASSERT_TRUE(table.ls.has_value());
  EXPECT_EQ(table.ls->tau, table.row("ls_logbin")->tau);
  // The section shows every row and the likelihood-ratio tests.
  const auto section = fit_table_section(r);
  ASSERT_TRUE(section.has_value());
  for (const char* text : {"mle_bounded", "mle_cutoff", "ls_logbin", "Likelihood-ratio tests", "against lognormal"}) {
    EXPECT_NE(section->html.find(text), std::string::npos) << text;
  }
  std::ostringstream numbers;
  JsonWriter writer(numbers);
  section->write_numbers(writer);
  ASSERT_TRUE(writer.complete());
  const std::string json = numbers.str();
  EXPECT_NE(json.find("\"estimators\""), std::string::npos);
  EXPECT_NE(json.find("\"alternative\": \"lognormal\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"vuong_error\": null"), std::string::npos);
}

TEST(FitSamples, AnOptionOutOfRangeIsTheCallersMistakeNotANoFitRow) {
  FitOptions o = quick();
  o.confidence = 1.5;
  const std::string message = testing::error_message_of<UsageError>(
      [&] { (void)fit_samples({power_law("egg", "experiment", 1.8, 3, 1.0)}, o); });
  EXPECT_NE(message.find("confidence 1.5"), std::string::npos) << message;
}

}  // namespace
}  // namespace shellfrag::report
