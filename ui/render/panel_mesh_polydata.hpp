#pragma once
/// @file panel_mesh_polydata.hpp
/// @brief Core panel mesh -> vtkPolyData adapter. The topology (points and polygons) is built once; the
/// GUI replays a simulation by overwriting per-panel values (and, for a moving mesh, the point
/// coordinates) in place, so each frame costs one copy of #P doubles and no reallocation.

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <string>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::render {

/// vtkPolyData view of a PanelMesh: one VTK point per mesh vertex, one polygon (triangle or quad) per
/// panel, in the mesh's order, so cell id == panel index.
class PanelMeshPolyData {
 public:
  /// Builds points (#V) and polygons (#P) from mesh [m].
  explicit PanelMeshPolyData(const mesh::PanelMesh& mesh);

  /// The VTK data set (owned by this adapter; keep the adapter alive while it is used).
  vtkPolyData* polyData() const { return polyData_; }
  /// Number of panels (cells) [-].
  Eigen::Index panelCount() const { return panelCount_; }
  /// Number of vertices (points) [-].
  Eigen::Index vertexCount() const { return vertexCount_; }

  /// Writes values (#P, one per panel, any unit) into the cell array called name (created on first use,
  /// overwritten in place afterwards) and makes it the active cell scalars. Throws InputError when the size
  /// is not #P.
  void setPanelValues(const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& values);

  /// Moves the points to vertices (#V by 3 [m], same topology). Throws InputError when the size differs.
  void setVertexPositions(const mesh::VertexMatrix& vertices);

  /// No active cell scalars (the surface is drawn in one colour).
  void clearActiveValues();

 private:
  vtkSmartPointer<vtkPolyData> polyData_;
  Eigen::Index panelCount_ = 0;
  Eigen::Index vertexCount_ = 0;
};

/// An actor drawing surface (kept alive by the caller) in the neutral hull colour of the style, without
/// panel edges or values: the hull shown in place in a wave scene.
vtkSmartPointer<vtkActor> makeNeutralHullActor(const PanelMeshPolyData& surface);

}  // namespace helmwave::render
