#include "ui/render/hull_scene.hpp"

#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include "core/common/errors.hpp"
#include "ui/render/camera_framing.hpp"
#include "ui/render/image_io.hpp"
#include "ui/render/style.hpp"

namespace helmwave::render {
namespace {

/// Height of the scalar-bar strip below the hull, as a fraction of the window height.
constexpr double kScalarBarStrip = 0.2;
/// Side of the orientation-marker square, as a fraction of the window height.
constexpr double kMarkerSide = 0.2;
/// Free margin around the hull, as a fraction of its largest projected half-extent.
constexpr double kFramingMargin = 0.07;

/// A line actor over polylines (each N by 3 [m]; closed ones end at their first point), drawn in front of the
/// panels' edges that they lie on.
vtkSmartPointer<vtkActor> makeLineActor(const std::vector<mesh::VertexMatrix>& polylines, bool closed,
                                        const style::Color& color, float width) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const mesh::VertexMatrix& polyline : polylines) {
    const auto count = static_cast<vtkIdType>(polyline.rows());
    const vtkIdType first = points->GetNumberOfPoints();
    lines->InsertNextCell(closed ? count + 1 : count);
    for (vtkIdType index = 0; index < count; ++index) {
      points->InsertNextPoint(polyline(index, 0), polyline(index, 1), polyline(index, 2));
      lines->InsertCellPoint(first + index);
    }
    if (closed) {
      lines->InsertCellPoint(first);
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2.0, -8.0);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  return actor;
}

/// The caption naming the view direction, so a reader knows port from starboard.
std::string viewCaption(HullView view, bool fromBelow) {
  switch (view) {
    case HullView::Iso:
      return fromBelow ? "seen from starboard bow, below" : "seen from starboard bow, above";
    case HullView::Side:
      return "profile from starboard, bow to the right";
    case HullView::Top:
      return "plan from above, bow to the right, port up";
    case HullView::Bow:
      return "from ahead, port on the right";
  }
  return "";
}

void styleCaption(vtkCaptionActor2D* caption, int figureHeight) {
  caption->GetTextActor()->SetTextScaleModeToNone();
  style::applyTextStyle(caption->GetCaptionTextProperty(), style::TextRole::TickLabel, figureHeight);
  caption->GetCaptionTextProperty()->SetBold(0);
}

}  // namespace

HullView parseHullView(const std::string& text) {
  if (text == "iso") {
    return HullView::Iso;
  }
  if (text == "side") {
    return HullView::Side;
  }
  if (text == "top") {
    return HullView::Top;
  }
  if (text == "bow") {
    return HullView::Bow;
  }
  throw InputError("unknown view '" + text + "': expected iso, side, top or bow");
}

std::string hullViewName(HullView view) {
  switch (view) {
    case HullView::Iso:
      return "iso";
    case HullView::Side:
      return "side";
    case HullView::Top:
      return "top";
    case HullView::Bow:
      return "bow";
  }
  return "iso";
}

HullScene::HullScene(const mesh::PanelMesh& mesh, const HullSceneOptions& options, int figureHeight)
    : surface_(std::make_unique<PanelMeshPolyData>(mesh)),
      options_(options),
      figureHeight_(figureHeight),
      wettedOnly_(!mesh.empty() && mesh.bounds().second.z() <= 1e-9 * (1.0 + mesh.bounds().second.norm())),
      hullRenderer_(vtkSmartPointer<vtkRenderer>::New()),
      barRenderer_(vtkSmartPointer<vtkRenderer>::New()),
      markerRenderer_(vtkSmartPointer<vtkRenderer>::New()),
      surfaceMapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      surfaceActor_(vtkSmartPointer<vtkActor>::New()) {
  if (mesh.empty()) {
    throw InputError("cannot draw an empty mesh (no panels)");
  }
  for (auto* renderer : {hullRenderer_.Get(), barRenderer_.Get(), markerRenderer_.Get()}) {
    renderer->SetBackground(style::kBackground[0], style::kBackground[1], style::kBackground[2]);
  }
  markerRenderer_->SetLayer(1);
  markerRenderer_->InteractiveOff();
  barRenderer_->InteractiveOff();

  surfaceMapper_->SetInputData(surface_->polyData());
  surfaceMapper_->SetScalarModeToUseCellData();
  surfaceMapper_->SetColorModeToMapScalars();
  surfaceMapper_->ScalarVisibilityOff();
  surfaceActor_->SetMapper(surfaceMapper_);
  vtkProperty* property = surfaceActor_->GetProperty();
  property->SetColor(style::kHullSurface[0], style::kHullSurface[1], style::kHullSurface[2]);
  property->SetEdgeVisibility(options_.showPanelEdges ? 1 : 0);
  property->SetEdgeColor(style::kPanelEdges[0], style::kPanelEdges[1], style::kPanelEdges[2]);
  property->SetLineWidth(std::max(1.0F, 0.5F * style::lineWidth(figureHeight)));
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.0);
  property->BackfaceCullingOff();
  hullRenderer_->AddActor(surfaceActor_);

  for (const auto& loop : options_.waterlines) {
    if (loop.rows() >= 2) {
      waterlineActors_.push_back(
          makeLineActor({loop}, true, style::kWaterline, 1.5F * style::lineWidth(figureHeight)));
      hullRenderer_->AddActor(waterlineActors_.back());
    }
  }
  if (!options_.markedLines.empty()) {
    waterlineActors_.push_back(
        makeLineActor(options_.markedLines, false, style::kDefect, 3.0F * style::lineWidth(figureHeight)));
    hullRenderer_->AddActor(waterlineActors_.back());
  }

  if (!options_.title.empty()) {
    titleActor_ = vtkSmartPointer<vtkTextActor>::New();
    titleActor_->SetInput(options_.title.c_str());
    style::applyTextStyle(titleActor_->GetTextProperty(), style::TextRole::Title, figureHeight);
    titleActor_->GetTextProperty()->SetJustificationToLeft();
    titleActor_->GetTextProperty()->SetVerticalJustificationToTop();
    titleActor_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    titleActor_->GetPositionCoordinate()->SetValue(0.015, 0.975);
    hullRenderer_->AddViewProp(titleActor_);
  }

  viewCaption_ = vtkSmartPointer<vtkTextActor>::New();
  style::applyTextStyle(viewCaption_->GetTextProperty(), style::TextRole::Annotation, figureHeight);
  viewCaption_->GetTextProperty()->SetJustificationToRight();
  viewCaption_->GetTextProperty()->SetVerticalJustificationToBottom();
  viewCaption_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  viewCaption_->GetPositionCoordinate()->SetValue(0.985, 0.02);
  hullRenderer_->AddViewProp(viewCaption_);

  if (options_.showOrientationMarker) {
    axesMarker_ = vtkSmartPointer<vtkAxesActor>::New();
    axesMarker_->SetTotalLength(1.0, 1.0, 1.0);
    axesMarker_->SetShaftTypeToCylinder();
    axesMarker_->SetCylinderRadius(0.03);
    axesMarker_->SetConeRadius(0.12);
    axesMarker_->SetXAxisLabelText("x bow");
    axesMarker_->SetYAxisLabelText("y port");
    axesMarker_->SetZAxisLabelText("z up");
    styleCaption(axesMarker_->GetXAxisCaptionActor2D(), figureHeight);
    styleCaption(axesMarker_->GetYAxisCaptionActor2D(), figureHeight);
    styleCaption(axesMarker_->GetZAxisCaptionActor2D(), figureHeight);
    markerRenderer_->AddActor(axesMarker_);
  }

  if (options_.field) {
    setField(*options_.field);
  }
}

HullScene::~HullScene() = default;

void HullScene::addTo(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  window->AddRenderer(hullRenderer_);
  window->AddRenderer(barRenderer_);
  if (axesMarker_) {
    window->AddRenderer(markerRenderer_);
  }
  updateViewports();
}

void HullScene::updateViewports() {
  const bool withBar = scalarBar_.bar != nullptr;
  const double hullBottom = withBar ? kScalarBarStrip : 0.0;
  hullRenderer_->SetViewport(0.0, hullBottom, 1.0, 1.0);
  barRenderer_->SetViewport(0.0, 0.0, 1.0, withBar ? kScalarBarStrip : 1e-3);
  vtkRenderWindow* window = hullRenderer_->GetRenderWindow();
  const int* size = window != nullptr ? window->GetSize() : nullptr;
  const double aspect = size != nullptr && size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 4.0 / 3.0;
  markerRenderer_->SetViewport(0.0, hullBottom, std::min(1.0, kMarkerSide / aspect),
                               hullBottom + kMarkerSide);
}

void HullScene::setField(const PanelField& field) {
  surface_->setPanelValues(field.name, field.values);
  const auto [minimum, maximum] = colorRange(field);
  const style::NiceRange range = style::niceRange(minimum, maximum, field.range.has_value());
  vtkSmartPointer<vtkLookupTable> lut = style::makeLookupTable(field.colorMap, range.minimum, range.maximum);
  surfaceMapper_->SetLookupTable(lut);
  surfaceMapper_->SetScalarRange(lut->GetTableRange());
  surfaceMapper_->SelectColorArray(field.name.c_str());
  surfaceMapper_->ScalarVisibilityOn();
  // More ambient light when colours carry data, so that panels seen at a grazing angle keep their colour.
  surfaceActor_->GetProperty()->SetAmbient(0.5);
  surfaceActor_->GetProperty()->SetDiffuse(0.55);
  barRenderer_->RemoveAllViewProps();
  scalarBar_ = style::makeScalarBar(lut, field.label, figureHeight_, range.labelCount);
  barRenderer_->AddViewProp(scalarBar_.bar);
  barRenderer_->AddViewProp(scalarBar_.title);
  options_.field = field;
  updateViewports();
}

void HullScene::clearField() {
  surface_->clearActiveValues();
  surfaceMapper_->ScalarVisibilityOff();
  surfaceActor_->GetProperty()->SetAmbient(0.25);
  surfaceActor_->GetProperty()->SetDiffuse(0.75);
  barRenderer_->RemoveAllViewProps();
  scalarBar_ = {};
  options_.field.reset();
  updateViewports();
}

void HullScene::setView(HullView view, double viewportAspect) {
  options_.view = view;
  Eigen::Vector3d direction;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  switch (view) {
    case HullView::Iso:
      // Camera ahead, to starboard and above (below for an open wetted surface, to see its outside).
      direction = -Eigen::Vector3d(0.55, -0.85, wettedOnly_ ? -0.5 : 0.5);
      break;
    case HullView::Side:
      direction = Eigen::Vector3d::UnitY();  // camera at starboard (-y) looking to port: bow on the right
      break;
    case HullView::Top:
      direction = -Eigen::Vector3d::UnitZ();
      up = Eigen::Vector3d::UnitY();  // bow on the right, port up
      break;
    case HullView::Bow:
      direction = -Eigen::Vector3d::UnitX();  // camera ahead looking aft: port on the right
      break;
  }
  viewCaption_->SetInput(viewCaption(view, wettedOnly_).c_str());
  markerRenderer_->SetDraw(view == HullView::Iso ? 1 : 0);
  vtkPoints* points = surface_->polyData()->GetPoints();
  Eigen::MatrixX3d coordinates(points->GetNumberOfPoints(), 3);
  for (vtkIdType point = 0; point < points->GetNumberOfPoints(); ++point) {
    double xyz[3];
    points->GetPoint(point, xyz);
    coordinates.row(point) << xyz[0], xyz[1], xyz[2];
  }
  frameParallelCamera(hullRenderer_->GetActiveCamera(), coordinates, direction, up, viewportAspect,
                      kFramingMargin);

  if (axesMarker_) {
    vtkCamera* marker = markerRenderer_->GetActiveCamera();
    const Eigen::Vector3d forward = direction.normalized();
    vtkCamera* main = hullRenderer_->GetActiveCamera();
    const double* mainUp = main->GetViewUp();
    marker->ParallelProjectionOn();
    marker->SetFocalPoint(0.35, 0.35, 0.35);
    marker->SetPosition(0.35 - 5.0 * forward.x(), 0.35 - 5.0 * forward.y(), 0.35 - 5.0 * forward.z());
    marker->SetViewUp(mainUp);
    marker->SetParallelScale(1.05);
    marker->SetClippingRange(0.5, 10.0);
  }
}

vtkSmartPointer<vtkImageData> renderHullImage(const mesh::PanelMesh& mesh, const HullSceneOptions& options,
                                              const ImageSize& size, const OffscreenWindowOptions& window) {
  validateImageSize(size);
  vtkSmartPointer<vtkRenderWindow> renderWindow = createOffscreenRenderWindow(size, window);
  HullScene scene(mesh, options, size.height);
  scene.addTo(renderWindow);
  const double hullHeight = size.height * (options.field ? 1.0 - kScalarBarStrip : 1.0);
  scene.setView(options.view, static_cast<double>(size.width) / std::max(1.0, hullHeight));
  return captureImage(renderWindow);
}

void writeHullPng(const mesh::PanelMesh& mesh, const HullSceneOptions& options, const ImageSize& size,
                  const std::filesystem::path& path, const OffscreenWindowOptions& window) {
  vtkSmartPointer<vtkImageData> image = renderHullImage(mesh, options, size, window);
  writePng(image, path);
}

}  // namespace helmwave::render
