// Forces of the shell model on tiny hand-made systems, against hand-computed values.
#include "shellfrag/sim/shell_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "shellfrag/sim/fragments.hpp"
#include "shellfrag/sim/sphere_points.hpp"
#include "sim/two_node_mesh.hpp"

namespace shellfrag::sim {
namespace {

// Two nodes 2 m apart along x, one spring with w = 0.5 m: k = Y th w / L = 1e9 * 1e-3 * 0.25.
ShellMesh two_nodes() { return testing::two_node_mesh(2.0, 3.0); }

// One triangle in the plane z = 0 with legs 3 and 4 along x and y (area 6, normal +z) and its
// three springs.
ShellMesh right_triangle() {
  ShellMesh m;
  m.radius = 1.0;
  m.positions = {{0, 0, 0}, {3, 0, 0}, {0, 4, 0}};
  m.triangles = {{0, 1, 2}};
  m.springs = {{0, 1}, {0, 2}, {1, 2}};
  m.node_area = {1.0, 1.0, 1.0};
  m.rest_length = {3.0, 4.0, 5.0};
  m.dual_length = {1.0, 1.0, 1.0};
  return m;
}

ModelParameters parameters() {
  ModelParameters p;
  p.youngs_modulus = 1e9;
  p.thickness = 1e-3;
  p.density = 1000.0;
  p.breaking_strain = 0.03;
  return p;
}

// The force that the model's last evaluate() gave, m a per coordinate [N].
std::vector<double> model_force(const ShellModel& model) {
  std::vector<double> force(model.position.size());
  for (std::size_t k = 0; k < force.size(); ++k) force[k] = model.mass[k / 3] * model.acceleration[k];
  return force;
}

// Against -dE/dx by central differences of step h [m] at every stride-th coordinate: the largest
// gap and the largest force compared.
struct GradientGap {
  double worst = 0.0, largest = 0.0;
};
GradientGap gap_to_energy_gradient(ShellModel& model, const std::vector<double>& force, auto energy, double h,
                                   std::size_t stride) {
  GradientGap gap;
  for (std::size_t k = 0; k < model.position.size(); k += stride) {
    const double x = model.position[k];
    model.position[k] = x + h;
    const double up = energy();
    model.position[k] = x - h;
    const double down = energy();
    model.position[k] = x;
    gap.worst = std::max(gap.worst, std::abs(-(up - down) / (2.0 * h) - force[k]));
    gap.largest = std::max(gap.largest, std::abs(force[k]));
  }
  return gap;
}

TEST(ShellModel, TwoNodesSpringForceAndEnergy) {
  ShellModel model(two_nodes(), parameters());
  EXPECT_DOUBLE_EQ(model.mass[0], 1000.0 * 1e-3 * 2.0);
  EXPECT_DOUBLE_EQ(model.stiffness[0], 1e9 * 1e-3 * 0.5 / 2.0);
  // Stretch by 1% along x (below eps_c): tension k * 0.02 m pulls both nodes together.
  model.position[3] = 1.02;
  model.evaluate();
  const double tension = 2.5e5 * 0.02;
  EXPECT_NEAR(model.acceleration[0], tension / 2.0, 1e-9);   // node 0 pulled to +x
  EXPECT_NEAR(model.acceleration[3], -tension / 3.0, 1e-9);  // node 1 pulled to -x
  EXPECT_NEAR(model.elastic_energy(), 0.5 * 2.5e5 * 0.02 * 0.02, 1e-9);
  EXPECT_TRUE(model.breaks().empty());
}

TEST(ShellModel, SpringBreaksAboveTheCriticalStrainForGood) {
  ShellModel model(two_nodes(), parameters());
  model.position[3] = 1.0 + 2.0 * 0.031;  // strain 0.031 > 0.03
  model.set_clock(7, 0.5);
  model.evaluate();
  ASSERT_EQ(model.breaks().size(), 1u);
  EXPECT_EQ(model.breaks()[0].step, 7);
  EXPECT_DOUBLE_EQ(model.breaks()[0].time, 0.5);
  EXPECT_NEAR(model.breaks()[0].strain, 0.031, 1e-12);
  EXPECT_NEAR(model.broken_energy(), 0.5 * 2.5e5 * 0.062 * 0.062, 1e-9);
  EXPECT_EQ(model.acceleration[0], 0.0);
  model.position[3] = 1.0;  // back to rest: still broken
  model.evaluate();
  EXPECT_EQ(model.intact_count(), 0u);
  EXPECT_EQ(model.breaks().size(), 1u);
}

// evaluate(false) (Gear's start-up): the overstretched spring still pulls, nothing is booked.
TEST(ShellModel, EvaluationWithoutBreakingHasNoSideEffects) {
  ShellModel model(two_nodes(), parameters());
  model.position[3] = 1.0 + 2.0 * 0.031;  // strain 0.031 > 0.03
  model.evaluate(/*break_springs=*/false);
  EXPECT_NEAR(model.acceleration[0], 2.5e5 * 0.062 / 2.0, 1e-9);
  EXPECT_TRUE(model.breaks().empty());
  EXPECT_EQ(model.broken_energy(), 0.0);
  EXPECT_EQ(model.intact_count(), 1u);
  model.evaluate();  // the ordinary evaluation still breaks it
  EXPECT_EQ(model.breaks().size(), 1u);
}

TEST(ShellModel, SpringDashpotOpposesElongationRate) {
  auto p = parameters();
  p.damping = 0.5;
  ShellModel model(two_nodes(), p);
  model.velocity[3] = 3.0;  // spring lengthening at 3 m/s, at rest length
  model.evaluate();
  EXPECT_NEAR(model.acceleration[0], 0.5 * 3.0 / 2.0, 1e-12);
  EXPECT_NEAR(model.acceleration[3], -0.5 * 3.0 / 3.0, 1e-12);
  EXPECT_NEAR(model.dissipation_power(), 0.5 * 9.0, 1e-12);
  model.velocity[3] = 0.0;  // rigid translation along y: no damping of free flight
  model.velocity[1] = model.velocity[4] = 4.0;
  model.evaluate();
  EXPECT_EQ(model.dissipation_power(), 0.0);
}

TEST(ShellModel, NodeDampingOpposesVelocity) {
  auto p = parameters();
  p.damping = 0.5;
  p.damping_kind = DampingKind::node;
  ShellModel model(two_nodes(), p);
  model.velocity[1] = 4.0;  // node 0 along y
  model.evaluate();
  EXPECT_NEAR(model.acceleration[1], -0.5 * 4.0 / 2.0, 1e-12);
  EXPECT_NEAR(model.dissipation_power(), 0.5 * 16.0, 1e-12);
}

// The plate sits at the lowest node's height (both at z = 0 here) and pushes a node below it
// up by k_w d, k_w = plate_stiffness * (its springs' stiffness); a node above feels nothing.
TEST(ShellModel, PlatePushesUpOnlyTheNodesBelowIt) {
  auto p = parameters();
  p.plate_stiffness = 2.0;
  ShellModel model(two_nodes(), p);
  EXPECT_EQ(model.plate.height, 0.0);
  const double k_w = 2.0 * 2.5e5;
  ASSERT_EQ(model.plate_stiffness.size(), 2u);
  EXPECT_DOUBLE_EQ(model.plate_stiffness[0], k_w);
  EXPECT_DOUBLE_EQ(model.plate_stiffness[1], k_w);
  // The same state without a plate: the term is absent there (no per-node stiffness, no
  // energy), so the difference of the accelerations is the plate's force alone.
  ShellModel free(two_nodes(), parameters());
  EXPECT_TRUE(free.plate_stiffness.empty());
  for (ShellModel* m : {&model, &free}) {
    m->position[2] = -0.01;  // node 0 sinks 1 cm into the plate
    m->position[5] = 0.01;   // node 1 floats 1 cm above it (the spring tilts a little)
    m->evaluate();
  }
  EXPECT_NEAR(model.acceleration[2] - free.acceleration[2], k_w * 0.01 / 2.0, 1e-9);
  EXPECT_EQ(model.acceleration[5], free.acceleration[5]);
  EXPECT_EQ(model.acceleration[0], free.acceleration[0]);
  EXPECT_NEAR(model.plate_energy(), 0.5 * k_w * 0.01 * 0.01, 1e-12);
  EXPECT_EQ(free.plate_energy(), 0.0);
}

// One triangle in the plane z = 0 with legs 3 and 4 along x and y: area 6, normal +z; each
// node gets P0 * 6 / 3 along +z.
TEST(ShellModel, OneTrianglePressure) {
  const ShellMesh m = right_triangle();
  auto p = parameters();
  p.pressure = 100.0;
  ShellModel model(m, p);
  model.evaluate();
  const double mass = 1000.0 * 1e-3;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(model.acceleration[3 * i], 0.0, 1e-12);
    EXPECT_NEAR(model.acceleration[3 * i + 1], 0.0, 1e-12);
    EXPECT_NEAR(model.acceleration[3 * i + 2], 100.0 * 6.0 / 3.0 / mass, 1e-9);
  }
  // Power F . v: moving node 2 along +z at 2 m/s gives 200 N * 2 m/s.
  model.velocity[8] = 2.0;
  model.evaluate();
  EXPECT_NEAR(model.pressure_power(), 200.0 * 2.0, 1e-9);
  EXPECT_NEAR(model.volume(), 0.0, 1e-12);  // the plane passes through 0
}

// Venting: stretch the 3-4-5 triangle along x until edge 0-1 breaks (3 -> 3.2 m, strain 0.067).
// broken_edge: the gas escapes at once. open_crack: it pushes (P0 A / 3 per node along z, A the
// current area 6.4 m^2) until the area exceeds (1 + 2 eps_c)^2 A0 = 6.74 m^2 (x = 3.5: 7 m^2).
TEST(ShellModel, PressureVentsAtABrokenEdgeOrWhereTheCrackOpens) {
  const ShellMesh m = right_triangle();
  const double mass = 1000.0 * 1e-3;
  for (const Venting venting : {Venting::broken_edge, Venting::open_crack}) {
    auto p = parameters();
    p.pressure = 100.0;
    p.venting = venting;
    ShellModel model(m, p);
    model.position[3] = 3.2;
    model.evaluate();
    ASSERT_EQ(model.breaks().size(), 1u);
    const double pushed = venting == Venting::open_crack ? 100.0 * 6.4 / 3.0 / mass : 0.0;
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(model.acceleration[3 * i + 2], pushed, 1e-9);
    model.position[3] = 3.5;
    model.evaluate();
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(model.acceleration[3 * i + 2], 0.0, 1e-12);
  }
}

// Newton's third law: the spring forces of a randomly deformed mesh sum to zero (no pressure).
TEST(ShellModel, TotalSpringForceIsZero) {
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(600, 1.0, 9), 1.0);
  auto p = parameters();
  p.breaking_strain = 10.0;
  p.damping = 0.1;
  ShellModel model(mesh, p);
  std::mt19937_64 engine(1);
  for (auto& x : model.position) x += 1e-3 * (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5);
  for (auto& v : model.velocity) v = static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5;
  model.evaluate();
  const std::size_t n = model.node_count();
  double scale = 0.0;
  for (int d = 0; d < 3; ++d) {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      total += model.mass[i] * model.acceleration[3 * i + d];
      scale += std::abs(model.mass[i] * model.acceleration[3 * i + d]);
    }
    EXPECT_NEAR(total, 0.0, 1e-12 * scale) << "component " << d;
  }
  EXPECT_GT(scale, 0.0);
}

// The bending hinges on a randomly deformed sphere: the force is minus the gradient of
// bending_energy() (central differences), zero at rest and under a uniform expansion (angles
// unchanged), and it exerts no net force or torque.
TEST(ShellModel, BendingForceIsTheGradientOfItsEnergy) {
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(200, 1.0, 4), 1.0);
  auto p = parameters();
  p.breaking_strain = 10.0;
  p.youngs_modulus = 0.0;  // springs without stiffness: the bending term alone
  p.bending_rigidity = 2.0;
  ShellModel model(mesh, p);
  ASSERT_EQ(model.hinges.size(), model.spring_count());  // a closed shell: one hinge per edge
  const std::vector<double> rest = model.position;
  std::mt19937_64 engine(5);
  for (auto& x : model.position) x += 2e-2 * (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5);
  model.evaluate();
  const std::vector<double> force = model_force(model);
  ASSERT_GT(model.bending_energy(), 0.0);
  const GradientGap gap = gap_to_energy_gradient(
      model, force, [&] { return model.bending_energy(); }, 1e-6, 7);
  const double largest = gap.largest;
  EXPECT_LT(gap.worst, 1e-6 * largest);
  std::array<double, 3> total{}, torque{};
  for (std::size_t i = 0; i < model.node_count(); ++i) {
    const double* x = &model.position[3 * i];
    const double* f = &force[3 * i];
    for (int d = 0; d < 3; ++d) total[d] += f[d];
    torque[0] += x[1] * f[2] - x[2] * f[1];
    torque[1] += x[2] * f[0] - x[0] * f[2];
    torque[2] += x[0] * f[1] - x[1] * f[0];
  }
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(total[d], 0.0, 1e-10 * largest) << d;
    EXPECT_NEAR(torque[d], 0.0, 1e-10 * largest) << d;
  }
  // At rest, and blown up uniformly by 30%, every angle is its rest angle: no force, no energy
  // (to round-off, 1e-12 of the deformed state's largest force).
  for (const double scale : {1.0, 1.3}) {
    for (std::size_t k = 0; k < rest.size(); ++k) model.position[k] = scale * rest[k];
    model.evaluate();
    EXPECT_LT(model.bending_energy(), 1e-20) << scale;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      EXPECT_LT(std::abs(model.mass[k / 3] * model.acceleration[k]), 1e-12 * largest) << scale << " " << k;
    }
  }
}

// Two triangles (a, b, c) and (b, a, d) flat in z = 0 share the edge ab (length 1, areas 0.4
// each): one hinge, k_h = 2 D 1^2 / 0.8. Folding d about ab by alpha costs k_h alpha^2 / 2; the
// hinge is lost for good when a spring of either triangle breaks (its energy then joins the
// broken energy) or when a triangle is crushed below a quarter of its area.
ShellMesh two_triangles() {
  ShellMesh m;
  m.radius = 1.0;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.8, 0}, {0.5, -0.8, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  m.springs = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}};
  m.node_area = {1.0, 1.0, 1.0, 1.0};
  for (const auto& [i, j] : m.springs) {
    m.rest_length.push_back(std::hypot(m.positions[j][0] - m.positions[i][0], m.positions[j][1] - m.positions[i][1]));
  }
  m.dual_length = {0.5, 0.5, 0.5, 0.5, 0.5};
  return m;
}

TEST(ShellModel, HingeBendsLikeAFoldAndIsLostWithItsTriangles) {
  auto p = parameters();
  p.bending_rigidity = 3.0;
  const double k_h = 2.0 * 3.0 / 0.8;
  const auto fold = [](ShellModel& model, double alpha) {
    model.position[10] = -0.8 * std::cos(alpha);
    model.position[11] = 0.8 * std::sin(alpha);
  };
  ShellModel model(two_triangles(), p);
  ASSERT_EQ(model.hinges.size(), 1u);
  EXPECT_DOUBLE_EQ(model.hinges[0].stiffness, k_h);
  for (const double alpha : {0.3, -0.2, 1.0}) {
    fold(model, alpha);
    model.evaluate();
    EXPECT_NEAR(model.bending_energy(), 0.5 * k_h * alpha * alpha, 1e-12) << alpha;
    // The fold's moment k_h alpha turns d back: the force on d is k_h alpha / 0.8 (lever arm
    // 0.8), across the triangle (a, b, d).
    const double force_z = model.mass[3] * model.acceleration[11], force_y = model.mass[3] * model.acceleration[10];
    EXPECT_NEAR(std::hypot(force_y, force_z), k_h * std::abs(alpha) / 0.8, 1e-9) << alpha;
    EXPECT_LT(force_z * alpha, 0.0) << alpha;
  }
  // Crushing c towards ab (area 0.075 < 0.4 / 4) frees the fold for good; an evaluation that
  // may not break (Gear's start-up) changes nothing of that.
  ShellModel crushed(two_triangles(), p);
  fold(crushed, 0.3);
  crushed.position[7] = 0.15;
  crushed.evaluate(/*break_springs=*/false);
  EXPECT_EQ(crushed.hinge_intact[0], 1);
  EXPECT_EQ(crushed.broken_energy(), 0.0);
  crushed.evaluate();
  EXPECT_EQ(crushed.hinge_intact[0], 0);
  EXPECT_EQ(crushed.bending_energy(), 0.0);
  EXPECT_EQ(crushed.acceleration[11], 0.0);
  EXPECT_TRUE(crushed.breaks().empty());  // no spring broke
  // A broken spring of triangle (a, b, d): the hinge's energy at that moment is lost with it.
  ShellModel broken(two_triangles(), p);
  fold(broken, 0.3);
  broken.evaluate();
  const double held = broken.bending_energy();
  broken.position[0] = -0.1;  // a moves away from d and c: ad and ac stretch past eps_c
  const double at_break = ShellModel(broken).bending_energy();  // the same state, nothing broken yet
  broken.evaluate();
  ASSERT_FALSE(broken.breaks().empty());
  EXPECT_EQ(broken.hinge_intact[0], 0);
  EXPECT_EQ(broken.bending_energy(), 0.0);
  double springs_lost = 0.0;
  for (const auto& b : broken.breaks()) {
    const auto s = static_cast<std::size_t>(b.spring);
    const double stretch = b.strain * broken.rest_length[s];
    springs_lost += 0.5 * broken.stiffness[s] * stretch * stretch;
  }
  EXPECT_GT(held, 0.0);
  EXPECT_GT(at_break, 0.0);
  EXPECT_NEAR(broken.broken_energy() - springs_lost, at_break, 1e-9 * broken.broken_energy());
  broken.position[0] = 0.0;  // back where it was: the fold stays free
  broken.evaluate();
  EXPECT_EQ(broken.bending_energy(), 0.0);
}

// The angular springs on a randomly deformed sphere: the force is minus the gradient of the
// elastic plus angular energy, and beside the same model without them the difference vanishes
// at rest and under a uniform expansion (every corner keeps its angle).
TEST(ShellModel, AngularForceIsTheGradientOfItsEnergy) {
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(200, 1.0, 4), 1.0);
  auto p = parameters();
  p.breaking_strain = 10.0;
  ShellModel central(mesh, p);
  p.angular_stiffness = 0.5;
  ShellModel model(mesh, p);
  ASSERT_EQ(model.corners.size(), 3 * model.triangles.size());
  const std::vector<double> rest = model.position;
  std::mt19937_64 engine(6);
  for (auto& x : model.position) x += 2e-2 * (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5);
  model.evaluate();
  ASSERT_GT(model.angular_energy(), 0.0);
  const auto energy = [&] { return model.elastic_energy() + model.angular_energy(); };
  const GradientGap gap = gap_to_energy_gradient(model, model_force(model), energy, 1e-7, 7);
  const double largest = gap.largest;
  EXPECT_LT(gap.worst, 1e-6 * largest);
  for (const double scale : {1.0, 1.2}) {
    for (std::size_t k = 0; k < rest.size(); ++k) model.position[k] = central.position[k] = scale * rest[k];
    model.evaluate();
    central.evaluate();
    EXPECT_LT(model.angular_energy(), 1e-12 * model.elastic_energy() + 1e-20) << scale;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      EXPECT_LT(std::abs(model.mass[k / 3] * (model.acceleration[k] - central.acceleration[k])), 1e-12 * largest)
          << scale << " " << k;
    }
  }
}

// The angular pass takes its triangles four lanes at a time (sim/src/lanes.hpp). With 398
// triangles (N = 201) the last group is half empty, and a cap torn off along its rim mixes lost
// corners, live ones and triangles with no corner left in the same groups: the force must
// still be the gradient of the energy of the corners that remain, and the energy of the lost
// ones must be booked as broken.
TEST(ShellModel, AngularForceStaysTheGradientWithLostCornersAndAPartLastLane) {
  const ShellMesh mesh = build_shell_mesh(uniform_sphere_points(201, 1.0, 4), 1.0);
  auto p = parameters();
  p.angular_stiffness = 0.5;
  p.breaking_strain = 0.05;
  ShellModel model(mesh, p);
  ASSERT_NE(model.triangles.size() % 4, 0u);
  for (std::size_t i = 0; i < model.mass.size(); ++i) {
    if (model.position[3 * i + 2] > 0.5) model.position[3 * i + 2] += 0.1;  // the cap moves off rigidly
  }
  model.evaluate();  // breaks the rim's springs and loses their corners
  std::size_t lost = 0;
  for (const auto alive : model.corner_intact) lost += alive == 0 ? 1 : 0;
  ASSERT_GT(lost, 0u);
  ASSERT_LT(lost, model.corners.size());
  EXPECT_GT(model.broken_energy(), 0.0);
  std::size_t emptied = 0;  // triangles with no corner left
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    const auto* alive = &model.corner_intact[3 * t];
    emptied += (alive[0] | alive[1] | alive[2]) == 0 ? 1 : 0;
  }
  EXPECT_GT(emptied, 0u);
  std::mt19937_64 engine(8);
  for (auto& x : model.position) x += 2e-3 * (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5);
  model.evaluate(/*break_springs=*/false);
  ASSERT_GT(model.angular_energy(), 0.0);
  const auto energy = [&] { return model.elastic_energy() + model.angular_energy(); };
  const GradientGap gap = gap_to_energy_gradient(model, model_force(model), energy, 1e-7, 1);
  EXPECT_LT(gap.worst, 1e-6 * gap.largest);
}

// The gather adds a node's first eight rows of each list without a branch and the rest in a
// loop (sim/src/shell_model.cpp, add_rows). A bipyramid over a ring of 10 nodes gives its two
// poles 10 springs, 10 triangles and 10 corner rows each: with the springs, the angular term and
// the pressure on, the force must be the gradient of E_el + E_angular - P0 V at every node
// (the pressure force P0 A n / 3 per node is P0 grad V on a closed surface).
TEST(ShellModel, ForceIsTheGradientAtNodesWithMoreThanEightNeighbours) {
  constexpr int kRing = 10;
  std::vector<Vec3> points{{0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}};
  for (int k = 0; k < kRing; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / kRing;
    points.push_back({std::cos(phi), std::sin(phi), 0.0});
  }
  const ShellMesh mesh = build_shell_mesh(points, 1.0);
  ASSERT_EQ(mesh.triangles.size(), 2u * kRing);
  auto p = parameters();
  p.breaking_strain = 10.0;  // nothing breaks, no triangle vents
  p.angular_stiffness = 0.5;
  p.pressure = 2e4;
  p.venting = Venting::open_crack;
  ShellModel model(mesh, p);
  std::vector<int> degree(model.node_count(), 0);
  for (std::size_t s = 0; s < model.spring_count(); ++s) {
    ++degree[static_cast<std::size_t>(model.spring_i[s])];
    ++degree[static_cast<std::size_t>(model.spring_j[s])];
  }
  ASSERT_EQ(*std::max_element(degree.begin(), degree.end()), kRing);
  std::mt19937_64 engine(9);
  for (auto& x : model.position) x += 2e-2 * (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5);
  model.evaluate(/*break_springs=*/false);
  const auto energy = [&] { return model.elastic_energy() + model.angular_energy() - p.pressure * model.volume(); };
  const GradientGap gap = gap_to_energy_gradient(model, model_force(model), energy, 1e-7, 1);
  ASSERT_GT(gap.largest, 0.0);
  EXPECT_LT(gap.worst, 1e-6 * gap.largest);
}

// One triangle with angular springs: k_a = K K' / (K + K') with K = 2 lambda k L^2 of each arm
// (the arms in series) at each corner; a
// broken spring takes the two corners it bounds with it, their energy at that moment joining
// the broken energy, and the third corner (between two intact springs) stays.
TEST(ShellModel, CornersAreLostWithTheirSprings) {
  auto p = parameters();
  p.angular_stiffness = 0.2;
  ShellModel model(right_triangle(), p);
  ASSERT_EQ(model.corners.size(), 3u);
  // Corner at node 0 between 0-1 (L = 3, k = Y th 1 / 3) and 0-2 (L = 4, k = Y th 1 / 4).
  const double k01 = 1e9 * 1e-3 / 3.0, k02 = 1e9 * 1e-3 / 4.0;
  const double arm01 = 2 * 0.2 * k01 * 9.0, arm02 = 2 * 0.2 * k02 * 16.0;
  EXPECT_NEAR(model.corners[0].stiffness, arm01 * arm02 / (arm01 + arm02), 1e-6);
  // Corner at node 1 between 1-2 (L = 5, k = Y th 1 / 5) and 1-0: the series rule lets the
  // softer arm (1-0: k L^2 = Y th 3 against Y th 5) hold it below the arithmetic mean.
  const double k12 = 1e9 * 1e-3 / 5.0, arm12 = 2 * 0.2 * k12 * 25.0;
  EXPECT_NEAR(model.corners[1].stiffness, arm12 * arm01 / (arm12 + arm01), 1e-6);
  EXPECT_LT(model.corners[1].stiffness, 0.5 * (arm12 + arm01) / 2);
  EXPECT_NEAR(model.corners[0].rest_cosine, 0.0, 1e-12);  // a right angle
  EXPECT_DOUBLE_EQ(model.corners[0].cosine_stiffness, model.corners[0].stiffness);
  model.position[6] = 0.5;  // node 2 moves along x and z: every corner's angle changes
  model.position[8] = 0.3;
  model.position[3] = 3.0 * 1.031;  // node 1 stretches 0-1 past eps_c (and 1-2 with it)
  const double at_break = ShellModel(model).angular_energy();
  model.evaluate(/*break_springs=*/false);  // Gear's start-up: nothing broken, nothing lost
  EXPECT_TRUE(model.breaks().empty());
  EXPECT_EQ(model.broken_energy(), 0.0);
  for (const auto alive : model.corner_intact) EXPECT_EQ(alive, 1);
  model.evaluate();
  ASSERT_FALSE(model.breaks().empty());
  double springs_lost = 0.0;
  std::vector<std::uint8_t> broken(3, 0);
  for (const auto& b : model.breaks()) {
    const auto s = static_cast<std::size_t>(b.spring);
    broken[s] = 1;
    const double stretch = b.strain * model.rest_length[s];
    springs_lost += 0.5 * model.stiffness[s] * stretch * stretch;
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& springs = model.corners[c].springs;
    const bool lost = broken[static_cast<std::size_t>(springs[0])] || broken[static_cast<std::size_t>(springs[1])];
    EXPECT_EQ(model.corner_intact[c], lost ? 0 : 1) << c;
  }
  const double kept = model.angular_energy();
  EXPECT_LT(kept, at_break);
  EXPECT_NEAR(model.broken_energy() - springs_lost, at_break - kept, 1e-9 * model.broken_energy());
}

TEST(Fragments, ComponentsOrderedByMassAndSummingToTheTotal) {
  // Chain 0-1-2 and pair 3-4 and single 5; springs 2-3 broken.
  const std::vector<std::int32_t> i{0, 1, 2, 3}, j{1, 2, 3, 4};
  const std::vector<std::uint8_t> intact{1, 1, 0, 1};
  const std::vector<double> mass{1.0, 1.0, 1.0, 5.0, 0.5, 0.25};
  const Fragments f = find_fragments(i, j, intact, mass);
  ASSERT_EQ(f.mass.size(), 3u);
  EXPECT_EQ(f.mass, (std::vector<double>{5.5, 3.0, 0.25}));
  EXPECT_EQ(f.node_count, (std::vector<std::int64_t>{2, 3, 1}));
  EXPECT_EQ(f.node_fragment, (std::vector<std::int32_t>{1, 1, 1, 0, 0, 2}));
}

}  // namespace
}  // namespace shellfrag::sim
