#include "ui/qt/scene_view.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCornerAnnotation.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QMimeData>
#include <QTimer>
#include <QUrl>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/conventions.hpp"
#include "ui/qt/time_history_view.hpp"
#include "ui/render/maneuver_figures.hpp"
#include "ui/render/panel_mesh_polydata.hpp"
#include "ui/render/style.hpp"
#include "ui/render/surface_field_sampler.hpp"

Q_LOGGING_CATEGORY(guiTiming, "helmwave.gui.timing", QtWarningMsg)

namespace helmwave::gui {

namespace style = helmwave::render::style;

namespace {

/// The panels of mesh whose centroid lies above the calm waterline (the dry part of a closed hull), on the
/// same vertices.
mesh::PanelMesh dryPanels(const mesh::PanelMesh& closedHull) {
  std::vector<mesh::Panel> kept;
  for (Eigen::Index p = 0; p < closedHull.panelCount(); ++p)
    if (closedHull.centroids()(p, 2) > 0.0)
      kept.push_back(closedHull.panels()[static_cast<std::size_t>(p)]);
  return mesh::PanelMesh(closedHull.vertices(), std::move(kept));
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

constexpr int kWaterResolution = 160;  // grid lines per side of the wave field
constexpr std::size_t kMaxTrackPoints = 3000;
constexpr double kInspectionWaterOpacity = 0.45;

}  // namespace

SceneView::SceneView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // No multisampling: on software OpenGL (Mesa llvmpipe, Xvfb) 8x MSAA multiplies the cost of every frame.
  window_->SetMultiSamples(0);
  setRenderWindow(window_);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  // A sky-like gradient behind the water reads better on screen than the figures' white.
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.86, 0.89, 0.93);
  renderer_->SetBackground2(0.55, 0.66, 0.78);
  window_->AddRenderer(renderer_);

  caption_ = vtkSmartPointer<vtkCornerAnnotation>::New();
  caption_->GetTextProperty()->SetColor(style::kText[0], style::kText[1], style::kText[2]);
  caption_->GetTextProperty()->SetFontFamily(style::fontFamily());
  caption_->SetMinimumFontSize(10);
  caption_->SetMaximumFontSize(18);
  renderer_->AddViewProp(caption_);

  water_ = vtkSmartPointer<vtkPolyData>::New();
  waterActor_ = actorFor(water_);
  waterActor_->GetProperty()->SetColor(0.20, 0.45, 0.70);
  waterActor_->GetProperty()->SetOpacity(kInspectionWaterOpacity);
  waterActor_->GetProperty()->SetSpecular(0.3);
  waterActor_->PickableOff();
  renderer_->AddActor(waterActor_);

  grid_ = vtkSmartPointer<vtkPolyData>::New();
  gridActor_ = actorFor(grid_);
  // Opaque (a pre-blended light blue): translucent props switch VTK to its order-independent transparency
  // pass, which is costly on software OpenGL.
  gridActor_->GetProperty()->SetColor(0.52, 0.68, 0.85);
  gridActor_->GetProperty()->LightingOff();
  renderer_->AddActor(gridActor_);

  track_ = vtkSmartPointer<vtkPolyData>::New();
  trackActor_ = actorFor(track_);
  trackActor_->GetProperty()->SetColor(0.85, 0.33, 0.10);
  trackActor_->GetProperty()->SetLineWidth(3.0f);
  trackActor_->GetProperty()->LightingOff();
  renderer_->AddActor(trackActor_);

  renderTimer_ = new QTimer(this);
  renderTimer_->setSingleShot(true);
  renderTimer_->setInterval(66);
  connect(renderTimer_, &QTimer::timeout, this, [this] { renderNow(); });
  setAcceptDrops(true);
  setCaption(tr("No hull loaded: choose one in the Hull panel or drop a mesh file here"));
  updateWaterPlane();
  viewIsometric();
}

SceneView::~SceneView() = default;

vtkPolyData* SceneView::waterSurface() const {
  return water_;
}

vtkGenericOpenGLRenderWindow* SceneView::renderWindowHandle() const {
  return window_;
}

void SceneView::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls())
    event->acceptProposedAction();
}

void SceneView::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) {
    event->acceptProposedAction();
    emit fileDropped(urls.front().toLocalFile());
  }
}

void SceneView::setCaption(const QString& caption) {
  caption_->SetText(vtkCornerAnnotation::UpperLeft, caption.toUtf8().constData());
  scheduleRender();
}

void SceneView::setHull(const mesh::WettedSurface& wetted, const mesh::PanelMesh& closedHull, double length) {
  if (wettedActor_)
    renderer_->RemoveActor(wettedActor_);
  if (dryActor_)
    renderer_->RemoveActor(dryActor_);
  dryActor_ = nullptr;
  wettedSurface_ = std::make_unique<render::PanelMeshPolyData>(wetted.mesh);
  wettedActor_ = actorFor(wettedSurface_->polyData());
  auto* wettedProperty = wettedActor_->GetProperty();
  // Wetted panels: the style's hull colour with visible panel edges (the mesh is the subject of the view).
  wettedProperty->SetColor(0.72, 0.30, 0.25);
  wettedProperty->EdgeVisibilityOn();
  wettedProperty->SetEdgeColor(style::kPanelEdges[0], style::kPanelEdges[1], style::kPanelEdges[2]);
  wettedProperty->SetLineWidth(0.6f);
  renderer_->AddActor(wettedActor_);
  drySurface_.reset();
  if (!closedHull.empty()) {
    drySurface_ = std::make_unique<render::PanelMeshPolyData>(dryPanels(closedHull));
    dryActor_ = actorFor(drySurface_->polyData());
    dryActor_->GetProperty()->SetColor(style::kHullSurface[0], style::kHullSurface[1],
                                       style::kHullSurface[2]);
    renderer_->AddActor(dryActor_);
  }
  hullLength_ = length > 0.0 ? length : 1.0;
  if (length <= 0.0) {
    const auto bounds = wetted.mesh.bounds();
    hullLength_ = std::max(1e-3, bounds.second.x() - bounds.first.x());
  }
  hasHull_ = true;
  updateShipPose();
  updateWaterPlane();
  frameCamera();
  scheduleRender();
}

void SceneView::setResult(SharedManeuverResult result, bool final) {
  result_ = std::move(result);
  if (!final)
    replayIndex_.reset();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (result_) {
    const auto& series = result_->series;
    // A fine-step run has 10^5 samples; a few thousand points draw the same curve at a fraction of the cost
    // (software OpenGL draws wide lines segment by segment).
    const std::size_t samples = std::min(series.x.size(), series.y.size());
    const std::size_t stride = std::max<std::size_t>(1, (samples + kMaxTrackPoints - 1) / kMaxTrackPoints);
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < samples; i += stride)
      kept.push_back(i);
    if (samples > 0 && kept.back() != samples - 1)
      kept.push_back(samples - 1);
    const auto n = static_cast<vtkIdType>(kept.size());
    points->SetNumberOfPoints(n);
    const double lift = 0.01 * std::max(hullLength_, 1.0);  // just above the water plane
    for (vtkIdType i = 0; i < n; ++i) {
      const std::size_t sample = kept[static_cast<std::size_t>(i)];
      points->SetPoint(i, series.x[sample], series.y[sample], lift);
    }
    if (n >= 2) {
      lines->InsertNextCell(n);
      for (vtkIdType i = 0; i < n; ++i)
        lines->InsertCellPoint(i);
    }
  }
  track_->SetPoints(points);
  track_->SetLines(lines);
  track_->Modified();
  // Panel edges and see-through water help when inspecting the hull; seen from a trajectory's distance they
  // only cost frame time (translucency is the most expensive part of a software-rendered frame).
  const bool trackShown = result_ && result_->series.size() > 1;
  if (wettedActor_)
    wettedActor_->GetProperty()->SetEdgeVisibility(trackShown ? 0 : 1);
  waterActor_->GetProperty()->SetOpacity(trackShown ? 1.0 : kInspectionWaterOpacity);
  updateShipPose();
  // The water plane and camera follow the growing track only every so often (cheap anyway).
  updateWaterPlane();
  if (final || !cameraFramedForTrack_)
    frameCamera();
  // Partial results are drawn when the caller renders (MainWindow throttles them during a run).
  if (final)
    scheduleRender();
}

void SceneView::clearResult() {
  result_.reset();
  replayIndex_.reset();
  cameraFramedForTrack_ = false;
  setResult(nullptr, true);
}

void SceneView::setTimeIndex(std::size_t index) {
  replayIndex_ = index;
  updateShipPose();
  if (wave_ && result_ && index < result_->series.size())
    updateWaveElevation(result_->series.time[index]);
  scheduleRender();
}

void SceneView::setIncidentWave(std::optional<IncidentWaveView> wave) {
  wave_ = wave;
  updateWaterPlane();
  scheduleRender();
}

std::array<double, 3> SceneView::replayedPose() const {
  if (!result_ || result_->series.size() == 0)
    return {0.0, 0.0, 0.0};
  const auto& series = result_->series;
  const std::size_t i = std::min(replayIndex_.value_or(series.size() - 1), series.size() - 1);
  return {series.x[i], series.y[i], series.psi[i]};
}

void SceneView::updateShipPose() {
  const auto [x, y, psi] = replayedPose();
  for (vtkActor* actor : {wettedActor_.Get(), dryActor_.Get()}) {
    if (!actor)
      continue;
    actor->SetPosition(x, y, 0.0);
    actor->SetOrientation(0.0, 0.0, radiansToDegrees(psi));
  }
  if (followShip_)
    placeCameraOnShip();
}

void SceneView::viewShip(bool follow) {
  followShip_ = follow;
  placeCameraOnShip();
  scheduleRender();
}

void SceneView::placeCameraOnShip() {
  const auto [x, y, psi] = replayedPose();
  // From the starboard quarter (body frame: 1.1 L aft, 1.4 L to starboard, 0.75 L up), turned with the ship.
  const double length = std::max(hullLength_, 1e-3);
  const double aft = -1.1 * length, port = -1.4 * length;
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(x + 0.15 * length * std::cos(psi), y + 0.15 * length * std::sin(psi), 0.0);
  camera->SetPosition(x + aft * std::cos(psi) - port * std::sin(psi),
                      y + aft * std::sin(psi) + port * std::cos(psi), 0.75 * length);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer_->ResetCameraClippingRange();
}

void SceneView::updateWaterPlane() {
  // Extent: the track's bounds (or the hull) plus one ship length on every side.
  const double margin = std::max(hullLength_, 1.0);
  double xMin = -margin, xMax = margin, yMin = -0.6 * margin, yMax = 0.6 * margin;
  if (result_ && result_->series.size() > 0) {
    const auto& s = result_->series;
    xMin = std::min(xMin, *std::min_element(s.x.begin(), s.x.end()) - margin);
    xMax = std::max(xMax, *std::max_element(s.x.begin(), s.x.end()) + margin);
    yMin = std::min(yMin, *std::min_element(s.y.begin(), s.y.end()) - margin);
    yMax = std::max(yMax, *std::max_element(s.y.begin(), s.y.end()) + margin);
  }
  const int resolution = wave_ ? kWaterResolution : 1;
  waterX_.resize(static_cast<std::size_t>(resolution + 1));
  waterY_.resize(static_cast<std::size_t>(resolution + 1));
  for (int i = 0; i <= resolution; ++i) {
    waterX_[static_cast<std::size_t>(i)] = xMin + (xMax - xMin) * i / resolution;
    waterY_[static_cast<std::size_t>(i)] = yMin + (yMax - yMin) * i / resolution;
  }
  // Point i + (resolution + 1) j at (waterX_[i], waterY_[j]): render::WaveFieldGrid's node order.
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetNumberOfPoints(static_cast<vtkIdType>((resolution + 1) * (resolution + 1)));
  for (int j = 0; j <= resolution; ++j)
    for (int i = 0; i <= resolution; ++i)
      points->SetPoint(j * (resolution + 1) + i, waterX_[static_cast<std::size_t>(i)],
                       waterY_[static_cast<std::size_t>(j)], 0.0);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j < resolution; ++j)
    for (int i = 0; i < resolution; ++i) {
      const vtkIdType a = j * (resolution + 1) + i;
      const vtkIdType quad[4] = {a, a + 1, a + resolution + 2, a + resolution + 1};
      polys->InsertNextCell(4, quad);
    }
  water_->SetPoints(points);
  water_->SetPolys(polys);
  water_->Modified();

  // A metric grid on the water (earth frame) gives the scale: lines at "nice" spacing, ~8 per side.
  const auto xTicks = niceTicks(xMin, xMax, 8);
  const double spacing = xTicks.size() > 1 ? xTicks[1] - xTicks[0] : 0.0;
  auto gridPoints = vtkSmartPointer<vtkPoints>::New();
  auto gridLines = vtkSmartPointer<vtkCellArray>::New();
  const double lift = wave_ ? wave_->amplitude * 1.05 : 0.002 * margin;
  auto addLine = [&](double x0, double y0, double x1, double y1) {
    const vtkIdType a = gridPoints->InsertNextPoint(x0, y0, lift);
    const vtkIdType b = gridPoints->InsertNextPoint(x1, y1, lift);
    const vtkIdType ids[2] = {a, b};
    gridLines->InsertNextCell(2, ids);
  };
  if (spacing > 0.0) {
    for (double x : xTicks)
      addLine(x, yMin, x, yMax);
    for (double y = std::ceil(yMin / spacing) * spacing; y <= yMax; y += spacing)
      addLine(xMin, y, xMax, y);
  }
  grid_->SetPoints(gridPoints);
  grid_->SetLines(gridLines);
  grid_->Modified();
  gridSpacing_ = spacing;
  QString lowerLeft = spacing > 0.0 ? QStringLiteral("grid %1 m (earth frame)").arg(spacing) : QString();
  if (drawsDisturbance())
    lowerLeft += QStringLiteral("\nwave: incident + disturbance (direct coupling)");
  caption_->SetText(vtkCornerAnnotation::LowerLeft, lowerLeft.toUtf8().constData());
  double time = 0.0;
  if (result_ && result_->series.size() > 0)
    time = result_->series
               .time[std::min(replayIndex_.value_or(result_->series.size() - 1), result_->series.size() - 1)];
  if (wave_)
    updateWaveElevation(time);
}

bool SceneView::drawsDisturbance() const {
  return wave_ && result_ && !result_->disturbance.empty();
}

void SceneView::updateWaveElevation(double time) {
  if (!wave_)
    return;
  vtkPoints* points = water_->GetPoints();
  if (!points || static_cast<std::size_t>(points->GetNumberOfPoints()) != waterX_.size() * waterY_.size())
    return;
  render::WaveFieldGrid grid;
  grid.x = waterX_;
  grid.y = waterY_;
  // Earth-frame incident elevation (conventions.hpp): a cos(omega t - k (X cos chi0 + Y sin chi0)); with the
  // direct coupling's snapshots, plus the disturbance at this instant (interpolated between the snapshots)
  // on the wave problem's grid placed at the ship's drawn pose: the CLI's wavefield.png and --frames sum.
  render::IncidentWave incident{wave_->amplitude, wave_->wavenumber, wave_->omega, wave_->direction};
  std::vector<double> elevation;
  if (drawsDisturbance()) {
    const render::DisturbanceHistory& history = result_->disturbance;
    try {
      const Eigen::VectorXd disturbance = render::disturbanceAt(history, time);
      const auto [x, y, psi] = replayedPose();
      // The run's wave goes with its disturbance (the Waves dock may have been edited since).
      elevation =
          render::waveFieldElevation(history.wave.value_or(incident), grid, 0.0, 0.0, time,
                                     history.sampler.get(), &disturbance, render::ShipPose{x, y, psi});
    } catch (const std::exception& error) {
      qWarning("disturbance not drawn: %s", error.what());
      elevation.clear();
    }
  }
  if (elevation.size() != grid.x.size() * grid.y.size())
    elevation = render::incidentElevation(incident, grid.x, grid.y, time);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    p[2] = elevation[static_cast<std::size_t>(i)];
    points->SetPoint(i, p);
  }
  points->Modified();
}

void SceneView::frameCamera() {
  if (followShip_) {
    placeCameraOnShip();
    return;
  }
  renderer_->ResetCamera();
  vtkCamera* camera = renderer_->GetActiveCamera();
  const bool track = result_ && result_->series.size() > 1;
  if (track) {
    // Look down on the track at 50 deg, approach course pointing up the screen.
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, -1, 1.2);
    camera->SetViewUp(0, 0, 1);
    renderer_->ResetCamera(track_->GetBounds());
    camera->Zoom(1.25);
    cameraFramedForTrack_ = true;
  } else if (hasHull_) {
    viewIsometric();
    return;
  }
  renderer_->ResetCameraClippingRange();
}

void SceneView::viewIsometric() {
  followShip_ = false;
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(1.0, -1.3, 0.8);
  camera->SetViewUp(0, 0, 1);
  if (wettedActor_) {
    double bounds[6];
    wettedActor_->GetBounds(bounds);
    if (dryActor_) {
      double dry[6];
      dryActor_->GetBounds(dry);
      for (int i = 0; i < 6; i += 2) {
        bounds[i] = std::min(bounds[i], dry[i]);
        bounds[i + 1] = std::max(bounds[i + 1], dry[i + 1]);
      }
    }
    renderer_->ResetCamera(bounds);
    camera->Zoom(1.3);
  } else {
    renderer_->ResetCamera();
  }
  renderer_->ResetCameraClippingRange();
  scheduleRender();
}

void SceneView::viewTop() {
  followShip_ = false;
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 1);
  camera->SetViewUp(1, 0, 0);
  renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
  scheduleRender();
}

void SceneView::viewSide() {
  followShip_ = false;
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -1, 0);
  camera->SetViewUp(0, 0, 1);
  renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
  scheduleRender();
}

void SceneView::scheduleRender() {
  if (!renderTimer_->isActive())
    renderTimer_->start();
}

void SceneView::renderNow() {
  renderTimer_->stop();
  QElapsedTimer clock;
  clock.start();
  window_->Render();
  qCDebug(guiTiming, "3D render: %lld ms (%d x %d)", clock.elapsed(), width(), height());
}

}  // namespace helmwave::gui
