#include "ui/render/panel_mesh_polydata.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include "core/common/errors.hpp"
#include "ui/render/style.hpp"

namespace helmwave::render {

PanelMeshPolyData::PanelMeshPolyData(const mesh::PanelMesh& mesh)
    : polyData_(vtkSmartPointer<vtkPolyData>::New()),
      panelCount_(mesh.panelCount()),
      vertexCount_(mesh.vertexCount()) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vertexCount_);
  polyData_->SetPoints(points);
  setVertexPositions(mesh.vertices());

  auto polygons = vtkSmartPointer<vtkCellArray>::New();
  polygons->AllocateExact(panelCount_, 4 * panelCount_);
  for (const mesh::Panel& panel : mesh.panels()) {
    vtkIdType corners[4];
    const int count = panel.cornerCount();
    for (int corner = 0; corner < count; ++corner) {
      corners[corner] = panel.vertices[static_cast<std::size_t>(corner)];
    }
    polygons->InsertNextCell(count, corners);
  }
  polyData_->SetPolys(polygons);
}

void PanelMeshPolyData::setPanelValues(const std::string& name,
                                       const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() != panelCount_) {
    throw InputError("panel field '" + name + "' has " + std::to_string(values.size()) + " values for " +
                     std::to_string(panelCount_) + " panels");
  }
  vtkCellData* cells = polyData_->GetCellData();
  auto* array = vtkDoubleArray::SafeDownCast(cells->GetAbstractArray(name.c_str()));
  if (array == nullptr) {
    auto created = vtkSmartPointer<vtkDoubleArray>::New();
    created->SetName(name.c_str());
    created->SetNumberOfComponents(1);
    created->SetNumberOfTuples(panelCount_);
    cells->AddArray(created);
    array = created;
  }
  std::copy(values.data(), values.data() + values.size(), array->GetPointer(0));
  array->Modified();
  cells->SetActiveScalars(name.c_str());
  polyData_->Modified();
}

void PanelMeshPolyData::setVertexPositions(const mesh::VertexMatrix& vertices) {
  if (vertices.rows() != vertexCount_) {
    throw InputError("vertex update has " + std::to_string(vertices.rows()) + " rows for " +
                     std::to_string(vertexCount_) + " mesh vertices");
  }
  vtkPoints* points = polyData_->GetPoints();
  for (Eigen::Index vertex = 0; vertex < vertexCount_; ++vertex) {
    points->SetPoint(vertex, vertices(vertex, 0), vertices(vertex, 1), vertices(vertex, 2));
  }
  points->Modified();
  polyData_->Modified();
}

void PanelMeshPolyData::clearActiveValues() {
  polyData_->GetCellData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  polyData_->Modified();
}

vtkSmartPointer<vtkActor> makeNeutralHullActor(const PanelMeshPolyData& surface) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(surface.polyData());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(style::kHullSurface[0], style::kHullSurface[1], style::kHullSurface[2]);
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.7);
  return actor;
}

}  // namespace helmwave::render
