#include "shellfrag/sim/shell_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lanes.hpp"

namespace shellfrag::sim {
namespace {

constexpr std::size_t kBlock = ShellModel::kBlock;

std::int64_t block_count(std::size_t count) { return static_cast<std::int64_t>((count + kBlock - 1) / kBlock); }

// Sum of term(n), n in [0, count), over fixed blocks added in block order: the same bits
// with any number of threads.
template <class Term>
double blocked_sum(std::size_t count, int threads, Term term) {
  const std::int64_t blocks = block_count(count);
  std::vector<double> partial(static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(count, static_cast<std::size_t>(b + 1) * kBlock);
    double sum = 0.0;
    for (std::size_t n = static_cast<std::size_t>(b) * kBlock; n < end; ++n) sum += term(n);
    partial[static_cast<std::size_t>(b)] = sum;
  }
  double total = 0.0;
  for (const double p : partial) total += p;
  return total;
}

// CSR lists: for each node the items (in ascending order) whose `node_of(item, c)` is it; with
// `slots`, each as per_item * item + c (which of the item's nodes it is).
void build_csr(std::size_t nodes, std::size_t items, int per_item, auto node_of, std::vector<std::int32_t>& begin,
               std::vector<std::int32_t>& list, bool slots = false) {
  begin.assign(nodes + 1, 0);
  for (std::size_t t = 0; t < items; ++t) {
    for (int c = 0; c < per_item; ++c) ++begin[static_cast<std::size_t>(node_of(t, c)) + 1];
  }
  for (std::size_t n = 0; n < nodes; ++n) begin[n + 1] += begin[n];
  list.assign(static_cast<std::size_t>(begin[nodes]), 0);
  std::vector<std::int32_t> fill(begin.begin(), begin.end() - 1);
  for (std::size_t t = 0; t < items; ++t) {
    for (int c = 0; c < per_item; ++c) {
      const std::size_t entry = slots ? static_cast<std::size_t>(per_item) * t + static_cast<std::size_t>(c) : t;
      list[static_cast<std::size_t>(fill[node_of(t, c)]++)] = static_cast<std::int32_t>(entry);
    }
  }
}

// The gather adds a node's rows in list order, the first kUnrolled of them without a branch on
// their count: a row past the count adds -0.0, which changes no bit (x + -0.0 == x for every x,
// both zeros included), so that a count varying from node to node costs no mispredicted loop
// exit (they took a fifth of the step). The lists and force arrays are padded so that the
// rows read past a count are real memory. A node's x, y and z are summed in lanes 0, 1 and 2
// of one vector (lanes.hpp: each lane the scalar sum, in the same order); lane 3 adds whatever
// follows a row in memory and is never read, so an array of rows of 3 has one double more.
constexpr std::size_t kUnrolled = 8;
constexpr std::size_t kRowTail = 1;  // the double after the last row of 3 that lane 3 reads

// f += rows 0 .. count - 1, row_of(k) giving row k as (x, y, z, anything).
template <class RowOf>
[[gnu::always_inline]] inline void add_rows(std::size_t count, RowOf row_of, lanes::Lane& f) {
  const lanes::Lane negative_zero{-0.0, -0.0, -0.0, -0.0};
  for (std::size_t k = 0; k < kUnrolled; ++k) {
    const lanes::Lane row = row_of(k);  // loaded in any case: no branch
    const lanes::Mask in = lanes::Mask{} - static_cast<std::int64_t>(k < count);
    f += in ? row : negative_zero;
  }
  for (std::size_t k = kUnrolled; k < count; ++k) f += row_of(k);
}

void pad_list(std::vector<std::int32_t>& list) { list.insert(list.end(), kUnrolled, 0); }

}  // namespace

ShellModel::ShellModel(const ShellMesh& mesh, const ModelParameters& parameters)
    : parameters_(parameters),
      nodes_(mesh.positions.size()),
      team_(static_cast<std::int64_t>(nodes_) >= parameters.parallel_min_nodes ? std::max(1, parameters.threads) : 1) {
  if (parameters.damping > 0.0) {
    damping_term_ = parameters.damping_kind == DampingKind::spring ? DampingTerm::spring_dashpot : DampingTerm::node;
  }
  const std::size_t n = nodes_;
  const std::size_t e = mesh.springs.size();
  position.resize(3 * n);
  velocity.assign(3 * n, 0.0);
  acceleration.assign(3 * n, 0.0);
  mass.resize(n);
  inverse_mass.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) position[3 * i + d] = mesh.positions[i][d];
    mass[i] = parameters.density * parameters.thickness * mesh.node_area[i];
    inverse_mass[i] = 1.0 / mass[i];
    total_mass_ += mass[i];
  }
  spring_i.resize(e);
  spring_j.resize(e);
  stiffness.resize(e);
  rest_length = mesh.rest_length;
  intact.assign(e, 1);
  for (std::size_t s = 0; s < e; ++s) {
    spring_i[s] = mesh.springs[s][0];
    spring_j[s] = mesh.springs[s][1];
    stiffness[s] = parameters.youngs_modulus * parameters.thickness * mesh.dual_length[s] / mesh.rest_length[s];
  }
  triangles = mesh.triangles;
  if (parameters.plate_stiffness > 0.0) {  // the plate term exists only in plate scenes
    plate.height = n > 0 ? position[2] : 0.0;
    for (std::size_t i = 0; i < n; ++i) plate.height = std::min(plate.height, position[3 * i + 2]);
    plate_stiffness.assign(n, 0.0);
    for (std::size_t s = 0; s < e; ++s) {
      plate_stiffness[static_cast<std::size_t>(spring_i[s])] += parameters.plate_stiffness * stiffness[s];
      plate_stiffness[static_cast<std::size_t>(spring_j[s])] += parameters.plate_stiffness * stiffness[s];
    }
  }
  rebuild_active();  // all springs: active index = spring index until the first compaction
  // The three springs along each triangle's edges (springs of node a: one sorted range), which
  // broken_edge venting and the angular pass look at.
  const bool vents_at_edges = parameters.pressure != 0.0 && parameters.venting == Venting::broken_edge;
  if (vents_at_edges || parameters.angular_stiffness > 0.0) triangle_springs_.resize(triangles.size());
  for (std::size_t t = 0; t < triangle_springs_.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      triangle_springs_[t][c] = spring_between(triangles[t][c], triangles[t][(c + 1) % 3]);
    }
  }
  if (parameters.pressure != 0.0) {  // the pressure term exists only in pressure scenes
    triangle_force_.assign(3 * triangles.size() + kRowTail, 0.0);
    build_csr(
        n, triangles.size(), 3, [&](std::size_t t, int c) { return triangles[t][c]; }, triangle_begin_, triangle_of_);
    pad_list(triangle_of_);
    if (parameters.venting != Venting::broken_edge) {  // open_crack, and open_shell until the shell opens
      // The force per node is P0 A n / 3, so the area exceeds (1 + 2 eps_c)^2 A0 exactly when
      // |force|^2 exceeds (1 + 2 eps_c)^4 |force at rest|^2.
      const double factor = std::pow(1.0 + 2.0 * parameters.breaking_strain, 4);
      const TrianglePressure term{parameters.pressure};
      triangle_vent_force2_.resize(triangles.size());
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto [a, b, c] = triangles[t];
        const auto f = term.force_per_node(edge_vector(a, b), edge_vector(a, c));
        triangle_vent_force2_[t] = factor * (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
      }
    }
    block_pressure_power_.assign(static_cast<std::size_t>(block_count(triangles.size())), 0.0);
  }
  if (parameters.bending_rigidity > 0.0) build_hinges();         // the bending term exists only when asked for
  if (parameters.angular_stiffness > 0.0) build_corners();       // and so does the angular one
  const auto blocks = static_cast<std::size_t>(block_count(n));  // the spring pass runs over node blocks
  block_power_.assign(blocks, 0.0);
  block_broken_energy_.assign(blocks, 0.0);
  block_breaks_.resize(blocks);
  for (auto& b : block_breaks_) b.reserve(16);
}

// The intact springs in spring order, with node i's ("plus") springs one contiguous range and
// the slots where node j finds the other share. Broken springs contribute exactly 0 to every
// sum, so dropping them changes no bit of the result; it only saves their evaluation.
std::int32_t ShellModel::spring_between(std::int32_t a, std::int32_t b) const {
  const auto [lo, hi] = std::minmax(a, b);  // the springs of node lo: one range sorted by j (all active)
  const auto first = spring_j.begin() + plus_begin_[static_cast<std::size_t>(lo)];
  const auto last = spring_j.begin() + plus_begin_[static_cast<std::size_t>(lo) + 1];
  const auto found = std::lower_bound(first, last, hi);
  // Every triangle edge of a shell mesh is a spring; a mesh without one is a bug, not input.
  if (found == last || *found != hi) {
    throw std::logic_error("shell mesh: no spring between nodes " + std::to_string(lo) + " and " + std::to_string(hi));
  }
  return static_cast<std::int32_t>(found - spring_j.begin());
}

HingeBending::Dihedral ShellModel::hinge_dihedral(const Hinge& hinge) const {
  const auto& n = hinge.nodes;
  return HingeBending::dihedral(node_position(n[0]), node_position(n[1]), node_position(n[2]), node_position(n[3]));
}

bool ShellModel::hinge_whole(const Hinge& hinge, const HingeBending::Dihedral& now) const {
  bool whole =
      now.area2[0] >= kCrushedArea2 * hinge.rest_area2[0] && now.area2[1] >= kCrushedArea2 * hinge.rest_area2[1];
  for (const std::int32_t s : hinge.springs) whole = whole && intact[static_cast<std::size_t>(s)] != 0;
  return whole;
}

// One hinge per spring with a triangle on either side: the edge a -> b as the first triangle
// (a, b, c) runs (counter-clockwise seen from outside), so the second is (b, a, d).
void ShellModel::build_hinges() {
  const std::size_t e = spring_count();
  constexpr std::int32_t none = -1;
  std::vector<std::array<std::int32_t, 3>> first(e, {none, none, none});  // a, b, c of the first triangle
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = t[k], b = t[(k + 1) % 3], other = t[(k + 2) % 3];
      const auto s = static_cast<std::size_t>(spring_between(a, b));
      if (first[s][0] == none) {
        first[s] = {a, b, other};
        continue;
      }
      const auto [fa, fb, c] = first[s];
      Hinge hinge;
      hinge.nodes = {c, fa, fb, other};
      hinge.springs = {static_cast<std::int32_t>(s), spring_between(fa, c), spring_between(fb, c),
                       spring_between(fa, other), spring_between(fb, other)};
      const HingeBending::Dihedral rest = hinge_dihedral(hinge);
      hinge.rest_angle = rest.angle;
      hinge.rest_area2 = rest.area2;
      // k_h = 2 D L0^2 / (A1 + A2), with A = sqrt((2 A)^2) / 2 of each triangle at rest.
      const double l0 = rest_length[s];
      const double areas = 0.5 * (std::sqrt(rest.area2[0]) + std::sqrt(rest.area2[1]));
      hinge.stiffness = 2.0 * parameters_.bending_rigidity * l0 * l0 / areas;
      hinges.push_back(hinge);
    }
  }
  hinge_intact.assign(hinges.size(), 1);
  hinge_force_.assign(12 * hinges.size() + kRowTail, 0.0);
  // Node n's hinge corners (4 h + corner), in hinge order: the gather sums them in that order.
  build_csr(
      nodes_, hinges.size(), 4, [&](std::size_t h, int c) { return hinges[h].nodes[c]; }, hinge_begin_, hinge_of_,
      /*slots=*/true);
  pad_list(hinge_of_);
  block_hinge_lost_energy_.assign(static_cast<std::size_t>(block_count(hinges.size())), 0.0);
}

CornerAngle::Cosine ShellModel::corner_cosine(const Corner& corner) const {
  const auto& n = corner.nodes;
  return CornerAngle::cosine(node_position(n[0]), node_position(n[1]), node_position(n[2]));
}

bool ShellModel::corner_whole(const Corner& corner, double cross2) const {
  return cross2 >= crushed_cross2(corner) && corner_springs_intact(corner);
}

// Three corners per triangle (a, b, c): at a between b and c, at b between c and a, at c
// between a and b.
void ShellModel::build_corners() {
  const double lambda = parameters_.angular_stiffness;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      Corner corner;
      corner.nodes = {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
      corner.springs = {spring_between(corner.nodes[0], corner.nodes[1]),
                        spring_between(corner.nodes[0], corner.nodes[2])};
      const auto s1 = static_cast<std::size_t>(corner.springs[0]), s2 = static_cast<std::size_t>(corner.springs[1]);
      // Each arm as a rotational spring K = 2 lambda k L^2, the two in series (the joint turns
      // between them): k_a = K1 K2 / (K1 + K2), lambda k L^2 for equal arms. A sliver corner,
      // a short stiff arm beside a long one, is then no stiffer than its softer arm allows.
      const double arm1 = 2.0 * lambda * stiffness[s1] * rest_length[s1] * rest_length[s1];
      const double arm2 = 2.0 * lambda * stiffness[s2] * rest_length[s2] * rest_length[s2];
      corner.stiffness = arm1 * arm2 / (arm1 + arm2);
      const CornerAngle::Cosine rest = corner_cosine(corner);
      corner.rest_cosine = rest.cosine;
      corner.cosine_stiffness = CornerAngle::cosine_stiffness(corner.stiffness, rest.cosine);
      corner.rest_cross2 = rest.cross2;
      corners.push_back(corner);
    }
  }
  corner_intact.assign(corners.size(), 1);
  spring_inverse_length_.assign(spring_count(), 0.0);
  const auto blocks = static_cast<std::size_t>(block_count(triangles.size()));
  block_corner_lost_energy_.assign(blocks, 0.0);
  block_triangles_lost_.assign(blocks, 0);
  rebuild_corner_lanes();
}

// The lane groups of the triangles that have a corner left, block by block in triangle order,
// with their constants, zeroed force rows and each node's rows in triangle order. Dropping a
// triangle without corners changes no bit: its rows were exact zeros (+0.0), and a node's sum,
// started at +0.0, is never -0.0 (x + -x is +0.0), so adding them changed nothing.
void ShellModel::rebuild_corner_lanes() {
  const std::size_t nt = triangles.size();
  const auto blocks = static_cast<std::size_t>(block_count(nt));
  corner_triangle_.clear();
  block_group_begin_.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    for (std::size_t t = b * kBlock; t < std::min(nt, (b + 1) * kBlock); ++t) {
      if (has_corner(t)) corner_triangle_.push_back(static_cast<std::int32_t>(t));
    }
    while (corner_triangle_.size() % kCornerLanes != 0) corner_triangle_.push_back(-1);
    block_group_begin_[b + 1] = static_cast<std::int32_t>(corner_triangle_.size() / kCornerLanes);
  }
  const std::size_t groups = corner_triangle_.size() / kCornerLanes;
  std::vector<std::int32_t> slot_triangle;  // the lane slots 4 g + l that hold a triangle
  corner_lanes_.assign(kGroupValues * groups, 0.0);
  for (std::size_t g = 0; g < groups; ++g) {
    for (std::size_t l = 0; l < kCornerLanes; ++l) {
      const std::int32_t held = corner_triangle_[kCornerLanes * g + l];
      if (held >= 0) slot_triangle.push_back(static_cast<std::int32_t>(kCornerLanes * g + l));
      // A lane without a triangle takes the first lane's constants: finite, and never used.
      const auto t = static_cast<std::size_t>(held >= 0 ? held : corner_triangle_[kCornerLanes * g]);
      double* lane = &corner_lanes_[kGroupValues * g + l];
      for (std::size_t k = 0; k < 3; ++k) {
        const Corner& corner = corners[3 * t + k];
        lane[kCornerLanes * k] = corner.cosine_stiffness;
        lane[kCornerLanes * (3 + k)] = corner.rest_cosine;
        lane[kCornerLanes * (6 + k)] = crushed_cross2(corner);
      }
    }
  }
  lane_triangles_ = slot_triangle.size();
  triangles_lost_since_rebuild_ = 0;
  // One force row per (triangle, node): the angular pass sums a triangle's three corners there,
  // so that node n gathers 6 rows (its triangles) rather than 18 (their corners).
  // (At least one group: the gather's padded rows point into it even when no triangle is left.)
  corner_force_.assign(kGroupValues * std::max<std::size_t>(groups, 1), 0.0);
  const auto triangle_at = [&](std::size_t q) {
    return triangles[static_cast<std::size_t>(corner_triangle_[static_cast<std::size_t>(slot_triangle[q])])];
  };
  build_csr(
      nodes_, slot_triangle.size(), 3, [&](std::size_t q, int k) { return triangle_at(q)[k]; }, corner_begin_,
      corner_of_, /*slots=*/true);
  for (std::int32_t& entry : corner_of_) {  // 3 q + node -> the lane-major offset of its x
    const auto slot = static_cast<std::size_t>(slot_triangle[static_cast<std::size_t>(entry) / 3]);
    const auto node = static_cast<std::size_t>(entry) % 3;
    entry =
        static_cast<std::int32_t>(kGroupValues * (slot / kCornerLanes) + 3 * kCornerLanes * node + slot % kCornerLanes);
  }
  pad_list(corner_of_);
}

void ShellModel::rebuild_active() {
  const std::size_t n = nodes_;
  active_id_.clear();
  for (std::size_t s = 0; s < intact.size(); ++s) {
    if (intact[s] != 0) active_id_.push_back(static_cast<std::int32_t>(s));
  }
  const std::size_t e = active_id_.size();
  active_i_.resize(e);
  active_j_.resize(e);
  active_stiffness_.resize(e);
  active_rest_.resize(e);
  active_intact_.assign(e, 1);
  plus_begin_.assign(n + 1, 0);
  for (std::size_t a = 0; a < e; ++a) {
    const auto s = static_cast<std::size_t>(active_id_[a]);
    active_i_[a] = spring_i[s];
    active_j_[a] = spring_j[s];
    active_stiffness_[a] = stiffness[s];
    active_rest_[a] = rest_length[s];
    ++plus_begin_[static_cast<std::size_t>(spring_i[s]) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) plus_begin_[i + 1] += plus_begin_[i];
  std::vector<std::int32_t> minus_begin, minus_list;
  build_csr(
      n, e, 1, [&](std::size_t a, int) { return active_j_[a]; }, minus_begin, minus_list);
  // Node n's slots: its own springs, then those of minus_list in ascending order.
  slot_begin_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) slot_begin_[i + 1] = plus_begin_[i + 1] + minus_begin[i + 1];
  plus_slot_.resize(e);
  minus_slot_.resize(e);
  for (std::size_t i = 0; i < n; ++i) {
    for (auto a = plus_begin_[i]; a < plus_begin_[i + 1]; ++a)
      plus_slot_[static_cast<std::size_t>(a)] = slot_begin_[i] + (a - plus_begin_[i]);
    const std::int32_t own = plus_begin_[i + 1] - plus_begin_[i];
    for (auto k = minus_begin[i]; k < minus_begin[i + 1]; ++k)
      minus_slot_[static_cast<std::size_t>(minus_list[static_cast<std::size_t>(k)])] =
          slot_begin_[i] + own + (k - minus_begin[i]);
  }
  node_force_.assign(6 * e + 3 * kUnrolled + kRowTail, 0.0);  // padded for the gather (add_rows)
  broken_at_rebuild_ = breaks_.size();
}

// One flat loop over the active springs of a block of kBlock nodes (node i's springs are one
// contiguous range, so the block's springs are too): no inner loop whose trip count (the
// springs a node owns, 0 to 7) changes from node to node and defeats branch prediction. Each
// spring's force g on i and -g on j go to the two nodes' slots (node_force_), so the gather
// sums one contiguous range per node.
template <class Dashpot>
void ShellModel::spring_pass(const Dashpot& dashpot, bool break_springs) {
  const std::size_t n = nodes_;
  const double* __restrict x = position.data();
  const double* __restrict v = velocity.data();
  double* __restrict force = node_force_.data();
  const std::int32_t* __restrict plus_slot = plus_slot_.data();
  const std::int32_t* __restrict minus_slot = minus_slot_.data();
  const std::int32_t* __restrict si = active_i_.data();
  const std::int32_t* __restrict sj = active_j_.data();
  const double* __restrict k_s = active_stiffness_.data();
  const double* __restrict rest_s = active_rest_.data();
  std::uint8_t* __restrict alive_s = active_intact_.data();
  const std::int32_t* __restrict id_s = active_id_.data();
  double* __restrict inverse_length = spring_inverse_length_.empty() ? nullptr : spring_inverse_length_.data();
  const double eps_c = parameters_.breaking_strain;
  const std::int64_t blocks = block_count(n);
#pragma omp parallel for num_threads(team_) schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t node_end = std::min(n, static_cast<std::size_t>(b + 1) * kBlock);
    const auto s_begin = static_cast<std::size_t>(plus_begin_[static_cast<std::size_t>(b) * kBlock]);
    const auto s_end = static_cast<std::size_t>(plus_begin_[node_end]);
    double power = 0.0;
    for (std::size_t s = s_begin; s < s_end; ++s) {
      const auto i = static_cast<std::size_t>(si[s]), j = static_cast<std::size_t>(sj[s]);
      const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
      const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double rest = rest_s[s];
      if (break_springs && alive_s[s] != 0 && length - rest > eps_c * rest) [[unlikely]] {
        alive_s[s] = 0;  // removed for good (paper: "the spring breaks")
        const std::int32_t id = id_s[s];
        intact[static_cast<std::size_t>(id)] = 0;
        const auto u = static_cast<std::size_t>(b);
        block_breaks_[u].push_back({step_, time_, id, (length - rest) / rest});
        block_broken_energy_[u] += LinearSpring::energy(k_s[s], rest, length);
      }
      const double alive = alive_s[s];
      const double inv_length = 1.0 / length;
      if (inverse_length != nullptr) inverse_length[id_s[s]] = inv_length;  // for the angular pass
      double tension = LinearSpring::tension(k_s[s], rest, length);
      if constexpr (!std::is_same_v<Dashpot, NoDashpot>) {
        const double rate =
            ((v[3 * j] - v[3 * i]) * dx + (v[3 * j + 1] - v[3 * i + 1]) * dy + (v[3 * j + 2] - v[3 * i + 2]) * dz) *
            inv_length;
        tension += dashpot.tension(rate);
        power += alive * dashpot.power(rate);
      }
      const double scale = alive * tension * inv_length;  // force on i = T e_ij, e_ij = d / L
      const double gx = scale * dx, gy = scale * dy, gz = scale * dz;
      const auto p = 3 * static_cast<std::size_t>(plus_slot[s]), m = 3 * static_cast<std::size_t>(minus_slot[s]);
      force[p] = gx;
      force[p + 1] = gy;
      force[p + 2] = gz;
      force[m] = -gx;  // f - g == f + (-g) in IEEE: the same bits as subtracting
      force[m + 1] = -gy;
      force[m + 2] = -gz;
    }
    block_power_[static_cast<std::size_t>(b)] = power;
  }
}

void ShellModel::pressure_pass() {
  const std::size_t nt = triangles.size();
  const double* __restrict x = position.data();
  const double* __restrict v = velocity.data();
  double* __restrict f = triangle_force_.data();
  const TrianglePressure term{parameters_.pressure};
  const bool vent_open = parameters_.venting != Venting::broken_edge;
  const std::int64_t blocks = block_count(nt);
#pragma omp parallel for num_threads(team_) schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    double power = 0.0;
    const std::size_t end = std::min(nt, static_cast<std::size_t>(b + 1) * kBlock);
    for (std::size_t t = static_cast<std::size_t>(b) * kBlock; t < end; ++t) {
      const auto [ia, ib, ic] = triangles[t];
      const auto a = static_cast<std::size_t>(ia), bb = static_cast<std::size_t>(ib), c = static_cast<std::size_t>(ic);
      const std::array<double, 3> ab{x[3 * bb] - x[3 * a], x[3 * bb + 1] - x[3 * a + 1], x[3 * bb + 2] - x[3 * a + 2]};
      const std::array<double, 3> ac{x[3 * c] - x[3 * a], x[3 * c + 1] - x[3 * a + 1], x[3 * c + 2] - x[3 * a + 2]};
      const auto force = term.force_per_node(ab, ac);
      // Where the gas escapes (Venting): at any broken edge, or where the crack has opened.
      double on = 1.0;
      if (vent_open) {
        const double force2 = force[0] * force[0] + force[1] * force[1] + force[2] * force[2];
        on = force2 <= triangle_vent_force2_[t] ? 1.0 : 0.0;
      } else {
        const auto& edge = triangle_springs_[t];
        on = intact[static_cast<std::size_t>(edge[0])] & intact[static_cast<std::size_t>(edge[1])] &
             intact[static_cast<std::size_t>(edge[2])];
      }
      for (std::size_t d = 0; d < 3; ++d) {
        f[3 * t + d] = on * force[d];
        power += on * force[d] * (v[3 * a + d] + v[3 * bb + d] + v[3 * c + d]);
      }
    }
    block_pressure_power_[static_cast<std::size_t>(b)] = power;
  }
}

// Each hinge's force on its four nodes; a hinge with a broken spring is lost (booked once, by an
// evaluation that may break springs) and pushes no more.
void ShellModel::bending_pass(bool break_springs) {
  const std::size_t nh = hinges.size();
  double* __restrict f = hinge_force_.data();
  const std::int64_t blocks = block_count(nh);
#pragma omp parallel for num_threads(team_) schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    double lost = 0.0;
    const std::size_t end = std::min(nh, static_cast<std::size_t>(b + 1) * kBlock);
    for (std::size_t h = static_cast<std::size_t>(b) * kBlock; h < end; ++h) {
      const Hinge& hinge = hinges[h];
      double* fh = f + 12 * h;
      std::fill(fh, fh + 12, 0.0);
      if (hinge_intact[h] == 0) continue;
      const HingeBending::Dihedral dihedral = hinge_dihedral(hinge);
      const double delta = dihedral.defined ? HingeBending::deviation(dihedral.angle, hinge.rest_angle) : 0.0;
      if (!hinge_whole(hinge, dihedral)) {
        if (break_springs) {
          hinge_intact[h] = 0;
          lost += HingeBending::energy(hinge.stiffness, delta);
        }
        continue;
      }
      const double moment = -hinge.stiffness * delta;  // force = -dE/dx = -k_h delta grad phi
      for (std::size_t c = 0; c < 4; ++c) {
        for (std::size_t d = 0; d < 3; ++d) fh[3 * c + d] = moment * dihedral.gradient[c][d];
      }
    }
    block_hinge_lost_energy_[static_cast<std::size_t>(b)] = lost;
  }
}

// Each triangle's three corners at once, their forces summed per node: the corners share the
// triangle's edges, so each edge's vector and inverse length is computed once (3 square roots
// per triangle, not 3 per corner). A corner with a broken spring or a crushed triangle is lost
// (booked once, by an evaluation that may break springs) and pushes no more. The arithmetic is
// CornerAngle::cosine's, regrouped: u and v are the corner's two edges, |u| |v| from the edges'
// inverse lengths. kLanes triangles go through it side by side, one per lane of a vector
// register (the pass is bound by arithmetic, not memory): each lane does the scalar
// operations in the scalar order, so the bits do not depend on the lane a triangle takes, and
// a lost corner's lane adds an exact zero.
void ShellModel::angular_pass(bool break_springs) {
  const std::size_t nt = triangles.size();
  const std::int64_t blocks = block_count(nt);
#pragma omp parallel for num_threads(team_) schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const auto u = static_cast<std::size_t>(b);
    block_corner_lost_energy_[u] =
        angular_block(static_cast<std::size_t>(block_group_begin_[u]),
                      static_cast<std::size_t>(block_group_begin_[u + 1]), break_springs, block_triangles_lost_[u]);
  }
}

// Lane groups [first_group, end_group) of the pass above (one block's triangles); returns the
// energy of the corners it lost and counts in `died` the triangles that lost their last. Built
// twice where the compiler can (lanes.hpp): for AVX2 and for the x86-64 baseline, the same bits.
SHELLFRAG_LANE_CLONES double ShellModel::angular_block(std::size_t first_group, std::size_t end_group,
                                                       bool break_springs, std::int32_t& died) {
  using lanes::kLanes;
  using lanes::Lane;
  using lanes::LaneVec;
  using lanes::Mask;
  static_assert(kLanes == kCornerLanes, "one triangle per lane");
  double* __restrict f = corner_force_.data();
  const double* __restrict x = position.data();
  const double* __restrict constants = corner_lanes_.data();
  const std::uint8_t* __restrict spring_on = intact.data();
  const double* __restrict inverse_length = spring_inverse_length_.data();
  double lost = 0.0;
  died = 0;
  for (std::size_t g = first_group; g < end_group; ++g) {
    // The lanes' triangles; a lane without one repeats the first lane's. A lane whose triangle
    // has lost all its corners (or that has none) acts nowhere, so its forces are exact zeros:
    // the group's rows are stored whole.
    std::array<std::size_t, kLanes> t;
    std::array<bool, kLanes> kept;
    std::array<std::array<bool, 3>, kLanes> acts, springs;
    for (std::size_t l = 0; l < kLanes; ++l) {
      const std::int32_t held = corner_triangle_[kLanes * g + l];
      t[l] = static_cast<std::size_t>(held >= 0 ? held : corner_triangle_[kLanes * g]);
      const std::uint8_t* on = &corner_intact[3 * t[l]];
      kept[l] = held >= 0 && has_corner(t[l]);
      const auto& edge = triangle_springs_[t[l]];
      const bool e0 = spring_on[edge[0]] != 0, e1 = spring_on[edge[1]] != 0, e2 = spring_on[edge[2]] != 0;
      const std::array<bool, 3> both{e0 && e2, e1 && e0, e2 && e1};  // corner k spans edges k and k + 2
      for (std::size_t k = 0; k < 3; ++k) {
        acts[l][k] = kept[l] && on[k] != 0;
        springs[l][k] = acts[l][k] && both[k];
      }
    }
    if (!(kept[0] || kept[1] || kept[2] || kept[3])) continue;  // a broken-up region: its rows stay zero
    const auto node = [&](std::size_t l, std::size_t c) {
      return x + 3 * static_cast<std::size_t>(triangles[t[l]][c]);
    };
    const LaneVec pa = lanes::points(node(0, 0), node(1, 0), node(2, 0), node(3, 0));
    const LaneVec pb = lanes::points(node(0, 1), node(1, 1), node(2, 1), node(3, 1));
    const LaneVec pc = lanes::points(node(0, 2), node(1, 2), node(2, 2), node(3, 2));
    const double* group = constants + kGroupValues * g;
    std::array<Mask, 3> alive, spring_mask;
    for (std::size_t k = 0; k < 3; ++k) {
      alive[k] = lanes::mask(acts[0][k], acts[1][k], acts[2][k], acts[3][k]);
      spring_mask[k] = lanes::mask(springs[0][k], springs[1][k], springs[2][k], springs[3][k]);
    }
    const LaneVec ab = pb - pa, bc = pc - pb, ca = pa - pc;
    const Lane l_ab = lanes::dot(ab, ab), l_bc = lanes::dot(bc, bc), l_ca = lanes::dot(ca, ca);  // [m^2]
    // 1 / |edge| [1/m], 0 for zero length: the spring pass's 1 / sqrt of the same squared length
    // (x_j - x_i or its negation, summed in the same order: the same bits), where the spring is
    // intact; a broken edge's value is stale, but only corners without force read it.
    const auto inverse = [&](std::size_t e, Lane squared) __attribute__((always_inline)) {
      const auto of = [&](std::size_t l) { return inverse_length[triangle_springs_[t[l]][e]]; };
      const Lane zero{};
      return squared > zero ? Lane{of(0), of(1), of(2), of(3)} : zero;
    };
    const Lane i_ab = inverse(0, l_ab), i_bc = inverse(1, l_bc), i_ca = inverse(2, l_ca);
    const Lane zero{};
    LaneVec fa{zero, zero, zero}, fb = fa, fc = fa;  // the triangles' corner forces on a, b, c [N]
    std::array<Lane, 3> cosine;
    std::array<Mask, 3> whole;
    // Corner k between u = x_j - x_i and v = -w = x_k - x_i (|u| = 1 / iu, |v| = 1 / iv):
    // force = -dE/dx = -(k_a / sin^2 theta0) (cos theta - cos theta0) grad cos theta, with
    // grad_j = v / (|u||v|) - cos u / |u|^2 and grad_k = u / (|u||v|) - cos v / |v|^2.
    const auto add_corner = [&](std::size_t k, const LaneVec& u, const LaneVec& w, Lane uu, Lane vv, Lane iu, Lane iv,
                                LaneVec& fi, LaneVec& fj, LaneVec& fk) __attribute__((always_inline)) {
      const Lane k_a = lanes::load(group + kLanes * k), cos0 = lanes::load(group + kLanes * (3 + k));
      const Lane floor2 = lanes::load(group + kLanes * (6 + k));
      const Lane uv = -lanes::dot(u, w);
      const Lane inv = iu * iv;
      cosine[k] = uv * inv;
      // (2 A)^2 by Lagrange's identity, not below 0 (as std::max(0.0, .)); corner_whole's test
      whole[k] = spring_mask[k] & (lanes::at_least_zero(uu * vv - uv * uv) >= floor2);
      const Lane moment = -k_a * (cosine[k] - cos0);
      const Lane cu = cosine[k] * iu * iu, cv = cosine[k] * iv * iv;
      const LaneVec gj = lanes::select(whole[k], moment * (-w * inv - cu * u), zero);
      const LaneVec gk = lanes::select(whole[k], moment * (u * inv + cv * w), zero);
      fj += gj;
      fk += gk;
      fi -= gj + gk;
    };
    add_corner(0, ab, ca, l_ab, l_ca, i_ab, i_ca, fa, fb, fc);
    add_corner(1, bc, ab, l_bc, l_ab, i_bc, i_ab, fb, fc, fa);
    add_corner(2, ca, bc, l_ca, l_bc, i_ca, i_bc, fc, fa, fb);
    double* rows = f + kGroupValues * g;
    const std::array<const LaneVec*, 3> at_node{&fa, &fb, &fc};
    for (std::size_t c = 0; c < 3; ++c) {
      lanes::store(at_node[c]->x, rows + kLanes * (3 * c));
      lanes::store(at_node[c]->y, rows + kLanes * (3 * c + 1));
      lanes::store(at_node[c]->z, rows + kLanes * (3 * c + 2));
    }
    if (!break_springs) continue;
    const Mask lost_now = (alive[0] & ~whole[0]) | (alive[1] & ~whole[1]) | (alive[2] & ~whole[2]);
    if (!(lost_now[0] || lost_now[1] || lost_now[2] || lost_now[3])) continue;
    for (std::size_t l = 0; l < kLanes; ++l) {  // lost now: book its energy, in triangle and corner order
      bool lost_here = false;
      for (std::size_t k = 0; k < 3; ++k) {
        if (alive[k][l] != 0 && whole[k][l] == 0) {
          corner_intact[3 * t[l] + k] = 0;
          const double* lane = group + l;
          lost += CornerAngle::energy(lane[kLanes * k], cosine[k][l], lane[kLanes * (3 + k)]);
          lost_here = true;
        }
      }
      if (lost_here && !has_corner(t[l])) ++died;
    }
  }
  return lost;
}

void ShellModel::gather_pass() {
  const std::int64_t blocks = block_count(nodes_);
#pragma omp parallel for num_threads(team_) schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * kBlock;
    gather_block(begin, std::min(nodes_, begin + kBlock));
  }
}

// Nodes [begin, end) of the gather; built for AVX2 and for the baseline as angular_block.
SHELLFRAG_LANE_CLONES void ShellModel::gather_block(std::size_t begin, std::size_t end) {
  using lanes::Lane;
  const double* __restrict force = node_force_.data();
  const double* __restrict ft = triangle_force_.data();
  const double* __restrict v = velocity.data();
  double* __restrict a = acceleration.data();
  const bool pressure = !triangle_force_.empty();
  const bool node_damping = damping_term_ == DampingTerm::node;
  const NodeDamping damping{parameters_.damping};
  const bool bending = !hinges.empty();
  const double* __restrict fh = hinge_force_.data();
  const bool angular = !corners.empty();
  const double* __restrict fc = corner_force_.data();
  const bool on_plate = !plate_stiffness.empty();
  const double* __restrict plate_k = plate_stiffness.data();
  const double* __restrict x = position.data();
  for (std::size_t i = begin; i < end; ++i) {
    Lane f{};  // x, y, z (and lane 3, unused) from +0.0
    // Own springs (i < j), then the others' (j = i), each in spring order.
    const auto first_slot = static_cast<std::size_t>(slot_begin_[i]);
    add_rows(
        static_cast<std::size_t>(slot_begin_[i + 1]) - first_slot,
        [&](std::size_t k) { return lanes::load(force + 3 * (first_slot + k)); }, f);
    // Then each many-node term's share, listed per node in item order (build_csr).
    const auto add = [&](const std::int32_t* __restrict node_begin, const std::int32_t* __restrict list,
                         const double* __restrict rows) {
      const auto first = static_cast<std::size_t>(node_begin[i]);
      add_rows(
          static_cast<std::size_t>(node_begin[i + 1]) - first,
          [&](std::size_t k) { return lanes::load(rows + 3 * static_cast<std::size_t>(list[first + k])); }, f);
    };
    if (pressure) add(triangle_begin_.data(), triangle_of_.data(), ft);
    if (bending) add(hinge_begin_.data(), hinge_of_.data(), fh);
    if (angular) {  // lane-major rows (build_corners): x, y and z one lane row apart
      const auto first = static_cast<std::size_t>(corner_begin_[i]);
      add_rows(
          static_cast<std::size_t>(corner_begin_[i + 1]) - first,
          [&](std::size_t k) {
            const double* row = fc + corner_of_[first + k];
            return Lane{row[0], row[kCornerLanes], row[2 * kCornerLanes], 0.0};
          },
          f);
    }
    if (node_damping) f += Lane{damping.force(v[3 * i]), damping.force(v[3 * i + 1]), damping.force(v[3 * i + 2]), 0.0};
    if (on_plate) f[2] += plate.force(plate_k[i], x[3 * i + 2]);
    const double inv_m = inverse_mass[i];
    a[3 * i] = f[0] * inv_m;
    a[3 * i + 1] = f[1] * inv_m;
    a[3 * i + 2] = f[2] * inv_m;
  }
}

void ShellModel::vent_everywhere() {
  gas_escaped_ = true;
  std::fill(triangle_force_.begin(), triangle_force_.end(), 0.0);  // the gather adds these rows
}

void ShellModel::evaluate(bool break_springs) {
  if (damping_term_ == DampingTerm::spring_dashpot) {
    spring_pass(SpringDashpot{parameters_.damping}, break_springs);
  } else {
    spring_pass(NoDashpot{}, break_springs);
  }
  pressure_power_ = 0.0;
  if (!triangle_force_.empty() && !gas_escaped_) {
    pressure_pass();
    for (const double p : block_pressure_power_) pressure_power_ += p;
  }
  if (!hinges.empty()) {
    bending_pass(break_springs);
    for (double& lost : block_hinge_lost_energy_) {
      broken_energy_ += lost;
      lost = 0.0;
    }
  }
  if (!corners.empty()) {
    angular_pass(break_springs);
    for (double& lost : block_corner_lost_energy_) {
      broken_energy_ += lost;
      lost = 0.0;
    }
    for (const std::int32_t died : block_triangles_lost_)
      triangles_lost_since_rebuild_ += static_cast<std::size_t>(died);
  }
  gather_pass();
  // Merge in block order: breaks sorted by spring within a step, independent of threads.
  double power = 0.0;
  for (std::size_t b = 0; b < block_power_.size(); ++b) {
    power += block_power_[b];
    if (!block_breaks_[b].empty()) {
      breaks_.insert(breaks_.end(), block_breaks_[b].begin(), block_breaks_[b].end());
      block_breaks_[b].clear();
      broken_energy_ += block_broken_energy_[b];
      block_broken_energy_[b] = 0.0;
    }
  }
  if (damping_term_ == DampingTerm::node) {
    const double gamma = parameters_.damping;
    const std::size_t n = nodes_;
    power += blocked_sum(n, team_, [&](std::size_t i) {
      const double vx = velocity[3 * i], vy = velocity[3 * i + 1], vz = velocity[3 * i + 2];
      return gamma * (vx * vx + vy * vy + vz * vz);
    });
  }
  dissipation_power_ = power;
  // Drop broken springs from the loop once an eighth of the active ones has broken (a
  // decision on break counts only: the same for any number of threads).
  if (break_springs && parameters_.compact_broken_terms &&
      breaks_.size() - broken_at_rebuild_ >= std::max<std::size_t>(1, active_id_.size() / 8)) {
    rebuild_active();
  }
  // The same for the angular pass's triangles without corners (a count of losses: the same
  // decision for any number of threads).
  if (break_springs && parameters_.compact_broken_terms && !corners.empty() &&
      triangles_lost_since_rebuild_ >= std::max<std::size_t>(1, lane_triangles_ / 8)) {
    rebuild_corner_lanes();
  }
}

double ShellModel::kinetic_energy() const {
  const std::size_t n = nodes_;
  return blocked_sum(n, team_, [&](std::size_t i) {
    const double vx = velocity[3 * i], vy = velocity[3 * i + 1], vz = velocity[3 * i + 2];
    return 0.5 * mass[i] * (vx * vx + vy * vy + vz * vz);
  });
}

std::array<double, 3> ShellModel::edge_vector(std::int32_t a, std::int32_t b) const {
  const auto i = 3 * static_cast<std::size_t>(a), j = 3 * static_cast<std::size_t>(b);
  return {position[j] - position[i], position[j + 1] - position[i + 1], position[j + 2] - position[i + 2]};
}

double ShellModel::spring_length(std::size_t s) const {
  const auto i = static_cast<std::size_t>(spring_i[s]), j = static_cast<std::size_t>(spring_j[s]);
  const double dx = position[3 * j] - position[3 * i], dy = position[3 * j + 1] - position[3 * i + 1],
               dz = position[3 * j + 2] - position[3 * i + 2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double ShellModel::elastic_energy() const {
  return blocked_sum(spring_count(), team_, [&](std::size_t s) {
    return intact[s] == 0 ? 0.0 : LinearSpring::energy(stiffness[s], rest_length[s], spring_length(s));
  });
}

double ShellModel::bending_energy() const {
  if (hinges.empty()) return 0.0;
  return blocked_sum(hinges.size(), team_, [&](std::size_t h) {
    const Hinge& hinge = hinges[h];
    if (hinge_intact[h] == 0) return 0.0;
    const HingeBending::Dihedral dihedral = hinge_dihedral(hinge);
    return dihedral.defined && hinge_whole(hinge, dihedral)
               ? HingeBending::energy(hinge.stiffness, HingeBending::deviation(dihedral.angle, hinge.rest_angle))
               : 0.0;
  });
}

double ShellModel::angular_energy() const {
  if (corners.empty()) return 0.0;
  return blocked_sum(corners.size(), team_, [&](std::size_t c) {
    const Corner& corner = corners[c];
    if (corner_intact[c] == 0) return 0.0;
    const CornerAngle::Cosine now = corner_cosine(corner);
    return corner_whole(corner, now.cross2)
               ? CornerAngle::energy(corner.cosine_stiffness, now.cosine, corner.rest_cosine)
               : 0.0;
  });
}

double ShellModel::plate_energy() const {
  if (plate_stiffness.empty()) return 0.0;
  return blocked_sum(nodes_, team_,
                     [&](std::size_t i) { return plate.energy(plate_stiffness[i], position[3 * i + 2]); });
}

double ShellModel::max_strain() const {
  // A maximum is exact in any order, so a plain parallel reduction keeps the bits.
  const std::size_t e = spring_count();
  double largest = 0.0;
#pragma omp parallel for num_threads(team_) schedule(static) reduction(max : largest)
  for (std::size_t s = 0; s < e; ++s) {
    if (intact[s] != 0) largest = std::max(largest, (spring_length(s) - rest_length[s]) / rest_length[s]);
  }
  return largest;
}

double ShellModel::volume() const {
  return blocked_sum(triangles.size(), team_, [&](std::size_t t) {
    const auto& [a, b, c] = triangles[t];
    const double ax = position[3 * a], ay = position[3 * a + 1], az = position[3 * a + 2];
    const double bx = position[3 * b], by = position[3 * b + 1], bz = position[3 * b + 2];
    const double cx = position[3 * c], cy = position[3 * c + 1], cz = position[3 * c + 2];
    return (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)) / 6.0;
  });
}

std::array<double, 3> ShellModel::momentum() const {
  const std::size_t n = nodes_;
  std::array<double, 3> p{};
  for (int d = 0; d < 3; ++d) {
    p[d] = blocked_sum(n, team_, [&](std::size_t i) { return mass[i] * velocity[3 * i + d]; });
  }
  return p;
}

std::array<double, 3> ShellModel::angular_momentum() const {
  const std::size_t n = nodes_;
  std::array<double, 3> l{};
  for (int d = 0; d < 3; ++d) {
    const std::size_t d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    l[d] = blocked_sum(n, team_, [&](std::size_t i) {
      return mass[i] * (position[3 * i + d1] * velocity[3 * i + d2] - position[3 * i + d2] * velocity[3 * i + d1]);
    });
  }
  return l;
}

}  // namespace shellfrag::sim
