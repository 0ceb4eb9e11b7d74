// Free-surface scene regression test: a grid of 10 m panels with a hole around the Wigley test hull (as the
// seakeeping O-grid leaves the waterplane open), coloured by the analytic field cos(2 pi x / 40 m) with the
// range fixed to [-1, 1], framed on a region behind and beside the hull; compared with the committed
// baseline by kImageTolerance (docs/rendering.md). Also: the seakeeping figures are written, and a field of
// the wrong size is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/common/errors.hpp"
#include "tests/render/render_test_support.hpp"
#include "ui/render/free_surface_scene.hpp"
#include "ui/render/seakeeping_figures.hpp"

using namespace helmwave;
using namespace helmwave::render;

namespace {

/// Quads of 10 m on x in [-250, 150], y in [-120, 120], normals down (-z, into the fluid), without those
/// within the hull's footprint |x| < 50, |y| < 10.
mesh::PanelMesh perforatedGrid() {
  const int nx = 40;
  const int ny = 24;
  mesh::VertexMatrix vertices((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      vertices.row(j * (nx + 1) + i) << -250.0 + 10.0 * i, -120.0 + 10.0 * j, 0.0;
    }
  }
  std::vector<mesh::Panel> panels;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = -245.0 + 10.0 * i;
      const double y = -115.0 + 10.0 * j;
      if (std::abs(x) < 50.0 && std::abs(y) < 10.0) {
        continue;
      }
      const int a = j * (nx + 1) + i;
      // Clockwise seen from above: the normal points down.
      panels.push_back(mesh::Panel::quad(a, a + nx + 1, a + nx + 2, a + 1));
    }
  }
  return mesh::PanelMesh(vertices, panels);
}

Eigen::VectorXd cosineOfX(const mesh::PanelMesh& grid) {
  const double pi = 3.14159265358979;
  return (2.0 * pi / 40.0 * grid.centroids().col(0).array()).cos().matrix();
}

}  // namespace

TEST(FreeSurfaceScene, CosineFieldAroundHullMatchesBaseline) {
  const mesh::PanelMesh grid = perforatedGrid();
  ASSERT_LT(grid.normals()(0, 2), 0.0);
  FreeSurfaceSceneOptions options;
  options.field = {"elevation", "Wave elevation zeta [m]", style::ColorMap::Diverging, cosineOfX(grid),
                   std::make_pair(-1.0, 1.0)};
  options.hull = test_support::wigleyTestHull();
  options.region = PlanRegion{-200.0, 100.0, -80.0, 80.0};
  options.title = "free surface";
  const auto image = renderFreeSurfaceImage(grid, options, {400, 300});
  test_support::expectMatchesBaseline(image, "free_surface_cosine");
}

TEST(FreeSurfaceScene, FieldOfTheWrongSizeIsRefused) {
  const mesh::PanelMesh grid = perforatedGrid();
  FreeSurfaceSceneOptions options;
  options.field = {"elevation", "Wave elevation zeta [m]", style::ColorMap::Diverging,
                   Eigen::VectorXd::Zero(grid.panelCount() - 1), std::nullopt};
  EXPECT_THROW(renderFreeSurfaceImage(grid, options, {200, 150}), InputError);
}

TEST(SeakeepingFigures, WritesTheFourFiguresAndChecksTheFieldSizes) {
  SeakeepingFigureData data;
  data.hull = test_support::wigleyTestHull();
  data.viewScale = 100.0;
  data.waveAmplitude = 1.0;
  data.freeSurface = perforatedGrid();
  data.elevation = cosineOfX(data.freeSurface);
  data.elevationAmplitude = data.elevation.cwiseAbs();
  data.pressureAmplitude = -data.hull.centroids().col(2);
  data.caption = "synthetic";
  DataSeries heave{"heave", {0.0, 1.0, 2.0, 3.0}, {0.0, 0.5, 0.0, -0.5}, SeriesStyle::Lines};
  data.timeHistories.push_back({"translation [m]", {heave}});
  SeakeepingFigureOptions sizes{320, 240, 320, 240};
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "seakeeping_figures";
  std::filesystem::remove_all(directory);
  writeSeakeepingFigures(data, directory, sizes);
  for (const char* name :
       {"wave_elevation.png", "wave_amplitude.png", "hull_pressure_amplitude.png", "motions.png"}) {
    EXPECT_TRUE(std::filesystem::exists(directory / name)) << name;
  }
  data.pressureAmplitude.resize(3);
  EXPECT_THROW(writeSeakeepingFigures(data, directory, sizes), InputError);
}
