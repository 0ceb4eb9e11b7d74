#pragma once
/// @file waterline_area.hpp
/// @brief Test helper of tests/mesh: the signed area of a waterline loop, computed independently of the
/// library (shoelace formula) so that the tests check the library's loops against it.

#include <Eigen/Core>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::mesh::test_support {

/// Signed area [m^2] enclosed by a closed loop of points (rows x, y, z; z ignored), by the shoelace formula:
/// positive when the loop runs counter-clockwise seen from above (z up).
inline double signedArea(const VertexMatrix& loop) {
  double area = 0.0;
  for (Eigen::Index k = 0; k < loop.rows(); ++k) {
    const Eigen::Index next = (k + 1) % loop.rows();
    area += 0.5 * (loop(k, 0) * loop(next, 1) - loop(next, 0) * loop(k, 1));
  }
  return area;
}

}  // namespace helmwave::mesh::test_support
