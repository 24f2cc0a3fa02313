// The four objectives and the per-shell footing, on shells with known answers.
#include "shellfrag/match/match_objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/match/shell_fractions.hpp"
#include "support/error_message.hpp"

namespace shellfrag::match {
namespace {

ShellFractions shell(std::vector<double> f, double resolution = 0.001) { return {std::move(f), resolution}; }

TEST(CompareShells, IdenticalSidesMatchExactlyByEveryObjective) {
  const std::vector<ShellFractions> a{shell({0.5, 0.3, 0.1, 0.1}), shell({0.6, 0.2, 0.1, 0.05, 0.05})};
  const ShellComparison c = compare_shells(a, a, common_cut(a, a));
  EXPECT_EQ(c.experiment_fragments, 9u);
  EXPECT_EQ(c.model_fragments, 9u);
  for (const Objective o : all_objectives) EXPECT_EQ(c[o].misfit, 0.0) << objective_name(o);
  // <M2/M1> over the two shells: (0.36 / 1.0 + 0.415 / 1.0) / 2.
  EXPECT_NEAR(c[Objective::average_mass].model, (0.36 + 0.415) / 2.0, 1e-15);
  EXPECT_EQ(c[Objective::fragment_count].model, 4.5);
}

TEST(CompareShells, MomentsDifferByTheirMeansWithTheStandardErrorsInQuadrature) {
  const std::vector<ShellFractions> experiment{shell({0.5, 0.5}), shell({0.25, 0.25, 0.25, 0.25})};
  const std::vector<ShellFractions> model{shell({1.0}), shell({0.5, 0.5}), shell({0.5, 0.25, 0.25})};
  const ShellComparison c = compare_shells(experiment, model, 0.01);
  // Counts: experiment 2 and 4 (mean 3, standard error 1); model 1, 2, 3 (mean 2, s.e. 1/sqrt(3)).
  const ObjectiveValue& n = c[Objective::fragment_count];
  EXPECT_EQ(n.experiment, 3.0);
  EXPECT_EQ(n.model, 2.0);
  EXPECT_EQ(n.misfit, 1.0);
  EXPECT_NEAR(n.error, std::sqrt(1.0 + 1.0 / 3.0), 1e-12);
  // M2/M1: experiment 0.5 and 0.25; model 1, 0.5, 0.375.
  const ObjectiveValue& a = c[Objective::average_mass];
  EXPECT_NEAR(a.experiment, 0.375, 1e-15);
  EXPECT_NEAR(a.model, 1.875 / 3.0, 1e-15);
  EXPECT_NEAR(a.misfit, 1.875 / 3.0 - 0.375, 1e-15);
}

TEST(CompareShells, FractionsBelowTheCutAreLeftOutOfEveryObjective) {
  const std::vector<ShellFractions> experiment{shell({0.5, 0.4, 0.001, 0.002})};
  const std::vector<ShellFractions> model{shell({0.5, 0.4, 0.05})};
  const ShellComparison low = compare_shells(experiment, model, 0.01);
  EXPECT_EQ(low.experiment_fragments, 2u);
  EXPECT_EQ(low[Objective::fragment_count].misfit, 1.0);
  const ShellComparison high = compare_shells(experiment, model, 0.1);
  EXPECT_EQ(high[Objective::ks].misfit, 0.0);
  EXPECT_EQ(high[Objective::fragment_count].misfit, 0.0);
  // One shell per side: no spread to estimate, the errors are 0 (the header says so).
  EXPECT_EQ(high[Objective::ks].error, 0.0);
  EXPECT_EQ(high[Objective::fragment_count].error, 0.0);
}

TEST(CompareShells, TheJackknifeErrorGrowsWithTheSpreadOfTheModelsShells) {
  const std::vector<ShellFractions> experiment{shell({0.4, 0.3, 0.2, 0.1}), shell({0.4, 0.3, 0.2, 0.1})};
  const std::vector<ShellFractions> alike{shell({0.4, 0.3, 0.2, 0.1}), shell({0.4, 0.3, 0.2, 0.1}),
                                          shell({0.4, 0.3, 0.2, 0.1})};
  const std::vector<ShellFractions> spread{shell({0.4, 0.3, 0.2, 0.1}), shell({0.9, 0.05, 0.05}),
                                           shell({0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1})};
  EXPECT_EQ(compare_shells(experiment, alike, 0.01)[Objective::ks].error, 0.0);
  EXPECT_GT(compare_shells(experiment, spread, 0.01)[Objective::ks].error, 0.05);
  EXPECT_GT(compare_shells(experiment, spread, 0.01)[Objective::ad].error, 0.0);
}

TEST(CompareShells, TooFewFragmentsAboveTheCutIsAnError) {
  const std::vector<ShellFractions> intact{shell({1.0})};
  const std::vector<ShellFractions> broken{shell({0.5, 0.5})};
  const std::string message = testing::error_message_of<InputError>([&] { compare_shells(broken, intact, 0.01); });
  EXPECT_NE(message.find("fewer than 2 fragments above the common cut-off 0.01"), std::string::npos) << message;
}

TEST(ObjectiveNames, RoundTrip) {
  for (const Objective o : all_objectives) EXPECT_EQ(objective_named(objective_name(o)), o);
  EXPECT_FALSE(objective_named("chi2").has_value());
  EXPECT_EQ(parse_objective("ad", "--objective"), Objective::ad);
  const std::string message = testing::error_message_of<UsageError>([&] { parse_objective("chi2", "--objective"); });
  EXPECT_EQ(message, "--objective chi2: must be one of ks, ad, average_mass, fragment_count");
}

TEST(ShellFractions, ASampleIsOneShellAndAnExperimentOneShellPerImage) {
  MassSample s;
  s.masses = {2.0, 6.0};
  s.total_mass = 10.0;
  s.resolution_limit = 0.5;
  const ShellFractions one = shell_fractions(s, "s");
  EXPECT_EQ(one.fractions, (std::vector<double>{0.2, 0.6}));
  EXPECT_EQ(one.resolution, 0.05);
  s.resolution_limit = 0;  // none stated: the smallest mass is the resolution
  EXPECT_EQ(shell_fractions(s, "s").resolution, 0.2);

  imaging::ExperimentRecord e;
  e.sample.masses = {10, 30, 20};
  e.sample.total_mass = 100;
  e.sample.resolution_limit = 5;
  e.images = {{"a", "a.png", 2, 0, 300, {10, 30}, 50}, {"b", "b.png", 1, 0, 300, {20}, 50}};
  const auto shells = experiment_shells(e, "e.h5");
  ASSERT_EQ(shells.size(), 2u);
  EXPECT_EQ(shells[0].fractions, (std::vector<double>{0.2, 0.6}));
  EXPECT_EQ(shells[1].fractions, (std::vector<double>{0.4}));
  EXPECT_EQ(shells[1].resolution, 0.1);
  EXPECT_EQ(common_cut(shells, std::vector<ShellFractions>{shell({0.5}, 0.3)}), 0.3);
  e.metadata.eggs = 3;
  EXPECT_THROW(experiment_shells(e, "e.h5"), InputError);
  e.metadata.eggs = 2;
  e.images[1].total_px = 0;
  EXPECT_THROW(experiment_shells(e, "e.h5"), InputError);
  e.images = {{"a", "a.png", 0, 3, 300, {}, 50}};
  EXPECT_THROW(experiment_shells(e, "e.h5"), InputError);  // no fragment anywhere
}

}  // namespace
}  // namespace shellfrag::match
