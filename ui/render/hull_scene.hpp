#pragma once
/// @file hull_scene.hpp
/// @brief The hull panel mesh as a 3D scene: panels with visible edges, coloured by an optional per-panel
/// field with a scalar bar, the calm waterline, an orientation marker, and a camera framed automatically for
/// any hull size in four standard views. Used by `helmwave-cli render` and by the GUI's 3D view.

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/panel_mesh.hpp"
#include "ui/render/offscreen_window.hpp"
#include "ui/render/panel_fields.hpp"
#include "ui/render/panel_mesh_polydata.hpp"
#include "ui/render/style.hpp"

class vtkLookupTable;
class vtkPolyDataMapper;
class vtkScalarBarActor;
class vtkTextActor;
class vtkAxesActor;

namespace helmwave::render {

/// Standard views of a hull in its body frame (x forward, y to port, z up). All use a parallel (orthographic)
/// projection, as naval-architecture drawings do.
enum class HullView {
  Iso,   ///< from ahead, starboard and above (below for a wetted surface, which is open at the top)
  Side,  ///< profile from starboard, bow to the right
  Top,   ///< plan from above, bow to the right, port up
  Bow    ///< body view from ahead, port on the right
};

/// "iso", "side", "top" or "bow"; throws InputError naming the text otherwise.
HullView parseHullView(const std::string& text);
/// The name of view ("iso"...).
std::string hullViewName(HullView view);

/// What a hull scene shows.
struct HullSceneOptions {
  HullView view = HullView::Iso;
  /// Per-panel colouring with scalar bar; nullopt = one neutral colour.
  std::optional<PanelField> field;
  /// Waterline polylines to draw (closed, each N by 3 [m], body frame), e.g. WettedSurface::waterlines.
  std::vector<mesh::VertexMatrix> waterlines;
  /// Polylines marked in a warning colour, thick (e.g. the holes and gaps of a defective mesh file), each
  /// N by 3 [m], body frame, open.
  std::vector<mesh::VertexMatrix> markedLines;
  /// Title drawn in the top-left corner (empty = none).
  std::string title;
  /// Small x/y/z axes in the lower-left corner showing the body-frame orientation (iso view; the other
  /// views name their direction in a caption).
  bool showOrientationMarker = true;
  /// Panel edges drawn (off for dense grids such as the free surface, whose edges would hide the colours).
  bool showPanelEdges = true;
};

/// A hull mesh scene. Build it once; change the field values (setField) or the view without rebuilding.
class HullScene {
 public:
  /// mesh: the panels to draw [m], body frame. figureHeight [px] sizes fonts and lines (style.hpp).
  HullScene(const mesh::PanelMesh& mesh, const HullSceneOptions& options, int figureHeight);
  ~HullScene();
  HullScene(const HullScene&) = delete;
  HullScene& operator=(const HullScene&) = delete;

  /// Adds the scene's renderers (hull, scalar bar, orientation marker viewports) to window.
  void addTo(vtkRenderWindow* window);

  /// Shows field (#P values) with its colour map and range, updating the values in place.
  void setField(const PanelField& field);
  /// Back to one neutral colour.
  void clearField();
  /// Changes the view and re-frames the camera for the hull viewport's aspect ratio (width / height of the
  /// window it is shown in [px]).
  void setView(HullView view, double viewportAspect);

  /// The renderer holding the hull (its camera is the one framed by setView).
  vtkRenderer* hullRenderer() const { return hullRenderer_; }
  /// The mesh adapter (to update values or vertex positions per frame).
  PanelMeshPolyData& surface() { return *surface_; }

 private:
  void updateViewports();

  std::unique_ptr<PanelMeshPolyData> surface_;
  HullSceneOptions options_;
  int figureHeight_;
  bool wettedOnly_;
  vtkSmartPointer<vtkRenderer> hullRenderer_;
  vtkSmartPointer<vtkRenderer> barRenderer_;
  vtkSmartPointer<vtkRenderer> markerRenderer_;
  vtkSmartPointer<vtkPolyDataMapper> surfaceMapper_;
  vtkSmartPointer<vtkActor> surfaceActor_;
  style::ScalarBarActors scalarBar_;
  vtkSmartPointer<vtkTextActor> titleActor_;
  vtkSmartPointer<vtkTextActor> viewCaption_;
  vtkSmartPointer<vtkAxesActor> axesMarker_;
  std::vector<vtkSmartPointer<vtkActor>> waterlineActors_;
};

/// Renders the hull scene offscreen into an image of the given size (camera framed for that size).
vtkSmartPointer<vtkImageData> renderHullImage(const mesh::PanelMesh& mesh, const HullSceneOptions& options,
                                              const ImageSize& size,
                                              const OffscreenWindowOptions& window = {});

/// renderHullImage written to a PNG file (atomically). Throws FileError naming path when it cannot be
/// written.
void writeHullPng(const mesh::PanelMesh& mesh, const HullSceneOptions& options, const ImageSize& size,
                  const std::filesystem::path& path, const OffscreenWindowOptions& window = {});

}  // namespace helmwave::render
