// The integrators' growth per step on the test oscillator x'' = -x - 2 zeta x' (a power
// iteration over each scheme's own update) against closed forms and against the spectral radius
// of the schemes' one-step matrices, computed apart (numpy's eigenvalues of Verlet's 3 x 3 map
// of (x, v, a) and Gear's 5 x 5 map, scanned upwards in steps of 0.0005 of omega dt).
#include <gtest/gtest.h>

#include <cmath>

#include "shellfrag/sim/integrator.hpp"

namespace shellfrag::sim {
namespace {

// Undamped velocity Verlet is the central difference, x_{n+1} - (2 - h^2) x_n + x_{n-1} = 0:
// eigenvalues of modulus 1 up to h = omega dt = 2, |c| + sqrt(c^2 - 1) with c = 1 - h^2 / 2 beyond.
TEST(OscillatorGrowth, UndampedVerletIsTheCentralDifference) {
  EXPECT_NEAR(verlet_oscillator_growth(1.0, 0.0), 1.0, 1e-3);
  EXPECT_NEAR(verlet_oscillator_growth(1.9, 0.0), 1.0, 1e-3);
  for (const double h : {2.1, 2.5, 3.0, 40.0}) {
    const double c = 1.0 - h * h / 2.0;
    const double radius = std::abs(c) + std::sqrt(c * c - 1.0);
    EXPECT_NEAR(verlet_oscillator_growth(h, 0.0), radius, 1e-12 * radius) << h;
  }
}

// For small steps each scheme decays as the oscillator does, exp(-zeta h) per step.
TEST(OscillatorGrowth, SmallDampedStepsDecayAtTheOscillatorsRate) {
  for (const auto& entry : integrator_table) {
    EXPECT_NEAR(entry.oscillator_growth(0.05, 0.2), std::exp(-0.2 * 0.05), 2e-5) << entry.name;
  }
}

// Undamped Gear: the radius exceeds 1 a little below omega dt = 1.05 (1.00185 at 1.0), drops
// below 1 at 1.06-1.10 and grows fast beyond 1.11.
TEST(OscillatorGrowth, UndampedGearMatchesItsStepMatrix) {
  EXPECT_NEAR(gear_oscillator_growth(1.0, 0.0), 1.00185, 1e-4);
  EXPECT_LT(gear_oscillator_growth(1.08, 0.0), 1.0);
  EXPECT_NEAR(gear_oscillator_growth(1.5, 0.0), 1.846669, 1e-5);
}

// The damped limit of the accepted step: the first omega dt whose radius exceeds 1 + 1e-3.
TEST(OscillatorGrowth, DampedLimitsMatchTheStepMatricesRadius) {
  const IntegratorEntry* verlet = find_integrator("verlet");
  const IntegratorEntry* gear = find_integrator("gear");
  ASSERT_NE(verlet, nullptr);
  ASSERT_NE(gear, nullptr);
  const struct {
    double zeta, verlet, gear;
  } limits[] = {{0.1, 1.640, 0.772}, {0.5, 0.829, 0.2815}, {1.0, 0.4725, 0.148}};
  for (const auto& l : limits) {
    EXPECT_NEAR(damped_omega_dt_limit(*verlet, l.zeta), l.verlet, 1e-3) << l.zeta;
    EXPECT_NEAR(damped_omega_dt_limit(*gear, l.zeta), l.gear, 1e-3) << l.zeta;
  }
  EXPECT_EQ(damped_omega_dt_limit(*verlet, 0.0), verlet->stable_omega_dt);  // undamped: the table's
}

}  // namespace
}  // namespace shellfrag::sim
