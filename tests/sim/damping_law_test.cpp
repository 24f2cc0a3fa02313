// Damping in physical terms (damping_law.hpp): the coefficient a ratio resolves to, and the
// breathing mode's measured decay against the ratio asked for.
#include "shellfrag/sim/damping_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::sim {
namespace {

Scene breathing_scene(DampingKind kind, double ratio, std::int64_t nodes = 500) {
  Scene s;
  s.nodes = nodes;
  s.seed = 3;
  s.integrator = "verlet";
  s.loading = Loading::impact;
  s.velocity = 1.0;
  s.breaking_strain = 10.0;  // nothing breaks
  s.damping = ratio;
  s.damping_measure = DampingMeasure::ratio;
  s.damping_kind = kind;
  s.max_time = 0.03;
  s.quiet_time = 1.0;
  s.stop_rule = StopRule::quiet;
  s.observe_every = 1;
  return s;
}

TEST(DampingLaw, ARatioMeansTheSameCoefficientPerUnitMassAtEveryN) {
  for (const DampingKind kind : {DampingKind::node, DampingKind::spring}) {
    std::vector<double> ratios;
    for (const std::int64_t n : {500, 2000}) {
      Scene s = breathing_scene(kind, 0.3, n);
      const ShellMesh mesh = make_mesh(s);
      const BreathingMode mode = breathing_mode(mesh, s);
      const ResolvedDamping d = resolve_damping(s, mode);
      EXPECT_NEAR(d.ratio, 0.3, 1e-12);
      EXPECT_NEAR(d.rate, 2 * 0.3 * mode.omega, 1e-9 * d.rate);
      // Back through the literal reading: the same gamma given as damping.gamma has that ratio.
      s.damping = d.gamma;
      s.damping_measure = DampingMeasure::gamma;
      EXPECT_NEAR(resolve_damping(s, mode).ratio, 0.3, 1e-12);
      // node: gamma N / M_tot = 2 zeta omega, so gamma N is the same at every N (omega is).
      // spring: sum L0^2 ~ N (4 pi R^2 / N) * const, so gamma is nearly the same at every N.
      ratios.push_back(kind == DampingKind::node ? d.gamma * static_cast<double>(n) : d.gamma);
    }
    EXPECT_NEAR(ratios[1] / ratios[0], 1.0, 0.05);
  }
}

// The literal reading of the paper: gamma = 0.1 kg/s per node on N ~ 21000 is near critical
// damping of the breathing mode (2 zeta omega = gamma N / M_tot).
TEST(DampingLaw, ThePapersLiteralNodeDampingIsNearCriticalAtItsSize) {
  Scene s = breathing_scene(DampingKind::node, 0.0, 21000);
  s.damping = 0.1;
  s.damping_measure = DampingMeasure::gamma;
  const ShellMesh mesh = make_mesh(s);
  const ResolvedDamping d = resolve_damping(s, breathing_mode(mesh, s));
  EXPECT_NEAR(d.rate, 0.1 * 21000 / 0.8168, 0.01 * d.rate);  // ~2570 1/s
  EXPECT_GT(d.ratio, 0.9);
  EXPECT_LT(d.ratio, 1.2);
}

// A free breathing oscillation decays as exp(-zeta omega t): the ratio of successive maxima
// of dv is exp(-2 pi zeta / sqrt(1 - zeta^2)). Node damping with one gamma on unequal cell
// masses damps the nodes at different rates and so mixes in other modes: 8% for it, 5% for
// the dashpot (measured 5.5% and under 5% on this mesh).
TEST(DampingLaw, TheBreathingModeDecaysAtTheRatioAsked) {
  for (const DampingKind kind : {DampingKind::node, DampingKind::spring}) {
    const double zeta = 0.05;
    const SimulationResult r = simulate(breathing_scene(kind, zeta));
    EXPECT_NEAR(r.damping.ratio, zeta, 1e-12);
    const auto& dv = r.observables.dv;
    std::vector<double> peaks;
    for (std::size_t k = 1; k + 1 < dv.size(); ++k) {
      if (dv[k] > dv[k - 1] && dv[k] >= dv[k + 1] && dv[k] > 0) peaks.push_back(dv[k]);
    }
    ASSERT_GE(peaks.size(), 3u);
    const double measured = std::log(peaks[0] / peaks[2]) / 2.0;  // per period
    const double expected = 2 * M_PI * zeta / std::sqrt(1 - zeta * zeta);
    EXPECT_NEAR(measured / expected, 1.0, kind == DampingKind::node ? 0.08 : 0.05)
        << (kind == DampingKind::node ? "node" : "spring");
  }
}

}  // namespace
}  // namespace shellfrag::sim
