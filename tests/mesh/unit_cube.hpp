#pragma once
/// @file unit_cube.hpp
/// @brief The unit cube [0,1]^3 as 6 quads with outward normals, shared by the mesh tests.
#include <vector>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::mesh::testing {

inline PanelMesh unitCube() {
  VertexMatrix v(8, 3);
  v << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  std::vector<Panel> p{Panel::quad(0, 3, 2, 1), Panel::quad(4, 5, 6, 7), Panel::quad(0, 1, 5, 4),
                       Panel::quad(2, 3, 7, 6), Panel::quad(1, 2, 6, 5), Panel::quad(0, 4, 7, 3)};
  return PanelMesh(v, p);
}

}  // namespace helmwave::mesh::testing
