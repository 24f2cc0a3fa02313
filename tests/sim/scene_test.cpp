#include "shellfrag/sim/scene.hpp"

#include <gtest/gtest.h>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag::sim {
namespace {

std::string error_of(const std::string& toml) {
  return testing::error_message_of<Error>([&] {
    Config c = Config::from_string(toml, "s.toml");
    (void)read_scene(c);
  });
}

TEST(Scene, DefaultsAreThePapersTableAndResolvedKeysAreStored) {
  Config c = Config::from_string("[load]\nkind = \"impact\"\nenergy = 100.0\n", "s.toml");
  const Scene s = read_scene(c);
  EXPECT_EQ(s.nodes, 21000);
  EXPECT_DOUBLE_EQ(s.thickness, 5e-5);
  EXPECT_DOUBLE_EQ(s.density, 1300.0);
  EXPECT_DOUBLE_EQ(s.youngs_modulus, 1e9);
  EXPECT_DOUBLE_EQ(s.breaking_strain, 0.03);
  EXPECT_DOUBLE_EQ(s.damping, 0.1);
  EXPECT_EQ(s.loading, Loading::impact);
  EXPECT_DOUBLE_EQ(s.energy, 100.0);
  EXPECT_EQ(s.dt, 0.0);  // auto
  const std::string resolved = c.resolved();
  EXPECT_NE(resolved.find("dt = 'auto'"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("integrator = 'gear'"), std::string::npos) << resolved;
}

TEST(Scene, BadInputNamesKeyAndRange) {
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[mesh]\nnodse = 5\n").find("did you mean 'mesh.nodes'"),
            std::string::npos);
  EXPECT_NE(error_of("[load]\npressure = -1.0\n").find("load.pressure"), std::string::npos);
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[time]\ndt = \"fast\"\n").find("time.dt"), std::string::npos);
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[time]\nintegrator = \"euler\"\n").find("verlet"), std::string::npos);
  EXPECT_NE(error_of("[load]\nkind = \"impact\"\nvelocity = 1.0\nenergy = 2.0\n").find("both"), std::string::npos);
  EXPECT_NE(error_of("[load]\nkind = \"pressure\"\n").find("load.pressure"), std::string::npos);
  // A key only meaningful with another setting is unknown otherwise (not silently ignored).
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[mesh]\nmin_distance = 0.5\n").find("mesh.min_distance"),
            std::string::npos);
}

TEST(Scene, ImpactIsRadialUnlessItMeetsAPlate) {
  Config radial = Config::from_string("[load]\nkind = \"impact\"\nenergy = 100.0\n", "s.toml");
  EXPECT_EQ(read_scene(radial).impact, ImpactMotion::radial);
  // An option left out stays out of the resolved scene, which thus reads as before the option
  // existed (a sweep folder of that time resumes without running anything again).
  EXPECT_EQ(radial.resolved().find("impact = "), std::string::npos) << radial.resolved();
  EXPECT_EQ(radial.resolved().find("bending_rigidity"), std::string::npos) << radial.resolved();
  EXPECT_EQ(radial.resolved().find("angular_stiffness"), std::string::npos) << radial.resolved();
  Config plate = Config::from_string(
      "[load]\nkind = \"impact\"\nenergy = 100.0\nimpact = \"plate\"\nplate_stiffness = 3.0\n", "s.toml");
  const Scene s = read_scene(plate);
  EXPECT_NE(plate.resolved().find("impact = 'plate'"), std::string::npos) << plate.resolved();
  EXPECT_EQ(s.impact, ImpactMotion::plate);
  EXPECT_DOUBLE_EQ(s.plate_stiffness, 3.0);
  EXPECT_NE(error_of("[load]\nkind = \"impact\"\nenergy = 1.0\nimpact = \"wall\"\n").find("plate"), std::string::npos);
  EXPECT_NE(error_of("[load]\nkind = \"impact\"\nvelocity = -5.0\nimpact = \"plate\"\n").find("load.velocity = -5"),
            std::string::npos);
  const std::string soft =
      error_of("[load]\nkind = \"impact\"\nenergy = 1.0\nimpact = \"plate\"\nplate_stiffness = 0.001\n");
  EXPECT_NE(soft.find("load.plate_stiffness"), std::string::npos) << soft;
  EXPECT_NE(soft.find("[0.01, 100]"), std::string::npos) << soft;
  // The plate's keys mean nothing to a radial impact or a pressure load: unknown there.
  EXPECT_NE(error_of("[load]\nkind = \"impact\"\nenergy = 1.0\nplate_stiffness = 2.0\n").find("load.plate_stiffness"),
            std::string::npos);
  EXPECT_NE(error_of("[load]\npressure = 1.0\nimpact = \"plate\"\n").find("load.impact"), std::string::npos);
}

TEST(Scene, BendingAndAngularRigidityAreOffUnlessGiven) {
  Config plain = Config::from_string("[load]\npressure = 1.0\n", "s.toml");
  const Scene none = read_scene(plain);
  EXPECT_EQ(none.bending_rigidity, 0.0);
  EXPECT_EQ(none.angular_stiffness, 0.0);
  Config bent = Config::from_string("[load]\npressure = 1.0\n[material]\nbending_rigidity = 0.5\n", "s.toml");
  EXPECT_DOUBLE_EQ(read_scene(bent).bending_rigidity, 0.5);
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[material]\nbending_rigidity = -1.0\n").find("material.bending_rigidity"),
            std::string::npos);
  Config turned = Config::from_string("[load]\npressure = 1.0\n[material]\nangular_stiffness = 0.3\n", "s.toml");
  EXPECT_DOUBLE_EQ(read_scene(turned).angular_stiffness, 0.3);
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[material]\nangular_stiffness = 200.0\n").find("[0, 100]"),
            std::string::npos);
}

TEST(Scene, AutoStepTakesItsFractionOfTheLimitOnlyWhenNamed) {
  Config plain = Config::from_string("[load]\npressure = 1.0\n", "s.toml");
  EXPECT_EQ(read_scene(plain).auto_fraction, kAutoFraction);
  EXPECT_EQ(plain.resolved().find("auto_fraction"), std::string::npos) << plain.resolved();
  Config named = Config::from_string("[load]\npressure = 1.0\n[time]\nauto_fraction = 0.75\n", "s.toml");
  EXPECT_DOUBLE_EQ(read_scene(named).auto_fraction, 0.75);
  EXPECT_NE(named.resolved().find("auto_fraction = 0.75"), std::string::npos) << named.resolved();
  for (const char* bad : {"0.0", "1.5", "-0.5"}) {
    const std::string message = error_of(std::string("[load]\npressure = 1.0\n[time]\nauto_fraction = ") + bad + "\n");
    EXPECT_NE(message.find("time.auto_fraction"), std::string::npos) << message;
    EXPECT_NE(message.find("(0, 1]"), std::string::npos) << message;
  }
  const std::string fixed = error_of("[load]\npressure = 1.0\n[time]\ndt = 1e-7\nauto_fraction = 0.75\n");
  EXPECT_NE(fixed.find("time.auto_fraction applies to time.dt = \"auto\" only"), std::string::npos) << fixed;
}

TEST(Scene, DampingIsGivenByOneMeasureAndASetReplacesTheFilesOther) {
  Config c = Config::from_string("[load]\npressure = 1.0\n[damping]\nratio = 0.3\nkind = \"node\"\n", "s.toml");
  const Scene s = read_scene(c);
  EXPECT_EQ(s.damping_measure, DampingMeasure::ratio);
  EXPECT_DOUBLE_EQ(s.damping, 0.3);
  EXPECT_EQ(s.damping_kind, DampingKind::node);
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[damping]\nratio = 0.3\ngamma = 0.1\n").find("both given"),
            std::string::npos);
  // --set of one measure replaces the file's other one (and only that one is stored).
  Config over = Config::from_string("[load]\npressure = 1.0\n[damping]\ngamma = 0.1\n", "s.toml");
  over.set("damping.ratio=0.2");
  const Scene o = read_scene(over);
  EXPECT_EQ(o.damping_measure, DampingMeasure::ratio);
  EXPECT_DOUBLE_EQ(o.damping, 0.2);
  EXPECT_EQ(over.resolved().find("gamma"), std::string::npos) << over.resolved();
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[damping]\nrate = -1.0\n").find("damping.rate"), std::string::npos);
  EXPECT_NE(error_of("[load]\npressure = 1.0\n[time]\nstop = \"never\"\n").find("time.stop"), std::string::npos);
  // Venting: a pressure key; an impact scene that gives it is refused, not silently ignored.
  Config vent = Config::from_string("[load]\npressure = 1.0\nventing = \"open_crack\"\n", "s.toml");
  EXPECT_EQ(read_scene(vent).venting, Venting::open_crack);
  Config shell = Config::from_string("[load]\npressure = 1.0\nventing = \"open_shell\"\n", "s.toml");
  EXPECT_EQ(read_scene(shell).venting, Venting::open_shell);
  EXPECT_NE(error_of("[load]\nkind = \"impact\"\nenergy = 1.0\nventing = \"open_crack\"\n").find("load.venting"),
            std::string::npos);
}

}  // namespace
}  // namespace shellfrag::sim
