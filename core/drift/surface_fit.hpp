#pragma once
/// @file surface_fit.hpp
/// @brief Tangential gradient of a field known at the hull's collocation points, by a weighted least-squares
/// fit over each panel's neighbours (the near-field drift's HullVelocity::SurfaceFit, docs/drift.md).
///
/// Frames: every point and vector in the frame of the hull mesh (body frame, docs/conventions.md); hull
/// normals out of the body into the fluid. Units follow the field's: a potential [m^2/s] gives a velocity
/// [m/s], a velocity component [m/s] a velocity gradient [1/s].

#include <Eigen/Core>
#include <array>
#include <complex>
#include <vector>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::drift {

/// The panels around each hull panel for the surface fits.
struct HullNeighbourhood {
  /// Per panel: the panels sharing a vertex position with it (patch-built meshes may duplicate vertices
  /// along seams) whose normal turns by less than 60 degrees from its own (none across a sharp edge).
  std::vector<std::vector<int>> smooth;
  /// Per panel: 1 where some panel sharing a vertex turns by more (the panel lies at a sharp edge).
  std::vector<char> atSharpEdge;
};

/// The neighbourhood of every panel of a hull mesh. Vertices closer than 1e-9 of the hull's bounding-box
/// diagonal count as one position.
HullNeighbourhood hullNeighbourhood(const mesh::PanelMesh& hull);

/// A point that a panel's fit takes in addition to its neighbours' collocation points (the waterline).
struct ExtraPoint {
  Eigen::Vector3d point;      ///< position [m], mesh frame
  Eigen::RowVectorXcd value;  ///< the field there, one entry per column of the fitted field
};

/// Gradient of a complex surface field on the hull: the tangential part by least squares (weights 1 / d^2
/// over the tangential distance d) on each panel's smooth neighbours and its extra points, the normal part
/// as given.
///
/// A stencil whose points lie (nearly) in a line leaves one tangential direction undetermined: a strip of
/// `--side-strips` beside panels that were not cut shares no vertex with them, only hanging nodes on their
/// edges, so its neighbours are the strips above and below. Such a stencil (weighted spread along its
/// narrower tangential direction below 1e-3 of the wider one) is widened ring by ring (the neighbours'
/// neighbours, then theirs) until it spans the tangent plane or no panel is left to add.
/// A panel with no usable stencil at all gets a zero gradient.
///
/// @param hull the hull mesh (nH panels)
/// @param neighbourhood hullNeighbourhood(hull)
/// @param points the collocation points, nH x 3 [m]
/// @param values the field at the points, nH x K (K fields fitted at once)
/// @param normalDerivative the field's derivative along each panel's normal at its point, nH x K
/// @param extra per panel (nH entries), additional points on its edges with their values
/// @return the x, y and z components of the gradient, each nH x K
std::array<Eigen::MatrixXcd, 3> surfaceFitGradient(const mesh::PanelMesh& hull,
                                                   const HullNeighbourhood& neighbourhood,
                                                   const Eigen::MatrixX3d& points,
                                                   const Eigen::MatrixXcd& values,
                                                   const Eigen::MatrixXcd& normalDerivative,
                                                   const std::vector<std::vector<ExtraPoint>>& extra);

}  // namespace helmwave::drift
