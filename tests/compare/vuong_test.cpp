#include "shellfrag/compare/vuong_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "shellfrag/compare/bounded_power_law.hpp"
#include "shellfrag/compare/cutoff_power_law.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

const VuongResult& find(const std::vector<VuongResult>& v, const std::string& name) {
  for (const auto& r : v) {
    if (r.alternative == name) return r;
  }
  throw std::runtime_error("no " + name);
}

TEST(Vuong, PowerLawDataFavourThePowerLawOverTheExponential) {
  Rng rng(1);
  const auto x = draw_sample(3000, [&] { return draw_power_law(rng, 1.35, 1.0); });
  const auto v = vuong_tests(x, {MassKind::continuous, 1.0, 0.1});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(find(v, "exponential").favoured, "power_law");
  EXPECT_GT(find(v, "exponential").log_likelihood_ratio, 0.0);
  EXPECT_NE(find(v, "lognormal").favoured, "lognormal");
  EXPECT_TRUE(find(v, "cutoff_power_law").nested);
  const VuongResult& nested = find(v, "cutoff_power_law");
  EXPECT_DOUBLE_EQ(nested.p_value_chi2, std::erfc(std::sqrt(std::fabs(nested.log_likelihood_ratio))));
  EXPECT_DOUBLE_EQ(nested.p_value, 0.5 * nested.p_value_chi2);
  EXPECT_TRUE(std::isnan(find(v, "lognormal").p_value_chi2));
  EXPECT_LE(find(v, "cutoff_power_law").log_likelihood_ratio, 1e-6);  // nested: the larger model never loses
}

TEST(Vuong, LogNormalAndCutoffDataFavourTheirModels) {
  Rng rng(2);
  const auto ln = draw_sample(3000, [&] { return draw_lognormal(rng, 1.0, 0.8, 1.0); });
  auto v = vuong_tests(ln, {MassKind::continuous, 1.0, 0.1});
  EXPECT_EQ(find(v, "lognormal").favoured, "lognormal");
  EXPECT_LT(find(v, "lognormal").p_value, 1e-3);
  EXPECT_NEAR(find(v, "lognormal").parameter1, 1.0, 0.15);  // mu
  EXPECT_NEAR(find(v, "lognormal").parameter2, 0.8, 0.1);   // sigma
  const auto c = draw_sample(3000, [&] { return draw_cutoff_power_law(rng, 1.35, 30.0, 1.0); });
  v = vuong_tests(c, {MassKind::continuous, 1.0, 0.1});
  EXPECT_EQ(find(v, "cutoff_power_law").favoured, "cutoff_power_law");
  EXPECT_LT(find(v, "cutoff_power_law").p_value, 1e-6);
  const auto e = draw_sample(3000, [&] { return draw_exponential(rng, 0.5, 1.0); });
  v = vuong_tests(e, {MassKind::continuous, 1.0, 0.1});
  EXPECT_EQ(find(v, "exponential").favoured, "exponential");
  EXPECT_NEAR(find(v, "exponential").parameter1, 0.5, 0.05);
}

// The nested test's halved chi-square rule has the right size: on true power laws, p < 0.1 in
// about 10% of samples (binomial 4 sigma over 100 seeds: at most 22).
TEST(Vuong, NestedTestHasTheRightSizeUnderThePowerLaw) {
  std::size_t rejected = 0;
  for (std::size_t seed = 0; seed < 100; ++seed) {
    Rng rng = Rng::stream(91, seed);
    const auto x = draw_sample(500, [&] { return draw_power_law(rng, 1.5, 1.0); });
    const auto v = vuong_tests(x, {MassKind::continuous, 1.0, 0.1});
    rejected += find(v, "cutoff_power_law").p_value < 0.1;
  }
  EXPECT_LE(rejected, 22u);
  EXPECT_GE(rejected, 1u);
}

TEST(Vuong, DiscreteDataAndBadInput) {
  Rng rng(4);
  const auto x = draw_sample(2000, [&] { return draw_discrete_power_law(rng, 1.5, 10.0); });
  const auto v = vuong_tests(x, {MassKind::discrete, 10.0, 0.1});
  EXPECT_EQ(find(v, "exponential").favoured, "power_law");
  EXPECT_THROW(vuong_tests(x, {MassKind::discrete, 0.0, 0.1}), InputError);
  EXPECT_THROW(vuong_tests(std::vector<double>{1, 2, 3}, {MassKind::continuous, 3.0, 0.1}), InputError);
}

// An exact discrete power law at small xmin: the midpoint-rule models are bent by about
// tau (tau + 1) / (24 xmin^2), which over thousands of masses made the log-normal and the
// cut-off "win" (R ~ -n eps^2). They are refused there, and where they are accepted they do not
// reject the true model more often than at their level.
TEST(Vuong, DiscreteDataAtSmallXminAreRefusedAndAcceptedOnesHoldTheirSize) {
  Rng rng(11);
  const auto small = draw_sample(5000, [&] { return draw_discrete_power_law(rng, 2.5, 2.0); });
  const std::string message = testing::error_message_of<InputError>([&] {
    vuong_tests(small, {MassKind::discrete, 2.0, 0.1});
  });
  EXPECT_NE(message.find("midpoint"), std::string::npos) << message;
  EXPECT_THROW(fit_cutoff_power_law(small, {MassKind::discrete, 2.0}), InputError);
  EXPECT_THROW(fit_bounded_power_law(small, {MassKind::discrete, 2.0}), InputError);
  // Accepted: 1000 masses at xmin = 8 (n eps^2 = 0.03). The alternatives are rejected in
  // favour of themselves each at most at rate 0.1 (+ 4 binomial sigma over 40 samples).
  std::size_t lognormal = 0;
  std::size_t cutoff = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Rng r = Rng::stream(23, seed);
    const auto x = draw_sample(1000, [&] { return draw_discrete_power_law(r, 2.5, 8.0); });
    const auto v = vuong_tests(x, {MassKind::discrete, 8.0, 0.1});
    lognormal += find(v, "lognormal").favoured == "lognormal";
    cutoff += find(v, "cutoff_power_law").favoured != "power_law";
  }
  EXPECT_LE(lognormal, 4u + 8u);
  EXPECT_LE(cutoff, 4u + 8u);
}

}  // namespace
}  // namespace shellfrag
