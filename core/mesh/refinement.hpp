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

/// The mesh with every panel on the waterline (a quadrilateral or triangle with one edge on z = 0, whatever
/// its slope) whose other corners lie deeper than `depth` [m] cut in two: a top strip, the quadrilateral
/// between the waterline edge and the points `depth` below the waterline on the two rising edges, and the
/// rest of the panel (a quadrilateral, or the triangle's apex). Each division point lies on its edge at that
/// depth, so the two panels beside a shared edge share it, and the waterline edges stay whole. Other panels
/// are kept (also one with a corner less than 1e-9 relative deeper than `depth`); a kept panel beside a
/// divided edge sees a hanging node (core/mesh/seams.hpp). Planar panels keep their area, volume and
/// waterplane exactly; orientation is kept. Why: as splitSidePanels, with
/// the rows below the top one left as they are (docs/mesh-import-wamit.md, "A thin strip at the
/// waterline"). Vertices within 1e-9 of the mesh's size of z = 0 count as on the waterline. depth must be
/// positive and finite (InputError otherwise). With `cutDeeperThan` [m] (>= depth; 0: depth), only the panels
/// whose other corners lie deeper than it are cut, so that no panel is left with a sliver below its strip.
PanelMesh splitWaterlineRow(const PanelMesh& mesh, double depth, double cutDeeperThan = 0.0);

}  // namespace helmwave::mesh
