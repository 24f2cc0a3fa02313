#include "shellfrag/compare/mass_range.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace shellfrag {
namespace {

TEST(MassRange, OddCountHasTheMiddleMassAsMedian) {
  const std::vector<double> m{5, 1, 3};
  const MassRange r = mass_range(m);
  EXPECT_EQ(r.min, 1);
  EXPECT_EQ(r.median, 3);
  EXPECT_EQ(r.max, 5);
  EXPECT_EQ(r.sum, 9);
}

TEST(MassRange, EvenCountAveragesTheMiddleTwo) {
  const std::vector<double> m{4, 1, 2, 10};
  EXPECT_EQ(mass_range(m).median, 3);
  const std::vector<double> one{7};
  EXPECT_EQ(mass_range(one).median, 7);
}

}  // namespace
}  // namespace shellfrag
