#include "ui/render/seakeeping_figures.hpp"

#include <vtkRect.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/common/errors.hpp"
#include "ui/render/chart_figure.hpp"
#include "ui/render/free_surface_scene.hpp"
#include "ui/render/hull_scene.hpp"
#include "ui/render/image_io.hpp"
#include "ui/render/panel_fields.hpp"
#include "ui/render/style.hpp"

namespace helmwave::render {
namespace {

void requirePerPanel(const Eigen::VectorXd& values, const mesh::PanelMesh& mesh, const std::string& what) {
  if (values.size() != mesh.panelCount()) {
    throw InputError("seakeeping figures: " + what + " has " + std::to_string(values.size()) +
                     " values for " + std::to_string(mesh.panelCount()) + " panels");
  }
}

/// The plan region around the hull: 0.75 viewScale ahead and to the sides, 1.25 behind (where a ship at
/// speed leaves its waves), within the free-surface grid.
PlanRegion regionAroundHull(const SeakeepingFigureData& data) {
  const auto [hullMinimum, hullMaximum] = data.hull.bounds();
  const auto [gridMinimum, gridMaximum] = data.freeSurface.bounds();
  const double scale = data.viewScale;
  PlanRegion region;
  region.xMinimum = std::max(gridMinimum.x(), hullMinimum.x() - 1.25 * scale);
  region.xMaximum = std::min(gridMaximum.x(), hullMaximum.x() + 0.75 * scale);
  region.yMinimum = std::max(gridMinimum.y(), hullMinimum.y() - 0.75 * scale);
  region.yMaximum = std::min(gridMaximum.y(), hullMaximum.y() + 0.75 * scale);
  return region;
}

/// (0, the 98th percentile of values): a few panels at sharp edges (a bulb's forefoot, a transom corner) can
/// carry amplitudes ten times the rest at forward speed; colours saturate above the range instead of
/// leaving the whole picture in one shade.
std::pair<double, double> robustAmplitudeRange(const Eigen::VectorXd& values) {
  std::vector<double> sorted(values.data(), values.data() + values.size());
  std::sort(sorted.begin(), sorted.end());
  const double upper = sorted.empty() ? 1.0 : sorted[static_cast<std::size_t>(0.98 * (sorted.size() - 1))];
  return {0.0, upper > 0.0 ? upper : 1.0};
}

std::string titled(const std::string& title, const std::string& caption) {
  return caption.empty() ? title : title + "\n" + caption;
}

void writePlanFigure(const SeakeepingFigureData& data, PanelField field, const std::string& title,
                     const ImageSize& size, const std::filesystem::path& path) {
  FreeSurfaceSceneOptions scene;
  scene.field = std::move(field);
  scene.hull = data.hull;
  scene.waterlines = data.waterlines;
  scene.region = regionAroundHull(data);
  scene.title = titled(title, data.caption);
  writeFreeSurfacePng(data.freeSurface, scene, size, path);
}

void writeTimeHistoryFigure(const SeakeepingFigureData& data, const ImageSize& size,
                            const std::filesystem::path& path) {
  if (data.timeHistories.empty()) {
    throw InputError("seakeeping figures: no time history to plot");
  }
  ChartFigure figure(size);
  const float panelHeight = static_cast<float>(size.height) / static_cast<float>(data.timeHistories.size());
  for (std::size_t index = 0; index < data.timeHistories.size(); ++index) {
    const TimeHistoryPanel& panel = data.timeHistories[index];
    DataChartOptions chart;
    chart.yTitle = panel.yTitle;
    chart.xTitle = style::quantityLabel("Time", "t", "s");
    if (index == 0) {
      chart.title = titled("Time histories", data.caption);
    }
    const float bottom = static_cast<float>(size.height) - panelHeight * static_cast<float>(index + 1);
    addDataChart(figure.scene(), panel.series, chart,
                 vtkRectf(0.0F, bottom, static_cast<float>(size.width), panelHeight), size.height);
  }
  figure.writePng(path);
}

}  // namespace

void writeSeakeepingFigures(const SeakeepingFigureData& data, const std::filesystem::path& directory,
                            const SeakeepingFigureOptions& options) {
  requirePerPanel(data.elevation, data.freeSurface, "the wave elevation");
  requirePerPanel(data.elevationAmplitude, data.freeSurface, "the wave amplitude");
  requirePerPanel(data.pressureAmplitude, data.hull, "the hull pressure amplitude");
  if (!(data.waveAmplitude > 0.0) || !(data.viewScale > 0.0)) {
    throw InputError("seakeeping figures: the wave amplitude and the view scale must be positive");
  }
  const ImageSize plan{options.planWidth, options.planHeight};
  const ImageSize chart{options.chartWidth, options.chartHeight};
  validateImageSize(plan);
  validateImageSize(chart);
  createFigureDirectory(directory);

  std::ostringstream instant;
  instant << "Wave elevation at t = " << std::fixed << std::setprecision(2) << data.elevationTime << " s";
  writePlanFigure(data,
                  {"wave_elevation", style::quantityLabel("Wave elevation", "zeta", "m"),
                   style::ColorMap::Diverging, data.elevation, std::nullopt},
                  instant.str(), plan, directory / "wave_elevation.png");
  writePlanFigure(
      data,
      {"wave_amplitude", style::quantityLabel("First-harmonic wave amplitude", "|zeta_1| / zeta_a", ""),
       style::ColorMap::Sequential, data.elevationAmplitude / data.waveAmplitude,
       robustAmplitudeRange(data.elevationAmplitude / data.waveAmplitude)},
      "Wave amplitude over the last period (colours to the 98th percentile)", plan,
      directory / "wave_amplitude.png");

  HullSceneOptions hull;
  hull.view = HullView::Iso;
  hull.field = PanelField{"pressure_amplitude", style::quantityLabel("Pressure amplitude", "|p_1|", "kPa"),
                          style::ColorMap::Sequential, 1e-3 * data.pressureAmplitude,
                          robustAmplitudeRange(1e-3 * data.pressureAmplitude)};
  hull.waterlines = data.waterlines;
  hull.title = titled("Hull pressure amplitude (colours to the 98th percentile)", data.caption);
  writeHullPng(data.hull, hull, plan, directory / "hull_pressure_amplitude.png");

  writeTimeHistoryFigure(data, chart, directory / "motions.png");
}

}  // namespace helmwave::render
