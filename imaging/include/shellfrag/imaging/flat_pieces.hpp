#pragma once
// Each fragment of a simulated shell laid flat, as it would lie on a scanner: its nodes'
// Voronoi cells unrolled onto the fragment's tangent plane and scaled to a physical shell.
//
// Voronoi cell of node i: the circumcentres of the triangles incident to i, projected on the
// sphere (the unit normal (b - a) x (c - a) of triangle abc, times R), in angular order about
// i. Two cells of one fragment share the Voronoi vertices of their common edge exactly, so
// the unrolled cells tile the piece without gaps.
//
// Map: Lambert's azimuthal equal-area projection about the fragment's centre direction
// c = sum_i A_i u_i / |sum_i A_i u_i| (u_i = node direction, A_i its area): a point at angle
// theta from c in direction (u.e1, u.e2) goes to
//   (x, y) = R sqrt(2 / (1 + cos theta)) (u.e1, u.e2),   planar radius 2 R sin(theta / 2).
// Chosen because a fragment's mass is its area (pixel count): an equal-area map keeps every
// region's area (a gnomonic map would magnify it by 1 / cos^3 theta), so the pixel mass stays
// proportional to the simulated mass. Shapes distort: at angle theta the map shrinks radial
// lengths by cos(theta / 2) and stretches tangential ones by 1 / cos(theta / 2) (3.5% at
// theta = 30 deg, 41% at 90 deg; a real shell piece that large would crack when pressed flat).
// The cells' straight edges between projected vertices differ from the projected arcs by
// O((cell size / R)^2); planar_area_mm2 / sphere_area_mm2 measures the net effect.
// planar_area_mm2 sums signed cell areas: a cell that comes out clockwise (the map folded it
// over its neighbours, e.g. a shell with one node knocked out) is an InputError naming the
// fragment, like a piece that covers the point opposite its centre.
//
// Every piece is then turned so that its principal axis (of its cell vertices) lies along x or
// y, whichever makes the box wider than tall, and shifted so that its box starts at (0, 0).
#include <array>
#include <cstdint>
#include <vector>

#include "shellfrag/imaging/shell_geometry.hpp"

namespace shellfrag::imaging {

using Point2 = std::array<double, 2>;  // (x, y) in mm on the page, y down

struct FlatPiece {
  std::int64_t fragment = 0;               // fragment id in the run
  std::int64_t node_count = 0;             // nodes (Voronoi cells) in the piece
  double sim_mass = 0;                     // sum of its node masses [kg]
  double sphere_area_mm2 = 0;              // sum of its nodes' spherical Voronoi areas, scaled [mm^2]
  double planar_area_mm2 = 0;              // area of the unrolled polygons [mm^2]
  double angular_radius_deg = 0;           // largest angle between c and a cell vertex
  double width_mm = 0, height_mm = 0;      // bounding box after turning
  std::vector<std::vector<Point2>> cells;  // one polygon per node [mm], box at (0, 0)
};

// Voronoi cell directions (unit vectors, angular order) of every node: (N) lists of vertices.
std::vector<std::vector<std::array<double, 3>>> voronoi_cells(const ShellGeometry& shell);

// Lambert azimuthal equal-area map of unit vector `u` about unit vector `centre` with the
// plane basis (e1, e2) perpendicular to it; radius R = 1. Precondition: u != -centre.
Point2 lambert_equal_area(const std::array<double, 3>& u, const std::array<double, 3>& centre,
                          const std::array<double, 3>& e1, const std::array<double, 3>& e2);

// Every fragment as a flat piece, pieces in fragment order, at a shell of diameter
// `shell_diameter_mm` (the run's radius R maps to shell_diameter_mm / 2). InputError naming
// the run file when a fragment covers the point opposite its centre (it cannot be unrolled:
// the map is singular there, e.g. an unbroken shell).
std::vector<FlatPiece> lay_flat(const ShellGeometry& shell, double shell_diameter_mm);

}  // namespace shellfrag::imaging
