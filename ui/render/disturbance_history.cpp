#include "ui/render/disturbance_history.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "core/common/errors.hpp"
#include "core/coupling/direct_coupling.hpp"
#include "core/maneuvering/mmg_frame.hpp"
#include "ui/render/surface_field_sampler.hpp"

namespace helmwave::render {

std::shared_ptr<const mesh::PanelMesh> disturbanceGrid(const coupling::DirectWaveLoads& direct) {
  return std::make_shared<const mesh::PanelMesh>(direct.stepper().freeSurfaceMesh());
}

DisturbanceSnapshot captureDisturbance(const coupling::DirectWaveLoads& direct,
                                       const maneuvering::BodyFrameState& state) {
  return {state.time, direct.stepper().freeSurfaceElevation(), ShipPose{state.x, state.y, state.psi}};
}

DisturbanceRecorder::DisturbanceRecorder(std::shared_ptr<const mesh::PanelMesh> grid,
                                         std::optional<IncidentWave> wave, double minimumSpacing,
                                         std::size_t maxSnapshots, std::size_t maxBytes)
    : spacing_(std::max(minimumSpacing, 0.0)) {
  if (!grid || grid->panelCount() == 0)
    throw InputError("disturbance recorder: the free-surface grid has no panels");
  history_.sampler = std::make_shared<const SurfaceFieldSampler>(*grid);
  history_.grid = std::move(grid);
  history_.wave = wave;
  const std::size_t bytes =
      static_cast<std::size_t>(history_.grid->panelCount()) * sizeof(double) + sizeof(DisturbanceSnapshot);
  capacity_ = std::max<std::size_t>(2, std::min(maxSnapshots, maxBytes / bytes));
}

bool DisturbanceRecorder::due(double t) const {
  if (history_.snapshots.empty())
    return true;
  // A relative slack so that samples one spacing apart are not skipped by rounding.
  return t + 1e-9 * std::max(spacing_, 1.0) >= history_.snapshots.back()->time + spacing_;
}

bool DisturbanceRecorder::add(DisturbanceSnapshot snapshot) {
  if (snapshot.elevation.size() != history_.grid->panelCount())
    throw InputError("disturbance recorder: " + std::to_string(snapshot.elevation.size()) +
                     " elevations for " + std::to_string(history_.grid->panelCount()) + " panels");
  if (!due(snapshot.time))
    return false;
  auto& snapshots = history_.snapshots;
  if (snapshots.size() >= capacity_) {
    // Full: keep every other snapshot (the first always) and double the cadence.
    std::vector<std::shared_ptr<const DisturbanceSnapshot>> kept;
    kept.reserve(capacity_ / 2 + 1);
    for (std::size_t index = 0; index < snapshots.size(); index += 2)
      kept.push_back(std::move(snapshots[index]));
    snapshots = std::move(kept);
    spacing_ = 2.0 * spacing_;
    if (snapshots.size() > 1)
      spacing_ = std::max(spacing_, (snapshots.back()->time - snapshots.front()->time) /
                                        static_cast<double>(snapshots.size() - 1));
    if (!due(snapshot.time))
      return false;
  }
  snapshots.push_back(std::make_shared<const DisturbanceSnapshot>(std::move(snapshot)));
  return true;
}

Eigen::VectorXd disturbanceAt(const DisturbanceHistory& history, double t) {
  const auto& snapshots = history.snapshots;
  if (snapshots.empty())
    return {};
  if (t <= snapshots.front()->time)
    return snapshots.front()->elevation;
  if (t >= snapshots.back()->time)
    return snapshots.back()->elevation;
  // The first snapshot after t, and the one before it.
  const auto after =
      std::upper_bound(snapshots.begin(), snapshots.end(), t,
                       [](double time, const std::shared_ptr<const DisturbanceSnapshot>& snapshot) {
                         return time < snapshot->time;
                       });
  const DisturbanceSnapshot& next = **after;
  const DisturbanceSnapshot& previous = **(after - 1);
  const double span = next.time - previous.time;
  if (!(span > 0.0))
    return next.elevation;
  const double weight = (t - previous.time) / span;
  return (1.0 - weight) * previous.elevation + weight * next.elevation;
}

}  // namespace helmwave::render
