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

/// A panel whose unit normal has a vertical component below this is a side panel for splitSidePanels: its
/// surface leans less than 30 deg from the vertical.
inline constexpr double kSidePanelNormalZLimit = 0.5;

/// The mesh with every side panel (a quadrilateral with |n_z| below kSidePanelNormalZLimit) cut into `strips`
/// quadrilaterals stacked in depth: its two opposite edges that rise or fall the most (the larger sum of
/// |dz|) are divided into `strips` equal parts and the division points joined. Triangles and bottom panels
/// are kept. Neighbours that share a divided edge share its points (one per fraction, whichever side divides
/// it first); a kept panel beside a divided edge sees hanging nodes, which a source panel method accepts
/// (core/mesh/seams.hpp). New vertices lie on the edges, so planar panels keep their area, volume and
/// waterplane exactly; the waterline edges (which do not rise) are kept whole. Orientation is kept. Why
/// (docs/mesh-import-wamit.md, "Sway and yaw damping and the hull's rows at the waterline"): the horizontal
/// modes' radiation damping of the time-domain Rankine method converges with the depth of the hull's panel
/// rows at the waterline; strips = 1 returns the mesh unchanged.
PanelMesh splitSidePanels(const PanelMesh& mesh, int strips);

}  // namespace helmwave::mesh
