#pragma once
/// @file wave_field_scene.hpp
/// @brief The free-surface wave field as a 3D scene: a structured elevation grid (plain arrays) drawn as a
/// warped surface colour-mapped by elevation with a scalar bar, with the hull in place. The grid topology
/// is built once; a replay overwrites the elevations (setElevation) and the ship pose per frame.

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/panel_mesh.hpp"
#include "ui/render/disturbance_history.hpp"
#include "ui/render/offscreen_window.hpp"
#include "ui/render/panel_mesh_polydata.hpp"
#include "ui/render/style.hpp"

class vtkPolyData;
class vtkPolyDataMapper;
class vtkTextActor;

namespace helmwave::render {

/// A free-surface elevation on a rectangular grid, in the horizontal plane of the frame the ship pose is
/// given in (earth frame for a maneuver replay, body frame for a seakeeping snapshot).
struct WaveFieldGrid {
  std::vector<double> x;          ///< nx >= 2 node abscissae [m], ascending
  std::vector<double> y;          ///< ny >= 2 node ordinates [m], ascending
  std::vector<double> elevation;  ///< nx * ny elevations zeta [m], up positive, index i + nx * j
};

/// What a wave-field scene shows.
struct WaveFieldSceneOptions {
  /// Colour range [m]; nullopt = symmetric about 0 from the first elevations. Fix it for replays and tests.
  std::optional<std::pair<double, double>> elevationRange;
  /// Vertical scale of the warped surface (1 = true scale) [-].
  double verticalExaggeration = 1.0;
  /// The hull drawn in place (body frame [m], e.g. the closed hull), moved by pose; nullopt = no hull.
  std::optional<mesh::PanelMesh> hull;
  ShipPose pose;
  /// Title in the top-left corner (empty = none).
  std::string title;
};

/// Throws InputError naming the inconsistency: fewer than 2 nodes per direction, coordinates not ascending
/// or not finite, elevation count not nx * ny.
void validateWaveFieldGrid(const WaveFieldGrid& grid);

/// The wave-field scene.
class WaveFieldScene {
 public:
  WaveFieldScene(const WaveFieldGrid& grid, const WaveFieldSceneOptions& options, int figureHeight);
  ~WaveFieldScene();
  WaveFieldScene(const WaveFieldScene&) = delete;
  WaveFieldScene& operator=(const WaveFieldScene&) = delete;

  /// Adds the surface and scalar-bar renderers to window.
  void addTo(vtkRenderWindow* window);
  /// Overwrites the elevations (nx * ny [m]) in place. Throws InputError when the count differs.
  void setElevation(const std::vector<double>& elevation);
  /// Moves the hull.
  void setShipPose(const ShipPose& pose);
  /// Replaces the title (e.g. the time of a frame of a sequence).
  void setTitle(const std::string& title);
  /// Frames the camera (from the starboard quarter, above) for a surface viewport of aspect width/height.
  void frameCamera(double viewportAspect);
  /// Same, for the surface viewport of a window of this size (above the scalar-bar strip).
  void frameCamera(const ImageSize& size);
  vtkRenderer* sceneRenderer() const { return sceneRenderer_; }

 private:
  std::size_t nx_;
  std::size_t ny_;
  int figureHeight_ = 0;
  WaveFieldSceneOptions options_;
  vtkSmartPointer<vtkPolyData> surface_;
  vtkSmartPointer<vtkRenderer> sceneRenderer_;
  vtkSmartPointer<vtkRenderer> barRenderer_;
  vtkSmartPointer<vtkActor> surfaceActor_;
  std::unique_ptr<PanelMeshPolyData> hull_;
  vtkSmartPointer<vtkActor> hullActor_;
  vtkSmartPointer<vtkTextActor> titleActor_;
  style::ScalarBarActors scalarBar_;
};

/// Renders the scene offscreen into an image of the given size.
vtkSmartPointer<vtkImageData> renderWaveFieldImage(const WaveFieldGrid& grid,
                                                   const WaveFieldSceneOptions& options,
                                                   const ImageSize& size,
                                                   const OffscreenWindowOptions& window = {});

/// renderWaveFieldImage written to a PNG file atomically (e.g. DIR/wavefield.png of `maneuver --figures`).
/// Throws FileError naming path when it cannot be written.
void writeWaveFieldPng(const WaveFieldGrid& grid, const WaveFieldSceneOptions& options, const ImageSize& size,
                       const std::filesystem::path& path, const OffscreenWindowOptions& window = {});

}  // namespace helmwave::render
