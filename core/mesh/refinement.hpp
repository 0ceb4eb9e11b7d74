#pragma once
/// @file refinement.hpp
/// @brief Refinement of an imported panel mesh to a requested panel count (`--panels N` on a mesh file), in
/// core with no remeshing library: panels are split, never moved, so the surface, its waterline and its
/// hydrostatics stay those of the file's panels.

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::mesh {

/// The mesh with its largest panels split until it has targetPanels panels (exactly, when targetPanels is
/// above the current count; the mesh unchanged otherwise). A quadrilateral is split in two quadrilaterals
/// through the midpoints of its two longer opposite edges, a triangle in two triangles through the midpoint
/// of its longest edge; the largest panel by area is split first (ties: lowest index), so the panels tend to
/// a uniform size. New vertices lie on the panels' edges (a vertex on z = 0 stays on z = 0), so planar
/// panels keep their area, volume and waterplane exactly; a warped quadrilateral's halves follow its
/// bilinear surface. A split leaves a hanging node on the neighbour across each split edge until that
/// neighbour is split too (then they share the midpoint): non-conforming without cracks, which a source panel
/// method accepts (core/mesh/seams.hpp). Each corner keeps its orientation.
PanelMesh refineToPanelCount(const PanelMesh& mesh, Eigen::Index targetPanels);

}  // namespace helmwave::mesh
