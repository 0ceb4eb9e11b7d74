#pragma once
/// @file mesh_checks.hpp
/// @brief Topology and quality checks of a panel mesh, usable by every module: boundary and
/// non-manifold edges, closedness, degenerate panels, non-finite coordinates, consistent and outward
/// orientation, and the waterline loops of an open wetted surface.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::mesh {

/// Edge topology of a mesh. An edge is the segment between two consecutive corners of a panel.
struct EdgeTopology {
  /// Edges used by exactly one panel, directed as that panel traverses them (from, to).
  std::vector<std::array<int, 2>> boundaryEdges;
  /// The panel of each boundary edge (same order as boundaryEdges).
  std::vector<int> boundaryEdgePanels;
  /// Edges used by three or more panels (smaller vertex index first).
  std::vector<std::array<int, 2>> nonManifoldEdges;
  /// Number of panels on each non-manifold edge (same order as nonManifoldEdges).
  std::vector<int> nonManifoldEdgeUse;
  /// Number of distinct edges.
  std::size_t edgeCount = 0;

  /// True when every edge is shared by exactly two panels (a watertight, manifold surface).
  bool closed() const { return boundaryEdges.empty() && nonManifoldEdges.empty(); }
};

/// Builds the edge topology of mesh.
EdgeTopology analyzeEdges(const PanelMesh& mesh);

/// Indices of the panels whose area is at most relativeTolerance times the square of the mesh's
/// bounding-box diagonal, or that use the same vertex twice.
std::vector<Eigen::Index> findDegeneratePanels(const PanelMesh& mesh, double relativeTolerance = 1e-12);

/// Indices of rows of vertices (#V by 3) that hold a NaN or infinite coordinate.
std::vector<Eigen::Index> findNonFiniteVertices(const VertexMatrix& vertices);

/// Volume [m^3] enclosed by the surface together with the plane z = 0: the sum over panels of
/// z_centroid * n_z * area (divergence theorem with F = (0, 0, z), exact for flat panels). For a closed
/// surface it is the enclosed volume; for an open wetted surface whose boundary lies on z = 0 it is the
/// displaced volume. Positive when the normals point out of the body.
double enclosedVolume(const PanelMesh& mesh);

/// Result of orientPanels.
struct OrientationResult {
  /// The mesh with consistently oriented panels, normals out of the body.
  PanelMesh mesh;
  /// Number of panels whose vertex order was reversed relative to the input.
  int flippedPanels = 0;
  /// Number of edge-connected components.
  int components = 0;
  /// Components whose outward direction could not be decided (enclosed volume ~ 0, e.g. a flat sheet);
  /// they are left consistently oriented as their first panel was.
  int undecidedComponents = 0;
};

/// Orients every edge-connected component consistently (breadth-first over shared edges), then outward:
/// a component that is closed or bounded only by the waterline z = 0 is flipped as a whole when its
/// enclosedVolume is negative; a component with open edges off z = 0 (a patch of a non-conforming mesh,
/// core/mesh/seams.hpp) is flipped when rays from points just off its panels along their normals, heading
/// down, mostly cross the whole mesh an odd number of times (the normals point into the body). Valid when the
/// whole mesh is closed, or closed by z = 0, up to seams. Throws MeshError when a component is not
/// orientable (e.g. a Moebius strip, or a non-manifold edge forcing a contradiction), naming the panel.
OrientationResult orientPanels(const PanelMesh& mesh);

/// The boundary edges of an open wetted surface chained into closed loops, each an N by 3 matrix of
/// points (last point not repeated), ordered counter-clockwise seen from above for an outer loop when the
/// normals point out of the body (i.e. opposite to the panels' own traversal). Throws MeshError when the
/// boundary edges do not form closed loops.
std::vector<VertexMatrix> boundaryLoops(const PanelMesh& mesh);

/// Throws MeshError naming what (e.g. the file) when mesh is not closed: the number of open and
/// non-manifold edges and the coordinates of the first one.
void requireClosed(const PanelMesh& mesh, const std::string& what);

}  // namespace helmwave::mesh
