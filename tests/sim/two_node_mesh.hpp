#pragma once
// The smallest mesh a force or a contact can be checked on by hand.
#include "shellfrag/sim/shell_mesh.hpp"

namespace shellfrag::testing {

// Two nodes 2 m apart along x, of the given cell areas, joined by one spring of rest length
// 2 m and width (dual length) w = 0.5 m.
inline sim::ShellMesh two_node_mesh(double area_a, double area_b) {
  sim::ShellMesh m;
  m.radius = 1.0;
  m.positions = {{-1, 0, 0}, {1, 0, 0}};
  m.springs = {{0, 1}};
  m.node_area = {area_a, area_b};
  m.rest_length = {2.0};
  m.dual_length = {0.5};
  return m;
}

}  // namespace shellfrag::testing
