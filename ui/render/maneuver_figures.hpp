#pragma once
/// @file maneuver_figures.hpp
/// @brief Report figures of a simulated maneuver, rendered offscreen to PNG files.
///
/// Used by `helmwave-cli maneuver ... --figures DIR`. The figures need an offscreen OpenGL context: in
/// helmwave-cli it is the OSMesa one of ui/headless (linked into headless executables only).

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/maneuvering/maneuver_result.hpp"
#include "core/mesh/panel_mesh.hpp"
#include "ui/render/disturbance_history.hpp"
#include "ui/render/wave_field_scene.hpp"

namespace helmwave::render {

class SurfaceFieldSampler;

/// The incident elevations zeta [m] of wave at time t [s] on the grid x (nx), y (ny) [m, earth frame],
/// index i + nx * j.
std::vector<double> incidentElevation(const IncidentWave& wave, const std::vector<double>& x,
                                      const std::vector<double>& y, double t);

/// The instant of a turning maneuver shown by wavefield.png [s]: the first sample where the heading has
/// changed by 180 deg (mid-turn, beam-on to the approach course), else the middle of the run.
double waveFieldInstant(const helmwave::maneuvering::ManeuverResult& result);

/// The earth-axes grid of wavefield.png and of the frame sequence: 2.5 L x 1.6 L centred on (centreX,
/// centreY) [m], about 12 nodes per wave length and at most 161 x 105 nodes (waveNumber 0: calm water,
/// 161 x 105); elevations left empty.
WaveFieldGrid waveFieldGrid(double length, double waveNumber, double centreX, double centreY);

/// The ship's pose at time t [s], interpolated in the result's samples (heading continuous across the
/// result's wrapping of psi).
ShipPose shipPoseAt(const helmwave::maneuvering::ManeuverResult& result, double t);

/// The heading change psi(t) - psi(0) at time t [rad], continuous, interpolated in the samples.
double headingChangeAt(const helmwave::maneuvering::ManeuverResult& result, double t);

/// The elevation at the grid nodes at time t [m]: the incident wave (none in calm water) plus, when
/// disturbance is given, the disturbance of grid moved to pose, sampled at the nodes. The nodes are offset
/// by (offsetX, offsetY) [m] first (a grid centred on the ship for a camera following it).
std::vector<double> waveFieldElevation(const std::optional<IncidentWave>& wave, const WaveFieldGrid& grid,
                                       double offsetX, double offsetY, double t,
                                       const SurfaceFieldSampler* disturbanceGrid,
                                       const Eigen::VectorXd* disturbance, const ShipPose& pose);

/// Largest colour half-range of a total wave field, in incident amplitudes: the disturbance peaks at the
/// stem would otherwise wash out the colours of the rest.
inline constexpr double kTotalWaveColourCap = 2.0;

/// Colour half-range [m] of a total wave field whose largest |zeta| is largestElevation [m]: that, at least
/// zeta_a and at most kTotalWaveColourCap zeta_a (beyond it the colours saturate).
double waveFieldColourExtent(const IncidentWave& wave, double largestElevation);

/// max |values| (0 for none).
double largestMagnitude(const std::vector<double>& values);

/// Title of a wave-field picture: ship, what is shown (calm water, incident wave, or total wave: incident
/// plus disturbance), time and heading change, wave and vertical scale.
std::string waveFieldTitle(const std::string& shipName, const std::optional<IncidentWave>& wave, double t,
                           double headingChange, double exaggeration, bool withDisturbance);

/// Optional content and sizes of the maneuver figures.
struct ManeuverFigureOptions {
  /// Wave direction chi0 [rad], earth frame, the direction the waves travel towards (docs/conventions.md).
  /// When set, the trajectory shows it as an arrow; the result itself does not carry it.
  std::optional<double> waveDirection;
  /// Wave amplitude zeta_a [m], named in the arrow's legend entry when set.
  std::optional<double> waveAmplitude;
  /// The calm-water run of the same maneuver: drawn as a dashed grey track under the track in waves (same
  /// start and approach course). Not owned; must outlive the call.
  const helmwave::maneuvering::ManeuverResult* calmWater = nullptr;
  /// The incident wave and the hull (closed hull, body frame [m]): with both, writeManeuverFigures also
  /// writes wavefield.png, the incident wave around the ship at waveFieldTime.
  std::optional<IncidentWave> wave;
  std::optional<helmwave::mesh::PanelMesh> hull;
  /// Instant of wavefield.png [s]; nullopt = waveFieldInstant(result).
  std::optional<double> waveFieldTime;
  /// Direct coupling: the wave problem's free-surface grid (body frame [m], z = 0) and the disturbance at the
  /// instant of wavefield.png. With both, wavefield.png shows the total elevation, incident plus
  /// disturbance, at the snapshot's time (waveFieldTime is then ignored).
  std::shared_ptr<const mesh::PanelMesh> disturbanceGrid;
  std::optional<DisturbanceSnapshot> waveFieldDisturbance;
  /// Vertical scale of the wave surface in wavefield.png (the colours give the true elevation) [-].
  double waveFieldExaggeration = 5.0;
  int waveLoadsWidth = 1400;    ///< [px]
  int waveLoadsHeight = 1000;   ///< [px]
  int waveFieldWidth = 1600;    ///< [px]
  int waveFieldHeight = 1000;   ///< [px]
  int trajectoryWidth = 1200;   ///< [px]
  int trajectoryHeight = 900;   ///< [px]
  int timeSeriesWidth = 1400;   ///< [px]
  int timeSeriesHeight = 1100;  ///< [px]
  /// Multisample anti-aliasing samples (0 = off). Off by default: with OSMesa (Mesa 22 llvmpipe) VTK 9.1's
  /// multisampled framebuffer leaves a faint ghost copy of the lowest text line (docs/rendering.md).
  int multiSamples = 0;
};

/// Writes the standard figures of a maneuver into directory (created when missing):
/// - trajectory.png: earth-fixed track of the midship point in ship lengths, advance along the approach
///   course (up the page for a turning circle, to the right for a long track such as a zig-zag) and transfer
///   across it, with true-scale ship outlines at regular intervals, the approach course, the standard
///   indices, and the wave direction arrow when options.waveDirection is set;
/// - timeseries.png: heading change and rudder angle [deg], yaw rate [deg/s], u, v, U [m/s], drift angle
///   [deg] against time [s], plus the mean wave forces [kN] and moment [kN m] when they are non-zero;
/// - in waves (wave loads non-zero) waveloads.png: X_W, Y_W [kN], N_W [MN m] and the relative wave heading
///   chi [deg] against time, the calm-water track under the track in trajectory.png when
///   options.calmWater is set;
/// - with options.wave and options.hull, wavefield.png: the incident wave elevation around the ship (2.5 L x
///   1.6 L, earth axes) at options.waveFieldTime with the hull at its pose, colours by elevation; with
///   options.disturbanceGrid and options.waveFieldDisturbance the total elevation at the snapshot's time.
///
/// Each file is written atomically (never half-written). Throws InputError when result has fewer than two
/// samples, inconsistent series lengths or no ship length, FileError (naming the file) when directory cannot
/// be created or written, RenderError when no offscreen OpenGL context is available.
void writeManeuverFigures(const helmwave::maneuvering::ManeuverResult& result,
                          const std::filesystem::path& directory);

/// Same, with options (wave direction, sizes, anti-aliasing).
void writeManeuverFigures(const helmwave::maneuvering::ManeuverResult& result,
                          const std::filesystem::path& directory, const ManeuverFigureOptions& options);

}  // namespace helmwave::render
