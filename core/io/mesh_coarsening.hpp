#pragma once
/// @file mesh_coarsening.hpp
/// @brief Coarsening of an imported wetted surface to a requested panel count (`--panels N` below a mesh
/// file's count) by edge collapse with CGAL's Surface_mesh_simplification, keeping the waterline as it is.
/// The one place in Helmwave that uses CGAL (mesh_coarsening.cpp); the rule and its accuracy on the MSS
/// tanker are in docs/mesh-formats.md (*`--panels` on a mesh file*).

#include <Eigen/Core>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::io {

/// Smallest triangle quality q = 4 sqrt(3) area / (sum of squared edge lengths) (1 for an equilateral
/// triangle, 0 for a degenerate one) that a collapse may create, unless the triangle was already worse
/// before it [-]. 0.3 keeps every angle above about 10 degrees.
inline constexpr double kCoarseningMinimumTriangleQuality = 0.3;
/// Largest turn of a triangle's normal that a collapse may cause [deg]: keeps sharp edges (a transom, the
/// corners of a barge) and refuses folds.
inline constexpr double kCoarseningMaximumNormalTurnDegrees = 45.0;
/// Largest sum of the absolute volume changes of all collapses, as a fraction of the enclosed volume [-]: a
/// tenth of kCoarsenedHydrostaticsTolerance, so that the volume rule holds with room for closing the seams,
/// and the centre of buoyancy stays put (the collapses that change the volume are those onto the waterline,
/// which are not spread evenly along the hull: with 5e-4 the tanker's x_B moved by 0.055 m, with 1e-4 by
/// 0.011 m).
inline constexpr double kCoarseningVolumeBudget = 1e-4;

/// `--panels N` on a mesh file coarsens only when the panel count comes within this fraction of N [-]
/// (issue 15's acceptance: 10 %).
inline constexpr double kCoarsenedCountTolerance = 0.1;
/// ... and the volume and the waterplane area within this fraction of the file's [-] (issue 15: 0.1 %).
inline constexpr double kCoarsenedHydrostaticsTolerance = 1e-3;

/// What coarsenToPanelCount made.
struct CoarsenedSurface {
  /// The coarsened wetted surface [m], body frame: triangles, normals out of the body, with every open edge
  /// on z = 0 (the waterline) of the input unchanged.
  mesh::PanelMesh mesh;
  /// Triangles before the first collapse (each quadrilateral split along its shorter diagonal, seams closed).
  Eigen::Index trianglesBeforeCollapse = 0;
  /// Open edges off z = 0 of the input (non-conforming seams: T-junctions, hanging nodes, cracks) that were
  /// closed by snapping and stitching before collapsing.
  Eigen::Index closedSeamEdges = 0;
  /// Open edges on z = 0 kept as they are (never collapsed, their vertices never moved).
  Eigen::Index waterlineEdges = 0;
  /// Snapping tolerance used to close the seams [m]: twice the widest crack found, plus waterlineTolerance.
  double seamSnapTolerance = 0.0;
  /// Sum of the absolute volume changes of the collapses [m^3] (at most kCoarseningVolumeBudget of the
  /// volume).
  double collapseVolumeChange = 0.0;
};

/// The wetted surface coarsened towards targetPanels triangles by edge collapse (CGAL
/// Surface_mesh_simplification). Each quadrilateral is split in two triangles along its shorter diagonal;
/// non-conforming seams (open edges off z = 0 that other open edges meet within gapTolerance [m], see
/// core/mesh/seams.hpp) are closed by snapping their vertices onto each other's vertices and edges
/// (tolerance twice the widest crack) and stitching (CGAL Polygon_mesh_processing:
/// experimental::snap_borders, stitch_borders). Then the shortest edge is collapsed first, so that the panels
/// tend to a uniform size, to the Lindstrom-Turk position, which keeps the enclosed volume (exactly, away
/// from the waterline). The open edges on z = 0 (the waterline, |z| <= waterlineTolerance [m], set to z = 0
/// exactly) are constrained: never collapsed and their vertices never moved (an edge touching the waterline
/// collapses onto its waterline vertex), so that the waterline, the waterplane and the free-surface grid that
/// starts on it stay the file's. A collapse is refused when it would make a triangle of quality below
/// kCoarseningMinimumTriangleQuality (unless it was already below), turn a triangle's normal by more than
/// kCoarseningMaximumNormalTurnDegrees, take the sum of the absolute volume changes above
/// kCoarseningVolumeBudget of the volume, or place a vertex outside the input's bounding box (below the keel,
/// beyond the ends or the beam: the main dimensions stay the file's). The result has targetPanels (>= 1)
/// triangles, or more when no further collapse is allowed; the caller checks the count. Throws MeshError (a
/// message to be prefixed with the file's name) when the surface is not an oriented 2-manifold, naming the
/// panel, or when open edges off z = 0 remain after the seams were closed, naming the first.
CoarsenedSurface coarsenToPanelCount(const mesh::PanelMesh& wetted, Eigen::Index targetPanels,
                                     double gapTolerance, double waterlineTolerance);

}  // namespace helmwave::io
