// Where the match lies and how wide its interval is, on curves whose answers are known.
#include "shellfrag/match/match_interval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace shellfrag::match {
namespace {

// Loads e^0 .. e^(n-1), misfit f(ln L), one error for all.
std::vector<LoadPoint> curve(int n, double error, double (*f)(double)) {
  std::vector<LoadPoint> p;
  for (int i = 0; i < n; ++i) p.push_back({std::exp(static_cast<double>(i)), f(static_cast<double>(i)), error});
  return p;
}

TEST(LocateMatch, AVShapedMisfitGivesItsCentreAndTheCrossingsOfTheBound) {
  const auto p = curve(11, 0.5, [](double x) { return std::fabs(x - 5.0); });
  const LocatedMatch m = locate_match(p, 2.0);
  EXPECT_EQ(m.best, 5u);
  EXPECT_NEAR(std::log(m.value), 5.0, 1e-12);
  // Consistent while |x - 5| <= 2 sqrt(0.5^2 + 0.5^2) = sqrt(2): linear between grid points, exact.
  EXPECT_NEAR(std::log(m.low), 5.0 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::log(m.high), 5.0 + std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(m.low_bounded);
  EXPECT_TRUE(m.high_bounded);
}

TEST(LocateMatch, TheParabolaThroughTheBestAndItsNeighboursFindsAVertexOffTheGrid) {
  const auto p = curve(9, 0.0, [](double x) { return (x - 4.3) * (x - 4.3); });
  const LocatedMatch m = locate_match(p, 2.0);
  EXPECT_EQ(m.best, 4u);
  EXPECT_NEAR(std::log(m.value), 4.3, 1e-12);
  // Errors of zero: only the best load itself is consistent, and the interval shrinks to the
  // crossings next to it, which still hold the vertex.
  EXPECT_LE(m.low, m.value);
  EXPECT_GE(m.high, m.value);
  EXPECT_GT(std::log(m.low), 3.0);
  EXPECT_LT(std::log(m.high), 5.0);
}

TEST(LocateMatch, AFlatSideIsUnboundedAndReachesTheEndOfTheRange) {
  // Flat below x = 6, rising after: the data cannot tell the loads below apart.
  const auto p = curve(10, 0.1, [](double x) { return x < 6.0 ? 0.0 : x - 6.0; });
  const LocatedMatch m = locate_match(p, 2.0);
  EXPECT_FALSE(m.low_bounded);
  EXPECT_EQ(m.low, p.front().load);
  EXPECT_TRUE(m.high_bounded);
  EXPECT_NEAR(std::log(m.high), 6.0 + 2.0 * std::hypot(0.1, 0.1), 1e-12);
}

TEST(LocateMatch, ABestAtAnEndHasNoParabolaAndOneOpenSide) {
  const auto p = curve(5, 0.0, [](double x) { return x; });
  const LocatedMatch m = locate_match(p, 2.0);
  EXPECT_EQ(m.best, 0u);
  EXPECT_EQ(m.value, 1.0);
  EXPECT_FALSE(m.low_bounded);
  EXPECT_TRUE(m.high_bounded);
  const LocatedMatch one = locate_match(std::vector<LoadPoint>{{3.0, 0.2, 0.1}}, 2.0);
  EXPECT_EQ(one.value, 3.0);
  EXPECT_FALSE(one.low_bounded || one.high_bounded);
}

}  // namespace
}  // namespace shellfrag::match
