#pragma once
// The engine state of the shell DEM: node positions, velocities and accelerations (x, y, z of
// a node side by side: a spring reads both its nodes from two cache lines), per-spring and
// per-node data in separate arrays, the springs sorted by their first node along the mesh's
// space-filling-curve numbering, and the force terms a scene uses. evaluate() computes the accelerations of the current
// state and breaks every spring whose strain exceeds eps_c (PRE 71, 016108, section "Simulations").
//
// Determinism: every loop runs over fixed blocks (kBlock items) whose partial sums are added
// in block order, and each node gathers its forces in a fixed order, so the result is the
// same bit for bit with any number of threads.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shellfrag/sim/force_terms.hpp"
#include "shellfrag/sim/scene.hpp"
#include "shellfrag/sim/shell_mesh.hpp"

namespace shellfrag::sim {

// The physical parameters the model needs, in SI units (taken from a Scene).
struct ModelParameters {
  double youngs_modulus = 1e9;    // Y [Pa]
  double thickness = 5e-5;        // th [m]
  double density = 1300.0;        // rho [kg/m^3]
  double breaking_strain = 0.03;  // eps_c
  double pressure = 0.0;          // P0 [Pa]; 0: no pressure term at all
  Venting venting = Venting::broken_edge;
  double damping = 0.0;  // gamma [kg/s]; 0: no damping term at all
  DampingKind damping_kind = DampingKind::spring;
  // Plate bending rigidity D [J] of the hinges (force_terms.hpp, HingeBending); 0: no bending
  // term at all (the paper's net of springs).
  double bending_rigidity = 0.0;
  // Angular rigidity lambda of the triangles' corners, k_a = K_ij K_ik / (K_ij + K_ik) with
  // K = 2 lambda k L^2 of each arm (force_terms.hpp, CornerAngle) [1]; 0: no angular term at all.
  double angular_stiffness = 0.0;
  // Impact on a plate: k_w,i = plate_stiffness * sum_j k_ij [1]; 0: no plate term at all.
  double plate_stiffness = 0.0;
  int threads = 1;
  // Below this many nodes everything runs on one thread: a step is then too short for the
  // fork/join of a thread team to pay (results are the same either way).
  std::int64_t parallel_min_nodes = 5000;
  // Drop broken springs from the spring loop and triangles without corners from the angular
  // pass from time to time (no effect on the results; off only to test exactly that).
  bool compact_broken_terms = true;
};

// The damping term a model has, decided once from ModelParameters (damping > 0 and its kind):
// none, a dashpot on every intact spring (SpringDashpot) or a drag on every node (NodeDamping).
enum class DampingTerm { none, spring_dashpot, node };

// One broken spring: when, which, and its strain at that moment.
struct SpringBreak {
  std::int64_t step = 0;
  double time = 0.0;  // [s]
  std::int32_t spring = 0;
  double strain = 0.0;
};

class ShellModel {
 public:
  static constexpr std::size_t kBlock = 1024;  // items per block of a deterministic reduction

  // Node mass m_i = rho th A_i [kg]; spring stiffness k_ij = Y th w_ij / L_ij [N/m].
  ShellModel(const ShellMesh& mesh, const ModelParameters& parameters);

  [[nodiscard]] std::size_t node_count() const { return nodes_; }
  [[nodiscard]] std::size_t spring_count() const { return spring_i.size(); }
  [[nodiscard]] std::array<double, 3> node_position(std::int32_t node) const {  // x of one node [m]
    const auto i = 3 * static_cast<std::size_t>(node);
    return {position[i], position[i + 1], position[i + 2]};
  }
  [[nodiscard]] const ModelParameters& parameters() const { return parameters_; }
  [[nodiscard]] DampingTerm damping_term() const { return damping_term_; }
  [[nodiscard]] int threads() const { return team_; }  // threads the loops use

  // State: 3N values each, node i at [3i, 3i+2] (x, y, z) [m, m/s, m/s^2].
  std::vector<double> position, velocity, acceleration;
  // Per node [kg] and per spring (i < j; stiffness [N/m], rest length [m], intact 1 / broken 0).
  std::vector<double> mass, inverse_mass;
  std::vector<std::int32_t> spring_i, spring_j;
  std::vector<double> stiffness, rest_length;
  std::vector<std::uint8_t> intact;
  std::vector<std::array<std::int32_t, 3>> triangles;
  // The plate (only with parameters().plate_stiffness > 0): its height, the lowest node's z at
  // construction [m], and each node's contact stiffness k_w,i [N/m] (empty without a plate).
  PlateContact plate;
  std::vector<double> plate_stiffness;
  // Bending hinges (only with parameters().bending_rigidity > 0): one per spring between its two
  // triangles, with the nodes (c, a, b, d) of the chain c-a-b-d, the five springs of the two
  // triangles, k_h = 2 D L0^2 / (A1 + A2) [J] and the rest angle phi0 [rad]. A hinge bends
  // while all five springs are intact (a crack through either triangle frees the fold) and is
  // lost for good after; its energy then joins broken_energy().
  struct Hinge {
    std::array<std::int32_t, 4> nodes{};
    std::array<std::int32_t, 5> springs{};
    double stiffness = 0.0;
    double rest_angle = 0.0;
    std::array<double, 2> rest_area2{};  // (2 A)^2 of its triangles at rest [m^4]
  };
  std::vector<Hinge> hinges;
  std::vector<std::uint8_t> hinge_intact;
  // Angular springs (only with parameters().angular_stiffness > 0): one per corner i of each
  // triangle (i, j, k), with its springs ij and ik, k_a / sin^2 theta0 [J], cos theta0 and the
  // triangle's (2 A)^2 at rest. A corner acts while both springs are intact and its triangle is
  // not crushed below a quarter of its rest area, and is lost for good after (its energy then
  // joins broken_energy()).
  struct Corner {
    std::array<std::int32_t, 3> nodes{};
    std::array<std::int32_t, 2> springs{};
    double stiffness = 0.0;         // k_a = K_ij K_ik / (K_ij + K_ik), K = 2 lambda k L^2 [J]
    double cosine_stiffness = 0.0;  // k_a / sin^2 theta0 [J]
    double rest_cosine = 0.0;
    double rest_cross2 = 0.0;  // [m^4]
  };
  std::vector<Corner> corners;
  std::vector<std::uint8_t> corner_intact;

  // The step and time stamped on breaks found by the next evaluate().
  void set_clock(std::int64_t step, double time) {
    step_ = step;
    time_ = time;
  }
  // acceleration = F(position, velocity) / m; breaks springs with strain > eps_c (for good).
  // With break_springs = false nothing is broken or booked (breaks, broken energy, compaction
  // untouched): a side-effect-free evaluation of the current state's intact springs, for an
  // integrator's start-up (Gear's derivatives); the powers are then those of that state.
  void evaluate(bool break_springs = true);

  // Results of the last evaluate() and the history of breaks.
  [[nodiscard]] double dissipation_power() const { return dissipation_power_; }  // [W]
  [[nodiscard]] double pressure_power() const { return pressure_power_; }        // sum F . v [W]
  [[nodiscard]] const std::vector<SpringBreak>& breaks() const { return breaks_; }
  // sum k (L-L0)^2/2 of the springs at their break, plus the hinges' energy when lost [J]
  [[nodiscard]] double broken_energy() const { return broken_energy_; }
  [[nodiscard]] std::size_t intact_count() const { return spring_count() - breaks_.size(); }

  // The gas leaves the whole shell (Venting::open_shell, once it has come apart): from the next
  // evaluate() on, no triangle is pushed and the pressure does no more work.
  void vent_everywhere();
  [[nodiscard]] bool gas_escaped() const { return gas_escaped_; }

  // Observables (deterministic reductions).
  [[nodiscard]] double kinetic_energy() const;  // sum m |v|^2 / 2 [J]
  [[nodiscard]] double elastic_energy() const;  // sum over intact springs k (L-L0)^2 / 2 [J]
  [[nodiscard]] double bending_energy() const;  // sum over bending hinges k_h (phi - phi0)^2 / 2 [J]; 0 without
  // sum over corners k_a (cos theta - cos theta0)^2 / (2 sin^2 theta0) [J]; 0 without
  [[nodiscard]] double angular_energy() const;
  [[nodiscard]] double plate_energy() const;                     // sum k_w,i d_i^2 / 2 [J]; 0 without a plate
  [[nodiscard]] double max_strain() const;                       // largest (L-L0)/L0 of an intact spring, 0 if none
  [[nodiscard]] double volume() const;                           // sum over triangles a.(b x c) / 6 [m^3]
  [[nodiscard]] std::array<double, 3> momentum() const;          // [kg m/s]
  [[nodiscard]] std::array<double, 3> angular_momentum() const;  // about 0 [kg m^2/s]
  [[nodiscard]] double total_mass() const { return total_mass_; }

 private:
  template <class Dashpot>
  void spring_pass(const Dashpot& dashpot, bool break_springs);
  void pressure_pass();
  void bending_pass(bool break_springs);
  void build_hinges();
  void angular_pass(bool break_springs);
  // One block's lane groups [first_group, end_group); the energy of the corners it lost, and
  // in `died` the triangles that lost their last corner.
  double angular_block(std::size_t first_group, std::size_t end_group, bool break_springs, std::int32_t& died);
  void build_corners();
  void rebuild_corner_lanes();
  [[nodiscard]] CornerAngle::Cosine corner_cosine(const Corner& corner) const;
  // Both springs intact and the triangle not crushed below a quarter of its rest area.
  [[nodiscard]] bool corner_whole(const Corner& corner, double cross2) const;  // cross2 = (2 A)^2 now [m^4]
  [[nodiscard]] bool corner_springs_intact(const Corner& corner) const {
    return intact[static_cast<std::size_t>(corner.springs[0])] != 0 &&
           intact[static_cast<std::size_t>(corner.springs[1])] != 0;
  }
  // Triangle t still has a corner (the angular pass keeps it until rebuild_corner_lanes).
  [[nodiscard]] bool has_corner(std::size_t t) const {
    return (corner_intact[3 * t] | corner_intact[3 * t + 1] | corner_intact[3 * t + 2]) != 0;
  }
  // (2 A)^2 below which the corner's triangle is crushed [m^4]
  [[nodiscard]] static double crushed_cross2(const Corner& corner) { return kCrushedArea2 * corner.rest_cross2; }
  [[nodiscard]] std::int32_t spring_between(std::int32_t a, std::int32_t b) const;  // before any compaction
  [[nodiscard]] HingeBending::Dihedral hinge_dihedral(const Hinge& hinge) const;
  // All five springs intact and neither triangle crushed below a quarter of its rest area.
  [[nodiscard]] bool hinge_whole(const Hinge& hinge, const HingeBending::Dihedral& now) const;
  static constexpr double kCrushedArea2 = 1.0 / 16.0;  // (A / A0)^2 below which a triangle is crushed
  void gather_pass();
  void gather_block(std::size_t begin, std::size_t end);  // one block's nodes
  void rebuild_active();
  [[nodiscard]] double spring_length(std::size_t s) const;                                // |x_j - x_i| of spring s [m]
  [[nodiscard]] std::array<double, 3> edge_vector(std::int32_t a, std::int32_t b) const;  // x_b - x_a [m]

  ModelParameters parameters_;
  DampingTerm damping_term_ = DampingTerm::none;
  std::size_t nodes_ = 0;
  int team_ = 1;
  double total_mass_ = 0.0;
  std::int64_t step_ = 0;
  double time_ = 0.0;
  // Forces, xyz per item: node_force_ per slot, node n's slots [slot_begin_[n], slot_begin_[n+1])
  // = the force on n of each active spring at n: first its own springs [plus_begin_[n],
  // plus_begin_[n+1]) (n = i, force g at plus_slot_), then those with n = j (-g at minus_slot_),
  // each in spring order; triangle_force_ per triangle, gathered via triangle_begin_ / triangle_of_.
  std::vector<double> node_force_, triangle_force_;
  std::vector<std::int32_t> plus_begin_, slot_begin_, plus_slot_, minus_slot_, triangle_begin_, triangle_of_;
  // The springs the spring pass visits: intact at the last rebuild_active(), in spring order.
  std::vector<std::int32_t> active_id_, active_i_, active_j_;
  std::vector<double> active_stiffness_, active_rest_;
  std::vector<std::uint8_t> active_intact_;
  std::size_t broken_at_rebuild_ = 0;
  // The springs along each triangle's edges ab, bc, ca (broken_edge venting, the angular pass).
  std::vector<std::array<std::int32_t, 3>> triangle_springs_;
  std::vector<double>
      triangle_vent_force2_;  // |pressure force per node|^2 above which a triangle vents (open_crack) [N^2]
  // Hinge forces, xyz per (hinge, corner) at 4 h + corner, gathered via hinge_begin_ / hinge_of_.
  std::vector<double> hinge_force_, block_hinge_lost_energy_;
  std::vector<std::int32_t> hinge_begin_, hinge_of_;
  // The angular pass takes the triangles that have a corner left in groups of kCornerLanes,
  // one per vector lane: lane l of group g is triangle corner_triangle_[4 g + l] (-1: none, a
  // lane that acts nowhere), each block of kBlock triangles its own groups
  // [block_group_begin_[b], block_group_begin_[b + 1]) in triangle order (rebuild_corner_lanes,
  // which drops the triangles that lost all three corners once an eighth of those in the pass
  // has). It reads and writes lane by lane ("lane-major"): value v of lane l of group g at
  // kGroupValues g + kCornerLanes v + l. corner_lanes_ holds the corners' constants
  // (v = k: k_a / sin^2 theta0, 3 + k: cos theta0, 6 + k: crushed (2 A)^2, of corner k);
  // corner_force_ the forces summed per triangle node (v = 3 node + xyz), gathered via
  // corner_begin_ / corner_of_ (each entry the offset of its x, y and z one lane row apart).
  // Corner k spans edges k and k + 2 mod 3 of triangle_springs_.
  static constexpr std::size_t kCornerLanes = 4;
  static constexpr std::size_t kGroupValues = 9 * kCornerLanes;
  std::vector<double> corner_lanes_, corner_force_, block_corner_lost_energy_;
  std::vector<std::int32_t> corner_begin_, corner_of_, corner_triangle_, block_group_begin_;
  std::vector<std::int32_t> block_triangles_lost_;  // triangles of block b that lost their last corner
  std::size_t lane_triangles_ = 0, triangles_lost_since_rebuild_ = 0;
  std::vector<double> spring_inverse_length_;  // 1 / L of each spring at the last spring pass [1/m]
  std::vector<double> block_power_, block_pressure_power_;
  std::vector<std::vector<SpringBreak>> block_breaks_;
  std::vector<double> block_broken_energy_;
  std::vector<SpringBreak> breaks_;
  double dissipation_power_ = 0.0;
  double pressure_power_ = 0.0;
  double broken_energy_ = 0.0;
  bool gas_escaped_ = false;
};

}  // namespace shellfrag::sim
