#pragma once
/// @file seakeeping_figures.hpp
/// @brief Report figures of a seakeeping run (`helmwave-cli seakeeping --figures DIR`), rendered offscreen
/// to PNG files: the wave pattern around the hull at an instant, its first-harmonic amplitude over the last
/// period, the hull pressure amplitude and the motion time histories. Plain data in, so that this library
/// does not depend on the solver.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh/panel_mesh.hpp"
#include "ui/render/data_chart.hpp"

namespace helmwave::render {

/// One panel of the time-history figure: a y-axis title and its series (x = time [s]).
struct TimeHistoryPanel {
  std::string yTitle;
  std::vector<DataSeries> series;
};

/// What the seakeeping figures show (body frame [m]; fields one value per panel).
struct SeakeepingFigureData {
  /// Wetted hull and its waterline loops.
  mesh::PanelMesh hull;
  std::vector<mesh::VertexMatrix> waterlines;
  /// Length scale of the region shown around the hull (e.g. the larger of the ship length and the wave
  /// length) [m]: the plan views extend 0.75 of it ahead of the hull, 1.25 behind and 0.75 to each side,
  /// within the free-surface grid.
  double viewScale = 1.0;
  /// Incident wave amplitude zeta_a [m] (the amplitude figure is drawn per unit of it).
  double waveAmplitude = 1.0;
  /// The free-surface grid, the total elevation at time elevationTime [m] and its first-harmonic amplitude
  /// over the last period [m].
  mesh::PanelMesh freeSurface;
  Eigen::VectorXd elevation;
  double elevationTime = 0.0;
  Eigen::VectorXd elevationAmplitude;
  /// First-harmonic amplitude of the dynamic hull pressure [Pa].
  Eigen::VectorXd pressureAmplitude;
  /// Time-history panels (top to bottom).
  std::vector<TimeHistoryPanel> timeHistories;
  /// Second line of every title, e.g. "S-175, Fn 0.275, head seas, lambda/L 1.2".
  std::string caption;
};

/// Sizes of the figures [px].
struct SeakeepingFigureOptions {
  int planWidth = 1600;
  int planHeight = 1200;
  int chartWidth = 1400;
  int chartHeight = 1000;
};

/// Writes into directory (created when missing), each file atomically:
/// - wave_elevation.png: zeta at elevationTime, plan view, diverging colours symmetric about 0;
/// - wave_amplitude.png: |zeta_1| / zeta_a, plan view (1 = the incident wave alone);
/// - hull_pressure_amplitude.png: |p_1| [kPa] on the wetted hull, iso view from below;
/// - motions.png: the time-history panels.
/// Throws InputError when a field does not have one value per panel or there is no time history, FileError
/// naming the file or directory that cannot be written, RenderError without an offscreen OpenGL context.
void writeSeakeepingFigures(const SeakeepingFigureData& data, const std::filesystem::path& directory,
                            const SeakeepingFigureOptions& options = {});

}  // namespace helmwave::render
