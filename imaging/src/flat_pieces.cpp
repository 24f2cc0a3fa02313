#include "shellfrag/imaging/flat_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::imaging {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// An orthonormal basis (e1, e2) of the plane perpendicular to unit vector c.
std::pair<Vec3, Vec3> tangent_basis(const Vec3& c) {
  const Vec3 helper = std::abs(c[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = unit(cross(helper, c));
  return {e1, cross(c, e1)};
}

// Signed area: positive for counter-clockwise vertices (x right, y up).
double signed_area(const std::vector<Point2>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return twice / 2;
}

}  // namespace

std::vector<std::vector<Vec3>> voronoi_cells(const ShellGeometry& shell) {
  const std::size_t n = shell.positions.size();
  std::vector<std::vector<Vec3>> cells(n);
  std::vector<Vec3> centre(shell.triangles.size());
  for (std::size_t t = 0; t < shell.triangles.size(); ++t) {
    const auto& tri = shell.triangles[t];
    const Vec3& a = shell.positions[static_cast<std::size_t>(tri[0])];
    const Vec3& b = shell.positions[static_cast<std::size_t>(tri[1])];
    const Vec3& c = shell.positions[static_cast<std::size_t>(tri[2])];
    centre[t] = unit(cross(sub(b, a), sub(c, a)));  // outward: counter-clockwise seen from outside
    for (const auto id : tri) cells[static_cast<std::size_t>(id)].push_back(centre[t]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = unit(shell.positions[i]);
    const auto basis = tangent_basis(u);  // not a structured binding: Clang 14 cannot capture one
    const Vec3& e1 = basis.first;
    const Vec3& e2 = basis.second;
    auto& cell = cells[i];
    std::sort(cell.begin(), cell.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2(dot(p, e2), dot(p, e1)) < std::atan2(dot(q, e2), dot(q, e1));
    });
  }
  return cells;
}

Point2 lambert_equal_area(const Vec3& u, const Vec3& centre, const Vec3& e1, const Vec3& e2) {
  const double k = std::sqrt(2.0 / (1.0 + dot(u, centre)));
  return {k * dot(u, e1), k * dot(u, e2)};
}

std::vector<FlatPiece> lay_flat(const ShellGeometry& shell, double shell_diameter_mm) {
  const std::size_t n = shell.positions.size();
  const auto cells = voronoi_cells(shell);
  const double scale = shell_diameter_mm / 2.0;                                     // mm per unit of the unit sphere
  const double area_scale = std::pow(shell_diameter_mm / (2.0 * shell.radius), 2);  // mm^2 per m^2
  const auto k = static_cast<std::size_t>(shell.fragment_count());
  std::vector<std::vector<std::size_t>> nodes(k);
  for (std::size_t i = 0; i < n; ++i) nodes[static_cast<std::size_t>(shell.fragment[i])].push_back(i);

  std::vector<FlatPiece> pieces;
  pieces.reserve(k);
  for (std::size_t f = 0; f < k; ++f) {
    if (nodes[f].empty()) continue;  // ids need not be dense
    FlatPiece piece;
    piece.fragment = static_cast<std::int64_t>(f);
    piece.node_count = static_cast<std::int64_t>(nodes[f].size());
    Vec3 sum{0, 0, 0};
    for (const auto i : nodes[f]) {
      const Vec3 u = unit(shell.positions[i]);
      for (int d = 0; d < 3; ++d)
        sum[static_cast<std::size_t>(d)] += shell.node_area[i] * u[static_cast<std::size_t>(d)];
      piece.sim_mass += shell.node_mass[i];
      piece.sphere_area_mm2 += shell.node_area[i] * area_scale;
    }
    // A fragment covering (nearly) the whole sphere has no preferred centre: take its first node.
    const Vec3 c = dot(sum, sum) > 1e-24 ? unit(sum) : unit(shell.positions[nodes[f].front()]);
    // The point opposite c lies in the Voronoi cell of the node nearest to it: if that node is
    // ours, the piece covers the map's singular point.
    std::size_t nearest = 0;
    double best = 2;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = dot(unit(shell.positions[i]), c);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    if (shell.fragment[nearest] == static_cast<std::int64_t>(f)) {
      throw InputError(shell.source + ": fragment " + std::to_string(f) + " (" + std::to_string(nodes[f].size()) +
                       " of " + std::to_string(n) +
                       " nodes) covers the point opposite its centre and cannot be laid flat (an unbroken shell?)");
    }
    const auto [e1, e2] = tangent_basis(c);
    double min_cos = 1;
    for (const auto i : nodes[f]) {
      std::vector<Point2> poly;
      poly.reserve(cells[i].size());
      for (const Vec3& v : cells[i]) {
        min_cos = std::min(min_cos, dot(v, c));
        const Point2 p = lambert_equal_area(v, c, e1, e2);
        poly.push_back({p[0] * scale, p[1] * scale});
      }
      // Cells are in counter-clockwise order about their node seen from outside, and the map
      // keeps orientation where it is one-to-one: a cell that comes out clockwise has folded over
      // its neighbours (a piece reaching round to near the map's singular point, such as a shell
      // with one node knocked out), and its planar area would be counted twice.
      const double a = signed_area(poly);
      if (!(a > 0)) {
        throw InputError(shell.source + ": fragment " + std::to_string(f) + " (" + std::to_string(nodes[f].size()) +
                         " of " + std::to_string(n) + " nodes) folds over itself when laid flat (the cell of node " +
                         std::to_string(i) +
                         " flips orientation): it wraps too far round the shell to be pressed flat");
      }
      piece.planar_area_mm2 += a;
      piece.cells.push_back(std::move(poly));
    }
    piece.angular_radius_deg = std::acos(std::clamp(min_cos, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    // Principal axis of the vertices along x.
    double mx = 0, my = 0, count = 0;
    for (const auto& poly : piece.cells)
      for (const auto& p : poly) {
        mx += p[0];
        my += p[1];
        ++count;
      }
    mx /= count;
    my /= count;
    double sxx = 0, syy = 0, sxy = 0;
    for (const auto& poly : piece.cells)
      for (const auto& p : poly) {
        sxx += (p[0] - mx) * (p[0] - mx);
        syy += (p[1] - my) * (p[1] - my);
        sxy += (p[0] - mx) * (p[1] - my);
      }
    double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    // The bounding box of the turned piece: lie it with its longer side along x.
    const auto extent = [&](double a) {
      double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
      for (const auto& poly : piece.cells)
        for (const auto& p : poly) {
          const double x = std::cos(a) * (p[0] - mx) + std::sin(a) * (p[1] - my);
          const double y = -std::sin(a) * (p[0] - mx) + std::cos(a) * (p[1] - my);
          lo_x = std::min(lo_x, x);
          hi_x = std::max(hi_x, x);
          lo_y = std::min(lo_y, y);
          hi_y = std::max(hi_y, y);
        }
      return std::pair{hi_x - lo_x, hi_y - lo_y};
    };
    if (const auto [w, h] = extent(angle); h > w) angle += std::numbers::pi / 2;
    const double ca = std::cos(angle), sa = std::sin(angle);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (auto& poly : piece.cells)
      for (auto& p : poly) {
        const double x = ca * (p[0] - mx) + sa * (p[1] - my);
        const double y = -sa * (p[0] - mx) + ca * (p[1] - my);
        p = {x, y};
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
      }
    for (auto& poly : piece.cells)
      for (auto& p : poly) p = {p[0] - x0, p[1] - y0};
    piece.width_mm = x1 - x0;
    piece.height_mm = y1 - y0;
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

}  // namespace shellfrag::imaging
