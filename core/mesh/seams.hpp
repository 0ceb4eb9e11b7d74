#pragma once
/// @file seams.hpp
/// @brief Non-conforming seams of patch-built meshes (WAMIT, NEMOH and CAD exports): open edges that are
/// matched by other open edges within a small gap (T-junctions, hanging nodes, small cracks) are seams, not
/// holes. A source panel method needs no conforming mesh, so a seam is accepted; an open edge with nothing
/// against it is a hole (or the waterline, or the plane of symmetry of a half hull).

#include <array>
#include <vector>

#include "core/mesh/mesh_checks.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::mesh {

/// Largest gap across a seam accepted as a crack, relative to the mesh's bounding-box diagonal [-]. The MSS
/// meshes: the tanker's widest crack is 0.015 m (6e-5 of its diagonal); the semi-submersible's low-order
/// mesh (written by WAMIT from its higher-order geometry) has gaps of 0.153 m (1.1e-3 of its diagonal, 4 %
/// of the 3.7 m edges) where the pontoon deck's polygonal opening meets the column's polygon.
inline constexpr double kSeamGapRelative = 5e-3;
/// Largest gap across a seam relative to the length of the open edge [-] (so that the open edges around a
/// missing panel, which meet at corners, are never taken for a seam).
inline constexpr double kSeamGapPerEdgeLength = 0.2;
/// Vertices within this fraction of the mesh's bounding-box diagonal of z = 0 are on the waterline [-].
inline constexpr double kWaterlineRelative = 1e-6;

/// The open (boundary) edges of a mesh, sorted by what they are.
struct OpenEdgeClasses {
  /// Indices into EdgeTopology::boundaryEdges: edges with both ends on z = 0 (|z| <= waterline tolerance).
  std::vector<int> waterline;
  /// Edges matched by other open edges within the gap tolerance (T-junctions, hanging nodes, cracks).
  std::vector<int> seams;
  /// Edges off z = 0 with nothing against them: holes.
  std::vector<int> holes;
  /// Widest gap found across a seam [m] (0 for exactly matching T-junctions).
  double largestSeamGap = 0.0;
};

/// Sorts the open edges of mesh (topology = analyzeEdges(mesh)). An open edge is a seam when the points at
/// 1/4, 1/2 and 3/4 of its length are each within min(gapTolerance, kSeamGapPerEdgeLength * its length) [m]
/// of another open edge. waterlineTolerance [m]: |z| below which a vertex is on z = 0. With
/// exemptWaterline, edges on z = 0 are put in `waterline` without a seam test; without it every open edge
/// is tested (a closed hull cut by nothing).
OpenEdgeClasses classifyOpenEdges(const PanelMesh& mesh, const EdgeTopology& topology, double gapTolerance,
                                  double waterlineTolerance, bool exemptWaterline = true);

/// Default tolerances for mesh: kSeamGapRelative and kWaterlineRelative times its bounding-box diagonal.
OpenEdgeClasses classifyOpenEdges(const PanelMesh& mesh, const EdgeTopology& topology);

/// The wetted surface with its waterline made continuous and its loops: chains of open edges on z = 0 that
/// end within gapTolerance [m] of the start of another chain (a crack where a seam meets the waterline) are
/// joined by welding the two end vertices into one (at their midpoint). The loops are counter-clockwise seen
/// from above for an outer waterline when the normals point out of the body. Open chains left over (gaps
/// wider than gapTolerance) are returned in `unclosedEnds` (their two end points) and not made loops.
struct WaterlineRepair {
  WettedSurface wetted;
  /// Crack ends welded on the waterline.
  int joinedGaps = 0;
  /// Widest gap closed [m].
  double largestJoinedGap = 0.0;
  /// End points of waterline chains that could not be closed [m].
  std::vector<std::array<Eigen::Vector3d, 2>> unclosedEnds;
};
WaterlineRepair closeWaterline(const PanelMesh& wetted, double gapTolerance, double waterlineTolerance);

}  // namespace helmwave::mesh
