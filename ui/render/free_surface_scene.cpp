#include "ui/render/free_surface_scene.hpp"

#include <vtkRenderer.h>

#include <algorithm>

#include "ui/render/camera_framing.hpp"
#include "ui/render/image_io.hpp"
#include "ui/render/style.hpp"

namespace helmwave::render {
namespace {

/// Free margin around the framed region, as a fraction of its extent.
constexpr double kRegionMargin = 0.02;

HullSceneOptions gridSceneOptions(const FreeSurfaceSceneOptions& options) {
  HullSceneOptions scene;
  scene.view = HullView::Top;
  scene.field = options.field;
  scene.waterlines = options.waterlines;
  scene.title = options.title;
  scene.showOrientationMarker = false;
  scene.showPanelEdges = false;
  return scene;
}

/// Width over height of renderer's viewport in window [-].
double viewportAspect(vtkRenderWindow* window, vtkRenderer* renderer) {
  const int* size = window->GetSize();
  const double* viewport = renderer->GetViewport();
  const double width = size[0] * (viewport[2] - viewport[0]);
  const double height = size[1] * (viewport[3] - viewport[1]);
  return height > 0.0 ? width / height : 1.0;
}

}  // namespace

FreeSurfaceScene::FreeSurfaceScene(const mesh::PanelMesh& freeSurface, const FreeSurfaceSceneOptions& options,
                                   int figureHeight)
    : surface_(std::make_unique<HullScene>(freeSurface, gridSceneOptions(options), figureHeight)),
      options_(options) {
  if (options_.hull && !options_.hull->empty()) {
    hull_ = std::make_unique<PanelMeshPolyData>(*options_.hull);
    hullActor_ = makeNeutralHullActor(*hull_);
    surface_->hullRenderer()->AddActor(hullActor_);
  }
}

FreeSurfaceScene::~FreeSurfaceScene() = default;

void FreeSurfaceScene::addTo(vtkRenderWindow* window) {
  surface_->addTo(window);
  frameCamera(viewportAspect(window, surface_->hullRenderer()));
}

void FreeSurfaceScene::setField(const PanelField& field) {
  surface_->setField(field);
  options_.field = field;
}

void FreeSurfaceScene::frameCamera(double aspect) {
  surface_->setView(HullView::Top, aspect);  // the caption, and the whole grid framed
  if (!options_.region) {
    return;
  }
  // The region's corners, at the calm water plane and at the keel, so that the clipping range keeps the hull.
  const double keel = options_.hull && !options_.hull->empty() ? options_.hull->bounds().first.z() : 0.0;
  const PlanRegion& region = *options_.region;
  Eigen::MatrixX3d corners(8, 3);
  int row = 0;
  for (const double z : {0.0, std::min(keel, -1e-3 * (region.xMaximum - region.xMinimum))}) {
    for (const double x : {region.xMinimum, region.xMaximum}) {
      for (const double y : {region.yMinimum, region.yMaximum}) {
        corners.row(row++) << x, y, z;
      }
    }
  }
  frameParallelCamera(surface_->hullRenderer()->GetActiveCamera(), corners, -Eigen::Vector3d::UnitZ(),
                      Eigen::Vector3d::UnitY(), aspect, kRegionMargin);
}

vtkSmartPointer<vtkImageData> renderFreeSurfaceImage(const mesh::PanelMesh& freeSurface,
                                                     const FreeSurfaceSceneOptions& options,
                                                     const ImageSize& size,
                                                     const OffscreenWindowOptions& window) {
  validateImageSize(size);
  vtkSmartPointer<vtkRenderWindow> renderWindow = createOffscreenRenderWindow(size, window);
  FreeSurfaceScene scene(freeSurface, options, size.height);
  scene.addTo(renderWindow);
  return captureImage(renderWindow);
}

void writeFreeSurfacePng(const mesh::PanelMesh& freeSurface, const FreeSurfaceSceneOptions& options,
                         const ImageSize& size, const std::filesystem::path& path,
                         const OffscreenWindowOptions& window) {
  writePng(renderFreeSurfaceImage(freeSurface, options, size, window), path);
}

}  // namespace helmwave::render
