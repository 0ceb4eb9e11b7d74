#include "ui/render/maneuver_figures.hpp"

#include "ui/render/image_io.hpp"
#include "ui/render/maneuver_charts.hpp"

namespace helmwave::render {

using maneuvering::ManeuverResult;

void writeManeuverFigures(const ManeuverResult& result, const std::filesystem::path& directory,
                          const ManeuverFigureOptions& options) {
  validateManeuverResult(result);
  const ImageSize trajectorySize{options.trajectoryWidth, options.trajectoryHeight};
  const ImageSize timeSeriesSize{options.timeSeriesWidth, options.timeSeriesHeight};
  validateImageSize(trajectorySize);
  validateImageSize(timeSeriesSize);
  createFigureDirectory(directory);
  const OffscreenWindowOptions window{options.multiSamples};
  writePng(renderTrajectoryFigure(result, trajectorySize, options, window), directory / "trajectory.png");
  writePng(renderTimeSeriesFigure(result, timeSeriesSize, window), directory / "timeseries.png");
}

void writeManeuverFigures(const ManeuverResult& result, const std::filesystem::path& directory) {
  writeManeuverFigures(result, directory, ManeuverFigureOptions{});
}

}  // namespace helmwave::render
