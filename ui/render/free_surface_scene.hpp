#pragma once
/// @file free_surface_scene.hpp
/// @brief A per-panel field on the seakeeping free-surface grid (the O-grid around the waterline, a
/// PanelMesh on z = 0) in plan view, with the wetted hull in place, framed on a region around the hull:
/// the wave pattern of a seakeeping run (instantaneous elevation, first-harmonic amplitude). The grid is
/// drawn by a HullScene (colours, scalar bar, title, view caption) without panel edges; this adds the hull
/// and the framing.

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/panel_mesh.hpp"
#include "ui/render/hull_scene.hpp"
#include "ui/render/offscreen_window.hpp"
#include "ui/render/panel_fields.hpp"

namespace helmwave::render {

/// A rectangle of the horizontal body-frame plane [m] (x forward, y to port).
struct PlanRegion {
  double xMinimum = -1.0;
  double xMaximum = 1.0;
  double yMinimum = -1.0;
  double yMaximum = 1.0;
};

/// What a free-surface scene shows.
struct FreeSurfaceSceneOptions {
  /// One value per free-surface panel, with its label and colour map.
  PanelField field;
  /// The wetted hull drawn in place in one neutral colour [m], body frame; nullopt = none.
  std::optional<mesh::PanelMesh> hull;
  /// Waterline loops drawn on top (each N by 3 [m]).
  std::vector<mesh::VertexMatrix> waterlines;
  /// Region framed by the camera; nullopt = the whole grid.
  std::optional<PlanRegion> region;
  /// Title in the top-left corner (empty = none).
  std::string title;
};

/// The scene: plan from above, bow to the right, port up, parallel projection.
class FreeSurfaceScene {
 public:
  /// freeSurface: the grid panels [m] (z = 0); options.field must have one value per panel (InputError).
  FreeSurfaceScene(const mesh::PanelMesh& freeSurface, const FreeSurfaceSceneOptions& options,
                   int figureHeight);
  ~FreeSurfaceScene();
  FreeSurfaceScene(const FreeSurfaceScene&) = delete;
  FreeSurfaceScene& operator=(const FreeSurfaceScene&) = delete;

  /// Adds the renderers to window and frames the camera for its size.
  void addTo(vtkRenderWindow* window);
  /// New values of the field (e.g. the next instant), keeping the colour range when field.range is set.
  void setField(const PanelField& field);
  /// Frames the region (or the grid) for a surface viewport of aspect width / height.
  void frameCamera(double viewportAspect);
  vtkRenderer* renderer() const { return surface_->hullRenderer(); }

 private:
  std::unique_ptr<HullScene> surface_;
  FreeSurfaceSceneOptions options_;
  std::unique_ptr<PanelMeshPolyData> hull_;
  vtkSmartPointer<vtkActor> hullActor_;
};

/// Renders the scene offscreen into an image of the given size.
vtkSmartPointer<vtkImageData> renderFreeSurfaceImage(const mesh::PanelMesh& freeSurface,
                                                     const FreeSurfaceSceneOptions& options,
                                                     const ImageSize& size,
                                                     const OffscreenWindowOptions& window = {});

/// renderFreeSurfaceImage written to a PNG file atomically. Throws FileError naming path when it cannot be
/// written.
void writeFreeSurfacePng(const mesh::PanelMesh& freeSurface, const FreeSurfaceSceneOptions& options,
                         const ImageSize& size, const std::filesystem::path& path,
                         const OffscreenWindowOptions& window = {});

}  // namespace helmwave::render
