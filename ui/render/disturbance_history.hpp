#pragma once
/// @file disturbance_history.hpp
/// @brief The direct coupling's disturbance wave (diffracted and radiated) captured during a maneuver: a
/// snapshot of the wave problem's free-surface elevation at an accepted sample (helmwave-cli's wavefield.png
/// and --frames, app/cli/maneuver_frames.cpp, and the GUI) and the GUI's bounded history of snapshots, drawn
/// live during a run and in replay (docs/coupling.md#figures, docs/gui.md "Direct coupling"). No VTK here:
/// the GUI's worker header includes this one.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "core/mesh/panel_mesh.hpp"

namespace helmwave::coupling {
class DirectWaveLoads;
}
namespace helmwave::maneuvering {
struct BodyFrameState;
}

namespace helmwave::render {

class SurfaceFieldSampler;

/// Horizontal position and heading of the ship's body frame in the grid's frame.
struct ShipPose {
  double x = 0.0;        ///< [m]
  double y = 0.0;        ///< [m]
  double heading = 0.0;  ///< psi [rad], from x towards y
};

/// The regular incident wave of a maneuver in waves, fixed in the earth frame (docs/conventions.md):
/// zeta(X, Y, t) = amplitude cos(omega t - k (X cos chi0 + Y sin chi0)), deep water.
struct IncidentWave {
  double amplitude = 0.0;   ///< zeta_a [m]
  double waveNumber = 0.0;  ///< k [rad/m]
  double omega = 0.0;       ///< omega [rad/s]
  double direction = 0.0;   ///< chi0 [rad], the direction the wave travels towards, earth frame
};

/// The disturbance (diffracted and radiated) wave of a direct-coupled maneuver at one instant, on the
/// free-surface grid of the wave problem, which moves with the ship (docs/coupling.md#figures).
struct DisturbanceSnapshot {
  double time = 0.0;          ///< maneuver time of the accepted sample it was taken at [s]
  Eigen::VectorXd elevation;  ///< disturbance elevation per free-surface panel [m]
  ShipPose pose;              ///< the ship's pose at that time (earth frame), where the grid lay
};

/// The free-surface grid of direct's wave problem (body frame [m], z = 0), copied.
std::shared_ptr<const mesh::PanelMesh> disturbanceGrid(const coupling::DirectWaveLoads& direct);

/// The disturbance of direct at the accepted sample state, once the coupling has advanced the wave problem
/// to it (its onAcceptedStep first): the stepper's free-surface elevation and the sample's time and pose.
DisturbanceSnapshot captureDisturbance(const coupling::DirectWaveLoads& direct,
                                       const maneuvering::BodyFrameState& state);

/// The disturbance snapshots of one direct-coupled run, shared and immutable once published (a partial
/// result of the GUI shares the snapshots so far with the final one).
struct DisturbanceHistory {
  std::shared_ptr<const mesh::PanelMesh> grid;         ///< the free-surface grid (body frame), once
  std::shared_ptr<const SurfaceFieldSampler> sampler;  ///< built on grid, for drawing
  std::optional<IncidentWave> wave;                    ///< the run's incident wave
  std::vector<std::shared_ptr<const DisturbanceSnapshot>> snapshots;  ///< ascending time
  bool empty() const { return !sampler || snapshots.empty(); }
};

/// Bounds of the GUI's history: at most this many snapshots and this many bytes of elevations (4096
/// snapshots of the 930-panel coarse grid are 30 MB; 100 MB hold about 3300 of a 3768-panel grid).
inline constexpr std::size_t kMaxDisturbanceSnapshots = 4096;
inline constexpr std::size_t kMaxDisturbanceBytes = 100'000'000;

/// Collects snapshots into a DisturbanceHistory under a cadence and a memory bound: a snapshot is due at
/// least minimumSpacing after the last kept one; when the history is full (capacity()), every other snapshot
/// is dropped and the spacing doubled, so that the kept ones stay evenly spread over the whole run.
class DisturbanceRecorder {
 public:
  /// grid: the free-surface grid (InputError when empty); minimumSpacing [s] >= 0; maxSnapshots >= 2.
  DisturbanceRecorder(std::shared_ptr<const mesh::PanelMesh> grid, std::optional<IncidentWave> wave,
                      double minimumSpacing, std::size_t maxSnapshots = kMaxDisturbanceSnapshots,
                      std::size_t maxBytes = kMaxDisturbanceBytes);

  /// Whether a snapshot at time t [s] (non-decreasing from call to call) would be kept.
  bool due(double t) const;
  /// Keeps snapshot when due (returns whether it was), thinning the history first when it is full. Throws
  /// InputError when the elevation count is not the grid's panel count.
  bool add(DisturbanceSnapshot snapshot);
  const DisturbanceHistory& history() const { return history_; }
  /// Most snapshots kept at once: min(maxSnapshots, maxBytes / bytes of one snapshot), at least 2.
  std::size_t capacity() const { return capacity_; }
  /// Current cadence [s] (minimumSpacing doubled at every thinning).
  double spacing() const { return spacing_; }

 private:
  DisturbanceHistory history_;
  double spacing_ = 0.0;
  std::size_t capacity_ = 2;
};

/// The disturbance per free-surface panel at time t [s]: linear in time between the two snapshots around t,
/// the first snapshot's before it and the last one's after it; empty without snapshots.
Eigen::VectorXd disturbanceAt(const DisturbanceHistory& history, double t);

}  // namespace helmwave::render
