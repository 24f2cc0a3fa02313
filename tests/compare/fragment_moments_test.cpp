#include "shellfrag/compare/fragment_moments.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

TEST(FragmentMoments, SingleEventMomentsLeaveOutTheLargestFragment) {
  const std::vector<double> m{1, 2, 3, 10};
  const EventMoments e = event_moments(m, 20.0);
  EXPECT_EQ(e.m0, 3.0);
  EXPECT_EQ(e.m1, 6.0);   // 1 + 2 + 3
  EXPECT_EQ(e.m2, 14.0);  // 1 + 4 + 9
  EXPECT_DOUBLE_EQ(e.average_mass, 14.0 / 6.0);
  EXPECT_EQ(e.largest_fraction, 0.5);
  EXPECT_EQ(e.second_fraction, 0.15);
  EXPECT_DOUBLE_EQ(event_moment(m, 3.0), 1 + 8 + 27);
  // Two equal largest fragments: only one is removed.
  const EventMoments t = event_moments(std::vector<double>{4, 4, 1}, 9.0);
  EXPECT_EQ(t.m1, 5.0);
  EXPECT_EQ(t.second_fraction, 4.0 / 9.0);
  // A single fragment: no moments without it.
  const EventMoments one = event_moments(std::vector<double>{5}, 5.0);
  EXPECT_TRUE(std::isnan(one.average_mass));
  EXPECT_EQ(one.largest_fraction, 1.0);
  EXPECT_EQ(one.second_fraction, 0.0);
}

TEST(FragmentMoments, AveragesOverEventsWithStandardErrors) {
  std::vector<EventMoments> events{event_moments(std::vector<double>{1, 1, 2}, 4.0),    // M2/M1 = 1, Mmax/Mtot = 0.5
                                   event_moments(std::vector<double>{1, 3, 4}, 10.0)};  // 10/4, 0.4
  const MomentAverages a = average_moments(events);
  EXPECT_EQ(a.events, 2u);
  EXPECT_DOUBLE_EQ(a.average_mass.mean, 1.75);
  // sd of {1, 2.5} = 1.06066, / sqrt 2 = 0.75
  EXPECT_NEAR(a.average_mass.error, 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(a.largest_fraction.mean, 0.45);
  EXPECT_NEAR(a.largest_fraction.error, 0.05, 1e-12);
  // One event: no error; an event without M2/M1 is left out of that average only.
  events.push_back(event_moments(std::vector<double>{7}, 7.0));
  const MomentAverages b = average_moments(events);
  EXPECT_EQ(b.average_mass.count, 2u);
  EXPECT_EQ(b.largest_fraction.count, 3u);
  EXPECT_TRUE(std::isnan(average_moments(std::vector<EventMoments>{events[0]}).average_mass.error));
}

// Masses near 1e-300 or 1e200: their squares under- or overflow, M2/M1 must not (it was 0 and NaN).
TEST(FragmentMoments, TinyAndHugeMassesKeepTheirAverageMass) {
  for (const double unit : {1e-300, 1e200}) {
    const std::vector<double> masses{1 * unit, 2 * unit, 3 * unit, 10 * unit};  // largest left out
    const EventMoments e = event_moments(masses, 20 * unit);
    EXPECT_NEAR(e.average_mass / unit, 14.0 / 6.0, 1e-14) << unit;  // (1 + 4 + 9) / (1 + 2 + 3)
    EXPECT_EQ(e.largest_fraction, 0.5);
  }
  const EventMoments plain = event_moments(std::vector<double>{1, 2, 3, 10}, 20);
  EXPECT_EQ(plain.average_mass, 14.0 / 6.0);  // ordinary masses: the unscaled quotient, as before
}

TEST(FragmentMoments, BadInput) {
  EXPECT_THROW(event_moments(std::vector<double>{}, 1.0), InputError);
  EXPECT_THROW(event_moments(std::vector<double>{1, -1}, 1.0), InputError);
  EXPECT_THROW(event_moments(std::vector<double>{1}, 0.0), InputError);
}

}  // namespace
}  // namespace shellfrag
