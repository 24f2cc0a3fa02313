#include "shellfrag/sim/scene.hpp"

#include <gtest/gtest.h>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag::sim {
namespace {

std::string error_of(const std::string& toml) {
  try {
    Config c = Config::from_string(toml, "s.toml");
    (void)read_scene(c);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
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

}  // namespace
}  // namespace shellfrag::sim
