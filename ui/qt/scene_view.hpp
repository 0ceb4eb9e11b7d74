#pragma once
/// @file scene_view.hpp
/// @brief The 3D view: a QVTKOpenGLNativeWidget showing the hull panel mesh at its pose on the earth-fixed
/// trajectory, the calm water plane (or the incident wave field), and the track. Every VTK call happens here,
/// on the GUI thread. Geometry (vtkPolyData topology) is built once per hull / per result; replay only moves
/// the hull actor and, in waves, updates the elevation scalars.

#include <QVTKOpenGLNativeWidget.h>
#include <vtkSmartPointer.h>
#include <QLoggingCategory>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/mesh/panel_mesh.hpp"
#include "ui/qt/simulation_worker.hpp"

class QTimer;
class vtkActor;
class vtkCornerAnnotation;
class vtkGenericOpenGLRenderWindow;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;

/// Timing of GUI-thread work (renders, result updates): QT_LOGGING_RULES="helmwave.gui.timing.debug=true".
Q_DECLARE_LOGGING_CATEGORY(guiTiming)

namespace helmwave::render {
class PanelMeshPolyData;
}

namespace helmwave::gui {

/// A regular incident wave to draw (earth frame): zeta = a cos(omega t - k (X cos chi0 + Y sin chi0)).
struct IncidentWaveView {
  double amplitude = 0.0;   ///< [m]
  double wavenumber = 0.0;  ///< k [rad/m]
  double omega = 0.0;       ///< [rad/s]
  double direction = 0.0;   ///< chi0 [rad]
};

class SceneView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Shows a hull: wetted panels (with edges), the dry part of the closed hull translucent, body frame [m].
  void setHull(const mesh::WettedSurface& wetted, const mesh::PanelMesh& closedHull, double length);
  /// Shows (or grows) the trajectory of result; the hull is placed at the last sample unless a replay
  /// position was set with setTimeIndex.
  void setResult(SharedManeuverResult result, bool final);
  /// Places the hull at sample index of the current result (timeline replay).
  void setTimeIndex(std::size_t index);
  /// Draws the incident wave field (nullopt = calm water plane).
  void setIncidentWave(std::optional<IncidentWaveView> wave);
  void clearResult();
  /// Camera presets (each ends following the ship).
  void viewIsometric();
  void viewTop();
  void viewSide();
  /// Camera on the ship: looks at the replayed (or last) pose from the starboard quarter, about two ship
  /// lengths away, so that the wave field around the hull is seen at a scale where a wave is visible. With
  /// follow on, the camera moves with the ship during replay until another preset is chosen.
  void viewShip(bool follow = true);
  bool followsShip() const { return followShip_; }
  /// The water surface as drawn (earth frame [m]; in waves the point z are the elevations at the replayed
  /// time: the incident wave, plus the disturbance when the result carries direct-coupling snapshots). For
  /// tests.
  vtkPolyData* waterSurface() const;
  /// Renders now (used before screenshots); otherwise renders are coalesced to at most ~15 per second.
  void renderNow();
  /// The render window (for PNG export through ui/render's captureImage).
  vtkGenericOpenGLRenderWindow* renderWindowHandle() const;
  /// Short caption in the view's corner (what is shown).
  void setCaption(const QString& caption);

 signals:
  /// A file was dropped on the view (mesh import by drag and drop).
  void fileDropped(QString path);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void scheduleRender();
  void updateWaterPlane();
  /// Earth position x, y [m] and heading psi [rad] of the replayed sample (the last one when not replaying;
  /// zeros without a result).
  std::array<double, 3> replayedPose() const;
  void updateShipPose();
  /// The water's elevations at time [s]: the incident wave, plus the direct coupling's disturbance when the
  /// result carries snapshots (drawsDisturbance).
  void updateWaveElevation(double time);
  bool drawsDisturbance() const;
  void frameCamera();
  /// Puts the camera on the ship at its current pose (viewShip).
  void placeCameraOnShip();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  // Hull geometry through ui/render's panel-mesh adapter (topology built once per hull).
  std::unique_ptr<render::PanelMeshPolyData> wettedSurface_;
  std::unique_ptr<render::PanelMeshPolyData> drySurface_;
  vtkSmartPointer<vtkActor> wettedActor_;
  vtkSmartPointer<vtkActor> dryActor_;
  vtkSmartPointer<vtkActor> trackActor_;
  vtkSmartPointer<vtkPolyData> track_;
  vtkSmartPointer<vtkActor> waterActor_;
  vtkSmartPointer<vtkPolyData> water_;
  vtkSmartPointer<vtkActor> gridActor_;
  vtkSmartPointer<vtkPolyData> grid_;
  vtkSmartPointer<vtkCornerAnnotation> caption_;
  QTimer* renderTimer_ = nullptr;
  SharedManeuverResult result_;
  std::optional<std::size_t> replayIndex_;
  std::optional<IncidentWaveView> wave_;
  /// Node abscissae and ordinates of the water surface (earth frame [m]).
  std::vector<double> waterX_;
  std::vector<double> waterY_;
  double hullLength_ = 0.0;
  double gridSpacing_ = 0.0;
  bool hasHull_ = false;
  bool cameraFramedForTrack_ = false;
  bool followShip_ = false;
};

}  // namespace helmwave::gui
